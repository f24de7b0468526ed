#pragma once
// The images `unbolt render` and `unbolt plan --render` write: start and end state, frames along a path.
#include <filesystem>
#include <string>
#include <vector>

#include "core/Scene.h"
#include "tools/render/Renderer.h"

namespace unbolt::render {

struct ImageSettings {
    int width = 1024, height = 768;
    int supersample = 2;
    /// Frames along the path (evenly spaced by the moving part's travel): frame_000.png ...; 0 = none.
    int frames = 0;
    bool cutaway = false;
    /// Animation of the extraction: a .gif or .mp4 file (see Animation.h); empty = none.
    std::filesystem::path animation;
    /// Its frames, evenly spaced by the moving part's travel (the first at the path's start, the last at its
    /// end), and frames per second; the first and last frames are held `holdSeconds` each.
    int animationFrames = 60;
    double fps = 20.0;
    double holdSeconds = 0.5;
    /// Caption lines (e.g. the scene and its clearance, the planner, its time and the path's clearance) at the
    /// bottom of every image, each image's own line (start, end, frame k of n) below them; empty: no caption.
    std::vector<std::string> caption;
    /// The path of the moving part's rotation centre drawn as a line on every image.
    bool pathLine = false;
};

/// How far clear of the fixed parts' bounds end.png shows the moving part, as a fraction of L.
inline constexpr double kRunOutMargin = 0.1;

/// The pose end.png shows: the path's last pose moved on along its exit (the translation of the last segment
/// that translates, else of the whole path) until the moving part's box is kRunOutMargin x L clear of the fixed
/// parts' box, so a part that has only just come out does not look still inside. The last pose itself when
/// its box is clear already or the path does not translate. `runOut`: the distance moved on (0 for the last
/// pose). The moved-on stretch is a picture only: it is not planned nor checked.
Pose runOutPose(const Scene& scene, const std::vector<Pose>& path, double* runOut = nullptr);

/// Writes DIR/start.png (the assembled state) and, when `path` moves the part, DIR/end.png (runOutPose: its last
/// pose, moved on until clearly out), the frames and the animation. All are seen by one fixed camera framing the union of the parts' bounds
/// over every pose of the path, looking across the extraction direction (start to end), so the fixed parts
/// sit on the same pixels in every image. Returns the files written. Throws InputError("--animate", ...)
/// when an animation is asked for and the path does not move the part.
std::vector<std::filesystem::path> renderPathImages(const Scene& scene, const std::vector<Pose>& path,
                                                    const std::filesystem::path& dir, const ImageSettings& settings);

/// Bounds of the parts over the whole path: the fixed parts and the moving part's box at every path state,
/// plus poses within the segments that rotate (the box of a rotating part is not convex in its poses).
Aabb pathBounds(const Scene& scene, const std::vector<Pose>& path);

/// Pose at fraction `s` in [0, 1] of the moving part's travel along the path (linear / slerp within a
/// segment), travel = translation + `radius` x rotation angle per segment (radius: the moving part's,
/// Scene::movingRadius(), so a turn counts as far as its points move, in any unit).
Pose poseAlong(const std::vector<Pose>& path, double s, double radius);

}  // namespace unbolt::render
