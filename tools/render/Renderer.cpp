#include "tools/render/Renderer.h"

#include <GL/osmesa.h>
// osmesa.h pulls in GL/gl.h.

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>
#include <vector>

namespace unbolt::render {

struct Renderer::Context {
    OSMesaContext ctx = nullptr;
    std::vector<unsigned char> buffer;
    std::vector<GLfloat> movingDepth;  ///< the depth buffer with the moving part alone
    std::map<std::pair<const Mesh*, std::size_t>, std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>> edges;
};

Eigen::Vector3f partColor(std::size_t index) {
    static const Eigen::Vector3f palette[] = {
        {0.93f, 0.40f, 0.08f},  // moving part: orange
        {0.18f, 0.42f, 0.85f},  // blue
        {0.25f, 0.65f, 0.35f},  // green
        {0.58f, 0.38f, 0.78f},  // purple
        {0.50f, 0.52f, 0.58f},  // grey
        {0.15f, 0.65f, 0.70f},  // teal
    };
    if (index == 0) return palette[0];
    return palette[1 + (index - 1) % 5];
}

Renderer::Renderer(int width, int height, int supersample)
    : context_(std::make_unique<Context>()), width_(width), height_(height), supersample_(std::max(1, supersample)) {
    if (width < 1 || height < 1) throw std::runtime_error("render size must be positive");
    context_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!context_->ctx) throw std::runtime_error("OSMesaCreateContextExt failed (is libOSMesa installed?)");
    const int w = width_ * supersample_, h = height_ * supersample_;
    context_->buffer.assign(static_cast<std::size_t>(w) * h * 4, 0);
    if (!OSMesaMakeCurrent(context_->ctx, context_->buffer.data(), GL_UNSIGNED_BYTE, w, h)) {
        OSMesaDestroyContext(context_->ctx);
        throw std::runtime_error("OSMesaMakeCurrent failed for a " + std::to_string(w) + " x " + std::to_string(h) +
                                 " buffer");
    }
}

Renderer::~Renderer() {
    if (context_ && context_->ctx) OSMesaDestroyContext(context_->ctx);
}

namespace {

void drawMesh(const Mesh& mesh, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& place) {
    std::vector<Eigen::Vector3d> v(mesh.vertices.size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = place(mesh.vertices[i]);
    glBegin(GL_TRIANGLES);
    for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d& a = v[t[0]];
        const Eigen::Vector3d& b = v[t[1]];
        const Eigen::Vector3d& c = v[t[2]];
        Eigen::Vector3d n = (b - a).cross(c - a);
        if (n.norm() == 0) continue;
        n.normalize();
        glNormal3d(n.x(), n.y(), n.z());
        glVertex3d(a.x(), a.y(), a.z());
        glVertex3d(b.x(), b.y(), b.z());
        glVertex3d(c.x(), c.y(), c.z());
    }
    glEnd();
}

/// Lights in eye space (set with an identity modelview): a key light from the upper left, a fill light.
void setLights() {
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    const GLfloat ambient[] = {0.28f, 0.28f, 0.30f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    const GLfloat key[] = {-0.4f, 0.6f, 1.0f, 0.0f}, keyColor[] = {0.75f, 0.75f, 0.72f, 1.0f};
    const GLfloat fill[] = {0.7f, -0.3f, 0.6f, 0.0f}, fillColor[] = {0.30f, 0.30f, 0.34f, 1.0f};
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, key);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, keyColor);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT1, GL_POSITION, fill);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, fillColor);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
}

/// The section plane of a cutaway: through the camera's target, containing `axis`, facing the camera; the half
/// on the camera's side is clipped.
void enableCutawayPlane(const Camera& camera, const Eigen::Vector3d& axis) {
    const Eigen::Vector3d toEye = camera.eye - camera.target;
    const Eigen::Vector3d a = axis.norm() > 0 ? axis.normalized() : Eigen::Vector3d::UnitZ();
    Eigen::Vector3d n = toEye - toEye.dot(a) * a;
    if (n.norm() < 1e-9 * toEye.norm()) n = toEye;
    n.normalize();
    const GLdouble plane[] = {-n.x(), -n.y(), -n.z(), n.dot(camera.target)};
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
}

