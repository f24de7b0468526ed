#include "tools/render/SceneImages.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/Errors.h"
#include "tools/render/Animation.h"
#include "tools/render/Caption.h"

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
bool overlaps(const Aabb& a, const Aabb& b) {
    return (a.min.array() < b.max.array()).all() && (b.min.array() < a.max.array()).all();
}
}  // namespace

Pose runOutPose(const Scene& scene, const std::vector<Pose>& path, double* runOut) {
    if (runOut) *runOut = 0.0;
    if (path.size() < 2) return path.empty() ? Pose{} : path.back();
    Eigen::Vector3d exit = Eigen::Vector3d::Zero();
    for (std::size_t i = path.size() - 1; i > 0 && exit.norm() == 0; --i)
        exit = path[i].translation - path[i - 1].translation;
    if (exit.norm() == 0) return path.back();
    exit.normalize();
    Aabb fixed = scene.fixedBounds();
    fixed.min.array() -= kRunOutMargin * scene.scale();
    fixed.max.array() += kRunOutMargin * scene.scale();
    const Aabb end = movingBox(scene, path.back());
    if (!overlaps(end, fixed)) return path.back();
    // The shortest move along `exit` that separates the boxes on some axis.
    double s = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
        if (std::abs(exit[k]) < 1e-12) continue;
        s = std::min(s, exit[k] > 0 ? (fixed.max[k] - end.min[k]) / exit[k] : (fixed.min[k] - end.max[k]) / exit[k]);
    }
    Pose out = path.back();
    out.translation += s * exit;
    if (runOut) *runOut = s;
    return out;
}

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

namespace {
/// The line of RenderStyle::pathLine: the moving part's rotation centre along the path.
std::vector<Eigen::Vector3d> centreLine(const Scene& scene, const std::vector<Pose>& path) {
    std::vector<Eigen::Vector3d> line;
    for (const auto& p : path) line.push_back(scene.rotationCenter() + p.translation);
    return line;
}
}  // namespace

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
    double runOut = 0.0;
    const Pose shownEnd = moves ? runOutPose(scene, path, &runOut) : end;

    Renderer renderer(settings.width, settings.height, settings.supersample);
    RenderStyle style;
    style.cutaway = settings.cutaway;
    style.cutawayAxis = extraction;
    if (settings.pathLine && moves) style.pathLine = centreLine(scene, path);
    std::vector<fs::path> written;
    // One camera for every image, so the fixed parts do not jump between start, end, frames and animation; it
    // frames end.png's pose too.
    std::vector<Pose> framed = moves ? path : std::vector<Pose>{};
    if (runOut > 0) framed.push_back(shownEnd);
    const Camera camera = Camera::framing(pathBounds(scene, framed), extraction, aspect);
    bool noFont = false;
    const auto captioned = [&](Image image, const std::string& which) {
        if (settings.caption.empty()) return image;
        std::vector<std::string> lines = settings.caption;
        if (!which.empty()) lines.push_back(which);
        if (!drawCaption(image, lines) && !noFont) {
            std::fprintf(stderr, "note         no caption: DejaVu Sans not found (apt-get install fonts-dejavu-core)\n");
            noFont = true;  // said once
        }
        return image;
    };
    const auto write = [&](const std::string& name, const Image& image) {
        writePng(dir / name, image);
        written.push_back(dir / name);
    };

    const Image start = captioned(renderer.render(scene, Pose{}, camera, style), "start: assembled");
    write("start.png", start);
    if (!moves) return written;
    std::ostringstream which;
    which.precision(3);
    which << "end";
    if (runOut > 0)
        which << ", moved on " << runOut << " " << scene.units << " along its exit to show it clear (not planned)";
    const Image last = captioned(renderer.render(scene, shownEnd, camera, style), which.str());
    write("end.png", last);
    for (int f = 0; f < settings.frames; ++f) {
        const double s = settings.frames == 1 ? 1.0 : static_cast<double>(f) / (settings.frames - 1);
        char name[32];
        std::snprintf(name, sizeof name, "frame_%03d.png", f);
        write(name, captioned(renderer.render(scene, poseAlong(path, s, radius), camera, style),
                              "frame " + std::to_string(f + 1) + " of " + std::to_string(settings.frames)));
    }
    if (!settings.animation.empty()) {
        // From start.png along the path (and on to end.png's pose) to end.png.
        std::vector<Pose> shown = path;
        if (runOut > 0) shown.push_back(shownEnd);
        const int n = std::max(2, settings.animationFrames);
        std::fprintf(stderr, "rendering %d frames of %s...\n", n, settings.animation.c_str());
        const auto frame = [&](int f) {
            if (f == 0) return start;
            if (f == n - 1) return last;
            return captioned(renderer.render(scene, poseAlong(shown, static_cast<double>(f) / (n - 1), radius), camera,
                                             style),
                             "moving out: frame " + std::to_string(f + 1) + " of " + std::to_string(n));
        };
        const Image middle = frame(n / 2);
        const auto writer = openAnimation(settings.animation, settings.width, settings.height, settings.fps,
                                          {&start, &middle, &last});
        const int hold = std::max(1, static_cast<int>(settings.holdSeconds * settings.fps + 0.5));
        for (int f = 0; f < n; ++f) writer->add(frame(f), f == 0 || f == n - 1 ? hold : 1);
        writer->finish();
        written.push_back(settings.animation);
    }
    return written;
}

}  // namespace unbolt::render
