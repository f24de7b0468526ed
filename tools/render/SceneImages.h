#pragma once
// The images `unbolt render` and `unbolt plan --render` write: start and end state, frames along a path.
#include <filesystem>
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
};

/// Writes DIR/start.png (the assembled state) and, when `path` moves the part, DIR/end.png (its last pose),
/// the frames and the animation. All are seen by one fixed camera framing the union of the parts' bounds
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
