# tools/render: headless OSMesa renders of scenes (no display, no GPU) with a caption (FreeType), written as PNG,
# animated GIF (giflib) or MP4 (the ffmpeg binary, at run time) -> unbolt::render
find_package(PNG REQUIRED)
find_package(GIF REQUIRED)
find_package(Freetype REQUIRED)  # captions; the font (DejaVu Sans, fonts-dejavu-core) is read at run time
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_library(unbolt_render STATIC
    Image.cpp
    Animation.cpp
    Camera.cpp
    Renderer.cpp
    SceneImages.cpp
    Caption.cpp
)
add_library(unbolt::render ALIAS unbolt_render)
target_include_directories(unbolt_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(unbolt_render PUBLIC unbolt::core PRIVATE PkgConfig::OSMESA PNG::PNG GIF::GIF Freetype::Freetype)
