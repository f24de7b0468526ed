#pragma once
// Headless software rendering of a scene with OSMesa (legacy fixed-function OpenGL): no display, no GPU.
#include <Eigen/Core>
#include <memory>

#include "core/Scene.h"
#include "tools/render/Camera.h"
#include "tools/render/Image.h"

namespace unbolt::render {

struct RenderStyle {
    /// Fixed parts are drawn translucent (this opacity) so the moving part shows inside its passage.
    double fixedOpacity = 0.5;
    /// Section view: the half of the fixed parts facing the camera is clipped away (a plane through the
    /// focus centre containing the passage's axis), the moving part stays whole.
    bool cutaway = false;
    Eigen::Vector3d cutawayAxis = Eigen::Vector3d::UnitZ();
    Eigen::Vector3f background = Eigen::Vector3f(0.97f, 0.97f, 0.98f);
};

/// Colour of part `index` (0 = the moving part: orange; fixed parts: blue, green, purple, ...).
Eigen::Vector3f partColor(std::size_t index);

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
    std::unique_ptr<Context> context_;
    int width_, height_, supersample_;
};

}  // namespace unbolt::render
