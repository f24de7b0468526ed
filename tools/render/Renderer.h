#pragma once
// Headless software rendering of a scene with OSMesa (legacy fixed-function OpenGL): no display, no GPU.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/Scene.h"
#include "tools/render/Camera.h"
#include "tools/render/Image.h"

namespace unbolt::render {

struct RenderStyle {
    /// Fixed parts are drawn translucent (this opacity) so the moving part shows inside its passage.
    double fixedOpacity = 0.5;
    /// Section view: the half of every part facing the camera, the moving part's too (a nut's thread shows), is
    /// clipped away by a plane through the focus centre containing the passage's axis; the fixed parts are opaque.
    bool cutaway = false;
    Eigen::Vector3d cutawayAxis = Eigen::Vector3d::UnitZ();
    /// Feature edges (faces meeting at more than kEdgeAngleDegrees, and open edges) drawn as lines: on the
    /// translucent fixed parts all of them (behind their front faces too, not behind the moving part), so a hole
    /// or a slot behind a face stays visible.
    bool edges = true;
    /// A line through these points (world coordinates), drawn over everything: the path of the moving part.
    std::vector<Eigen::Vector3d> pathLine;
    Eigen::Vector3f background = Eigen::Vector3f(0.97f, 0.97f, 0.98f);
};

/// Colour of part `index` (0 = the moving part: orange; fixed parts: blue, green, purple, ...).
Eigen::Vector3f partColor(std::size_t index);
/// Colour of RenderStyle::pathLine: magenta, unlike any part's.
inline const Eigen::Vector3f kPathLineColor(0.85f, 0.05f, 0.85f);
/// Two faces meeting at more than this angle make a feature edge.
inline constexpr double kEdgeAngleDegrees = 25.0;

/// Feature edges of `mesh` (vertices joined by position, so an unwelded mesh has the same edges): each as its
/// two end points, in mesh coordinates.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> featureEdges(const Mesh& mesh);

class Renderer {
public:
    /// An off-screen OSMesa context of width x height pixels, rendering at `supersample` times that
    /// resolution and averaging down (anti-aliasing). Throws std::runtime_error when OSMesa fails.
    Renderer(int width, int height, int supersample = 2);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    /// The scene with the moving part at `moving` (relative to its assembled pose).
    Image render(const Scene& scene, const Pose& moving, const Camera& camera, const RenderStyle& style = {});

    int width() const { return width_; }
    int height() const { return height_; }

private:
    struct Context;
    void beginFrame(const Camera& camera, const RenderStyle& style);
    void drawFixedTranslucent(const Scene& scene, const Camera& camera, const RenderStyle& style);
    void drawEdges(const Scene& scene, const Pose& moving, const RenderStyle& style);
    Image readBack() const;
    /// featureEdges of a part's mesh, computed once per Renderer (keyed by the mesh's address and size).
    const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& edgesOf(const Mesh& mesh);
    std::unique_ptr<Context> context_;
    int width_, height_, supersample_;
};

}  // namespace unbolt::render