/// Writes `depth` (w x h, as glReadPixels gave it) back into the depth buffer, colours untouched.
void restoreDepth(const std::vector<GLfloat>& depth, int w, int h) {
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_ALWAYS);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glRasterPos2i(-1, -1);
    glDrawPixels(w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void drawPart(const Scene& scene, std::size_t i, float alpha) {
    const Eigen::Vector3f c = partColor(i);
    glColor4f(c.x(), c.y(), c.z(), alpha);
    drawMesh(scene.parts[i].mesh, [](const Eigen::Vector3d& p) { return p; });
}

}  // namespace

std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> featureEdges(const Mesh& mesh) {
    // Vertices joined by exact position; each edge (a, b), a < b, with the unit normals of its faces.
    std::map<std::array<double, 3>, int> idOf;
    std::vector<int> id(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Eigen::Vector3d& v = mesh.vertices[i];
        id[i] = idOf.emplace(std::array<double, 3>{v.x(), v.y(), v.z()}, static_cast<int>(i)).first->second;
    }
    std::map<std::pair<int, int>, std::vector<Eigen::Vector3d>> normalsOf;
    for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d n = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
        if (n.norm() == 0) continue;
        for (int k = 0; k < 3; ++k) {
            const int a = id[t[k]], b = id[t[(k + 1) % 3]];
            normalsOf[{std::min(a, b), std::max(a, b)}].push_back(n.normalized());
        }
    }
    const double cosLimit = std::cos(kEdgeAngleDegrees * M_PI / 180.0);
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> edges;
    for (const auto& [edge, normals] : normalsOf) {
        // Open or non-manifold, or two faces at an angle (either winding: |cos|, a crease either way).
        const bool feature = normals.size() != 2 || std::abs(normals[0].dot(normals[1])) < cosLimit;
        if (feature) edges.emplace_back(mesh.vertices[edge.first], mesh.vertices[edge.second]);
    }
    return edges;
}

const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& Renderer::edgesOf(const Mesh& mesh) {
    const auto key = std::make_pair(&mesh, mesh.triangles.size());
    auto it = context_->edges.find(key);
    if (it == context_->edges.end()) it = context_->edges.emplace(key, featureEdges(mesh)).first;
    return it->second;
}

void Renderer::beginFrame(const Camera& camera, const RenderStyle& style) {
    const int w = width_ * supersample_, h = height_ * supersample_;
    if (!OSMesaMakeCurrent(context_->ctx, context_->buffer.data(), GL_UNSIGNED_BYTE, w, h))
        throw std::runtime_error("OSMesaMakeCurrent failed");
    glViewport(0, 0, w, h);
    glClearColor(style.background.x(), style.background.y(), style.background.z(), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glShadeModel(GL_FLAT);
    glEnable(GL_NORMALIZE);
    const double aspect = static_cast<double>(width_) / height_;
    glMatrixMode(GL_PROJECTION);
    const Eigen::Matrix4d proj = camera.projection(aspect);
    glLoadMatrixd(proj.data());
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    setLights();
    const Eigen::Matrix4d view = camera.view();
    glLoadMatrixd(view.data());
}

void Renderer::drawFixedTranslucent(const Scene& scene, const Camera& camera, const RenderStyle& style) {
    // Of each fixed part only its front-most surface is blended over what lies behind it (per part: reset the
    // depth to the moving part's, a depth-only pass, then colour where the depth matches), so a part made of
    // many touching convex pieces does not stack layer on layer, and a housing does not hide the fixed parts
    // inside it. Parts are blended far to near.
    const int w = width_ * supersample_, h = height_ * supersample_;
    std::vector<std::size_t> order;
    for (std::size_t i = 1; i < scene.parts.size(); ++i) order.push_back(i);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return (scene.parts[a].bounds().center() - camera.eye).norm() >
               (scene.parts[b].bounds().center() - camera.eye).norm();
    });
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (std::size_t k = 0; k < order.size(); ++k) {
        if (k > 0) restoreDepth(context_->movingDepth, w, h);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glDepthMask(GL_TRUE);
        glDepthFunc(GL_LESS);
        drawPart(scene, order[k], 1.0f);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_FALSE);
        glDepthFunc(GL_EQUAL);
        drawPart(scene, order[k], static_cast<float>(style.fixedOpacity));
    }
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LEQUAL);
}

