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
};

/// Writes DIR/start.png (the assembled state, framed on the assembly) and, when `path` moves the part,
/// DIR/end.png (its last pose) and the frames (framed on everything the part sweeps). The camera looks
/// across the extraction direction (start to end). Returns the files written.
std::vector<std::filesystem::path> renderPathImages(const Scene& scene, const std::vector<Pose>& path,
                                                    const std::filesystem::path& dir, const ImageSettings& settings);

/// Pose at fraction `s` in [0, 1] of the path's translation length (linear / slerp within a segment).
Pose poseAlong(const std::vector<Pose>& path, double s);

}  // namespace unbolt::render
