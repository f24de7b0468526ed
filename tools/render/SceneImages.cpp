#include "tools/render/SceneImages.h"

#include <algorithm>
#include <cstdio>

namespace unbolt::render {

namespace fs = std::filesystem;

Pose poseAlong(const std::vector<Pose>& path, double s) {
    if (path.empty()) return Pose{};
    std::vector<double> cum(path.size(), 0.0);
    for (std::size_t i = 1; i < path.size(); ++i)
        cum[i] = cum[i - 1] + (path[i].translation - path[i - 1].translation).norm() +
                 path[i].rotation.angularDistance(path[i - 1].rotation);
    const double target = std::clamp(s, 0.0, 1.0) * cum.back();
    for (std::size_t i = 1; i < path.size(); ++i)
        if (cum[i] >= target && cum[i] > cum[i - 1]) {
            const double t = (target - cum[i - 1]) / (cum[i] - cum[i - 1]);
            Pose p;
            p.translation = (1 - t) * path[i - 1].translation + t * path[i].translation;
            p.rotation = path[i - 1].rotation.slerp(t, path[i].rotation);
            return p;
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

std::vector<fs::path> renderPathImages(const Scene& scene, const std::vector<Pose>& path, const fs::path& dir,
                                       const ImageSettings& settings) {
    fs::create_directories(dir);
    Aabb assembly;
    for (const auto& part : scene.parts) assembly.add(part.bounds());
    const Pose end = path.empty() ? Pose{} : path.back();
    const bool moves = path.size() >= 2 && (end.translation.norm() > 0 || end.rotation.angularDistance(Pose{}.rotation) > 0);
    Eigen::Vector3d extraction = end.translation;
    if (extraction.norm() == 0 && path.size() >= 2) extraction = path[1].translation;
    const double aspect = static_cast<double>(settings.width) / settings.height;

    Renderer renderer(settings.width, settings.height, settings.supersample);
    RenderStyle style;
    style.cutaway = settings.cutaway;
    style.cutawayAxis = extraction;
    std::vector<fs::path> written;

    const Camera startCamera = Camera::framing(assembly, extraction, aspect);
    writePng(dir / "start.png", renderer.render(scene, Pose{}, startCamera, style));
    written.push_back(dir / "start.png");
    if (!moves) return written;

    Aabb swept = assembly;
    for (int i = 0; i <= 32; ++i) swept.add(movingBox(scene, poseAlong(path, i / 32.0)));
    const Camera sweptCamera = Camera::framing(swept, extraction, aspect);
    writePng(dir / "end.png", renderer.render(scene, end, sweptCamera, style));
    written.push_back(dir / "end.png");
    for (int f = 0; f < settings.frames; ++f) {
        const double s = settings.frames == 1 ? 1.0 : static_cast<double>(f) / (settings.frames - 1);
        char name[32];
        std::snprintf(name, sizeof name, "frame_%03d.png", f);
        writePng(dir / name, renderer.render(scene, poseAlong(path, s), sweptCamera, style));
        written.push_back(dir / name);
    }
    return written;
}

}  // namespace unbolt::render
