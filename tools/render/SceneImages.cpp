#include "tools/render/SceneImages.h"

#include <algorithm>
#include <cstdio>

#include "core/Errors.h"
#include "tools/render/Animation.h"

namespace unbolt::render {

namespace fs = std::filesystem;

Pose poseAlong(const std::vector<Pose>& path, double s, double radius) {
    if (path.empty()) return Pose{};
    std::vector<double> cum(path.size(), 0.0);
    for (std::size_t i = 1; i < path.size(); ++i)
        cum[i] = cum[i - 1] + (path[i].translation - path[i - 1].translation).norm() +
                 radius * path[i].rotation.angularDistance(path[i - 1].rotation);
    const double target = std::clamp(s, 0.0, 1.0) * cum.back();
    for (std::size_t i = 1; i < path.size(); ++i)
        if (cum[i] >= target && cum[i] > cum[i - 1]) {
            return interpolate(path[i - 1], path[i], (target - cum[i - 1]) / (cum[i] - cum[i - 1]));
        }
    return path.back();
}

namespace {
Aabb movingBox(const Scene& scene, const Pose& pose) {
    const Aabb b = scene.moving().bounds();
    const Eigen::Vector3d c = scene.rotationCenter();
    Aabb out;
    for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3d corner((k & 1) ? b.max.x() : b.min.x(), (k & 2) ? b.max.y() : b.min.y(),
                                     (k & 4) ? b.max.z() : b.min.z());
        out.add(applyPose(pose, c, corner));
    }
    return out;
}
}  // namespace

Aabb pathBounds(const Scene& scene, const std::vector<Pose>& path) {
    Aabb box;
    for (const auto& part : scene.parts) box.add(part.bounds());
    for (std::size_t i = 0; i < path.size(); ++i) {
        box.add(movingBox(scene, path[i]));
        if (i == 0 || path[i].rotation.angularDistance(path[i - 1].rotation) == 0) continue;
        for (int k = 1; k < 16; ++k) box.add(movingBox(scene, interpolate(path[i - 1], path[i], k / 16.0)));
    }
    return box;
}

std::vector<fs::path> renderPathImages(const Scene& scene, const std::vector<Pose>& path, const fs::path& dir,
                                       const ImageSettings& settings) {
    fs::create_directories(dir);
    const Pose end = path.empty() ? Pose{} : path.back();
    const bool moves = path.size() >= 2 && (end.translation.norm() > 0 || end.rotation.angularDistance(Pose{}.rotation) > 0);
    if (!moves && !settings.animation.empty())
        throw InputError("--animate " + settings.animation.string(), "no path moves the part",
                         "pass --path path.csv (or result.json) of a solved plan");
    Eigen::Vector3d extraction = end.translation;
    if (extraction.norm() == 0 && path.size() >= 2) extraction = path[1].translation;
    const double aspect = static_cast<double>(settings.width) / settings.height;
    const double radius = scene.movingRadius();

    Renderer renderer(settings.width, settings.height, settings.supersample);
    RenderStyle style;
    style.cutaway = settings.cutaway;
    style.cutawayAxis = extraction;
    std::vector<fs::path> written;
    // One camera for every image, so the fixed parts do not jump between start, end, frames and animation.
    const Camera camera = Camera::framing(pathBounds(scene, moves ? path : std::vector<Pose>{}), extraction, aspect);
    const auto write = [&](const std::string& name, const Image& image) {
        writePng(dir / name, image);
        written.push_back(dir / name);
    };

    const Image start = renderer.render(scene, Pose{}, camera, style);
    write("start.png", start);
    if (!moves) return written;
    const Image last = renderer.render(scene, end, camera, style);
    write("end.png", last);
    for (int f = 0; f < settings.frames; ++f) {
        const double s = settings.frames == 1 ? 1.0 : static_cast<double>(f) / (settings.frames - 1);
        char name[32];
        std::snprintf(name, sizeof name, "frame_%03d.png", f);
        write(name, renderer.render(scene, poseAlong(path, s, radius), camera, style));
    }
    if (!settings.animation.empty()) {
        const int n = std::max(2, settings.animationFrames);
        std::fprintf(stderr, "rendering %d frames of %s...\n", n, settings.animation.c_str());
        const Image middle = renderer.render(scene, poseAlong(path, 0.5, radius), camera, style);
        const auto writer = openAnimation(settings.animation, settings.width, settings.height, settings.fps,
                                          {&start, &middle, &last});
        const int hold = std::max(1, static_cast<int>(settings.holdSeconds * settings.fps + 0.5));
        for (int f = 0; f < n; ++f)
            writer->add(renderer.render(scene, poseAlong(path, static_cast<double>(f) / (n - 1), radius), camera, style),
                        f == 0 || f == n - 1 ? hold : 1);
        writer->finish();
        written.push_back(settings.animation);
    }
    return written;
}

}  // namespace unbolt::render
