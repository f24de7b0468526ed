#include "tools/unbolt/ImageOptions.h"

#include <algorithm>
#include <cstdio>

#include "tools/render/Animation.h"

namespace unbolt::cli {

const std::set<std::string> kImageOptions = {"width", "height", "frames", "animate", "animate-frames", "fps"};
const std::set<std::string> kImageFlags = {"cutaway", "path-line", "no-caption"};
const char* kImageHelp =
    "  --width W                    image width in pixels (default 1024)\n"
    "  --height H                   image height in pixels (default 768)\n"
    "  --cutaway                    section view: cut every part open along the passage (the moving part too: a\n"
    "                               nut's thread shows) instead of translucent fixed parts\n"
    "  --path-line                  also draw the path (of the moving part's centre) as a magenta line\n"
    "  --no-caption                 no caption (by default: the scene, planner, time and clearance, which image)\n"
    "  --frames K                   also K frames along the path: DIR/frame_000.png ... (default 0)\n"
    "  --animate FILE               also the extraction as an animation: FILE.gif (256 colours) or FILE.mp4 (H.264,\n"
    "                               needs the ffmpeg binary: apt-get install ffmpeg); first and last frame held 0.5 s\n"
    "  --animate-frames N           frames of the animation, evenly spaced along the path (default 60, at least 2)\n"
    "  --fps F                      frames per second of the animation (default 20; a GIF rounds to 1/100 s steps)\n";

render::ImageSettings imageSettings(const Args& args) {
    render::ImageSettings settings;
    settings.width = static_cast<int>(args.integer("width", 1024, 16, 4096));
    settings.height = static_cast<int>(args.integer("height", 768, 16, 4096));
    settings.frames = static_cast<int>(args.integer("frames", 0, 0, 10000));
    settings.cutaway = args.flag("cutaway");
    settings.pathLine = args.flag("path-line");
    if (const auto file = args.get("animate")) {
        settings.animation = *file;
        render::checkAnimationFile(settings.animation);
    }
    settings.animationFrames = static_cast<int>(args.integer("animate-frames", 60, 2, 100000));
    settings.fps = args.number("fps", 20.0, 0.1, 100.0);
    return settings;
}

void removeStaleImages(const std::filesystem::path& dir, const std::vector<std::filesystem::path>& written) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return;
    std::vector<fs::path> stale;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        const bool image = name == "start.png" || name == "end.png" ||
                           (name.size() == 13 && name.rfind("frame_", 0) == 0 && name.substr(9) == ".png");
        if (!image || !entry.is_regular_file()) continue;
        bool rewritten = false;
        for (const auto& w : written) rewritten = rewritten || fs::equivalent(w, entry.path(), ec);
        if (!rewritten) stale.push_back(entry.path());
    }
    std::sort(stale.begin(), stale.end());
    for (const auto& f : stale)
        if (fs::remove(f, ec))
            std::fprintf(stderr, "removed      %s (an earlier run's image, not of this path)\n", f.c_str());
}

}  // namespace unbolt::cli
