# unbolt::sim — Bullet dynamics and physical replay (issue 6).
add_library(unbolt_sim
    SimWorld.cpp
    Replay.cpp
    PathFile.cpp
)
add_library(unbolt::sim ALIAS unbolt_sim)
target_include_directories(unbolt_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(unbolt_sim PUBLIC unbolt::core PRIVATE unbolt::bullet spdlog::spdlog)
