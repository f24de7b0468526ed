# unbolt::assets — procedural built-in scenarios (exact convex pieces), 2-D environments, maps.
find_package(PNG REQUIRED)
add_library(unbolt_assets
    Primitives.cpp
    PegInBore.cpp
)
add_library(unbolt::assets ALIAS unbolt_assets)
target_include_directories(unbolt_assets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(unbolt_assets PUBLIC unbolt::core PRIVATE PNG::PNG)
