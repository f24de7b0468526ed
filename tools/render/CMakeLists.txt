# tools/render: headless OSMesa renders of scenes (no display, no GPU) written as PNG, animated GIF (giflib)
# or MP4 (the ffmpeg binary, at run time) -> unbolt::render
find_package(PNG REQUIRED)
find_package(GIF REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_library(unbolt_render STATIC
    Image.cpp
    Animation.cpp
    Camera.cpp
    Renderer.cpp
    SceneImages.cpp
)
add_library(unbolt::render ALIAS unbolt_render)
target_include_directories(unbolt_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(unbolt_render PUBLIC unbolt::core PRIVATE PkgConfig::OSMESA PNG::PNG GIF::GIF)