void Renderer::drawEdges(const Scene& scene, const Pose& moving, const RenderStyle& style) {
    const Eigen::Vector3d center = scene.rotationCenter();
    glDisable(GL_LIGHTING);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glLineWidth(static_cast<GLfloat>(supersample_));
    for (std::size_t i = 0; i < scene.parts.size(); ++i) {
        // The moving part's edges only where it is seen; the translucent fixed parts' wherever the moving part
        // does not hide them (the depth is the moving part's alone then).
        const Eigen::Vector3f c = 0.45f * partColor(i);
        glColor4f(c.x(), c.y(), c.z(), i == 0 || style.cutaway ? 1.0f : 0.75f);
        glBegin(GL_LINES);
        for (const auto& [a, b] : edgesOf(scene.parts[i].mesh)) {
            const Eigen::Vector3d pa = i == 0 ? applyPose(moving, center, a) : a;
            const Eigen::Vector3d pb = i == 0 ? applyPose(moving, center, b) : b;
            glVertex3d(pa.x(), pa.y(), pa.z());
            glVertex3d(pb.x(), pb.y(), pb.z());
        }
        glEnd();
    }
    glEnable(GL_LIGHTING);
}

Image Renderer::render(const Scene& scene, const Pose& moving, const Camera& camera, const RenderStyle& style) {
    const int w = width_ * supersample_, h = height_ * supersample_;
    beginFrame(camera, style);
    if (style.cutaway) enableCutawayPlane(camera, style.cutawayAxis);
    // Filled faces pushed back a little, so edges on them win the depth test.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    // The moving part, opaque.
    const Eigen::Vector3d center = scene.rotationCenter();
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    const Eigen::Vector3f mc = partColor(0);
    glColor4f(mc.x(), mc.y(), mc.z(), 1.0f);
    drawMesh(scene.moving().mesh, [&](const Eigen::Vector3d& p) { return applyPose(moving, center, p); });
    // Fixed parts: translucent, or opaque and cut away (section view).
    const bool translucent = !style.cutaway && style.fixedOpacity < 1.0;
    if (translucent) {
        context_->movingDepth.resize(static_cast<std::size_t>(w) * h);
        glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, context_->movingDepth.data());
        drawFixedTranslucent(scene, camera, style);
        restoreDepth(context_->movingDepth, w, h);  // edges behind a translucent face show
        glDepthFunc(GL_LEQUAL);
    } else {
        for (std::size_t i = 1; i < scene.parts.size(); ++i) drawPart(scene, i, 1.0f);
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    if (style.edges) drawEdges(scene, moving, style);
    glDisable(GL_CLIP_PLANE0);
    if (style.pathLine.size() >= 2) {
        glDisable(GL_LIGHTING);
        glDisable(GL_DEPTH_TEST);
        glLineWidth(2.0f * static_cast<GLfloat>(supersample_));
        glColor4f(kPathLineColor.x(), kPathLineColor.y(), kPathLineColor.z(), 1.0f);
        glBegin(GL_LINE_STRIP);
        for (const auto& p : style.pathLine) glVertex3d(p.x(), p.y(), p.z());
        glEnd();
        glEnable(GL_DEPTH_TEST);
        glEnable(GL_LIGHTING);
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glFinish();
    return readBack();
}

Image Renderer::readBack() const {
    // Average supersample x supersample blocks; OSMesa's row 0 is the bottom of the image.
    const int w = width_ * supersample_;
    Image out;
    out.width = width_;
    out.height = height_;
    out.rgba.assign(static_cast<std::size_t>(width_) * height_ * 4, 255);
    const int s = supersample_;
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x)
            for (int ch = 0; ch < 3; ++ch) {
                int sum = 0;
                for (int dy = 0; dy < s; ++dy)
                    for (int dx = 0; dx < s; ++dx) {
                        const int sy = (height_ - 1 - y) * s + dy, sx = x * s + dx;
                        sum += context_->buffer[(static_cast<std::size_t>(sy) * w + sx) * 4 + ch];
                    }
                out.rgba[(static_cast<std::size_t>(y) * width_ + x) * 4 + ch] = static_cast<std::uint8_t>(sum / (s * s));
            }
    return out;
}

}  // namespace unbolt::render
