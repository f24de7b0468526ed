# tools/render: headless OSMesa renders of scenes (no display, no GPU) written as PNG -> unbolt::render
find_package(PNG REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_library(unbolt_render STATIC
    Image.cpp
    Camera.cpp
    Renderer.cpp
    SceneImages.cpp
)
add_library(unbolt::render ALIAS unbolt_render)
target_include_directories(unbolt_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(unbolt_render PUBLIC unbolt::core PRIVATE PkgConfig::OSMESA PNG::PNG)
