#include "assets/Primitives.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace unbolt::assets {

namespace {

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

// ---------------------------------------------------------------------------------------------
// 2-D
// ---------------------------------------------------------------------------------------------

Polygon2 regularPolygon(int n, double radius, RadiusKind kind, double phase, const Vec2& center) {
    if (n < 3 || !(radius > 0.0)) throw std::invalid_argument("regularPolygon: need n >= 3 and radius > 0");
    const double step = 2.0 * kPi / n;
    const double R = kind == RadiusKind::Inscribed ? radius / std::cos(0.5 * step) : radius;
    Polygon2 poly;
    poly.reserve(n);
    for (int k = 0; k < n; ++k) {
        const double a = phase + (k - 0.5) * step;
        poly.push_back(center + R * Vec2(std::cos(a), std::sin(a)));
    }
    return poly;
}

Polygon2 rectangle(const Vec2& min, const Vec2& max) {
    return {Vec2(min.x(), min.y()), Vec2(max.x(), min.y()), Vec2(max.x(), max.y()), Vec2(min.x(), max.y())};
}

Polygon2 clipHalfPlane(const Polygon2& poly, const Vec2& normal, double offset) {
    Polygon2 out;
    const std::size_t n = poly.size();
    if (n == 0) return out;
    double scale = 1.0;
    for (const auto& p : poly) scale = std::max(scale, p.cwiseAbs().maxCoeff());
    const double eps = 1e-12 * scale * std::max(1.0, normal.norm());
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2& a = poly[i];
        const Vec2& b = poly[(i + 1) % n];
        const double da = normal.dot(a) - offset;
        const double db = normal.dot(b) - offset;
        if (da <= eps) out.push_back(a);
        if ((da < -eps && db > eps) || (da > eps && db < -eps)) out.push_back(a + (b - a) * (da / (da - db)));
    }
    // Drop near-duplicate consecutive vertices.
    Polygon2 clean;
    for (const auto& p : out)
        if (clean.empty() || (p - clean.back()).norm() > 1e-10 * scale) clean.push_back(p);
    while (clean.size() > 1 && (clean.front() - clean.back()).norm() <= 1e-10 * scale) clean.pop_back();
    if (clean.size() < 3) clean.clear();
    return clean;
}

Polygon2 intersect(const Polygon2& a, const Polygon2& b) {
    if (a.empty() || b.empty()) return {};
    Polygon2 out = a;
    const std::size_t n = b.size();
    for (std::size_t i = 0; i < n && !out.empty(); ++i) {
        const Vec2 e = b[(i + 1) % n] - b[i];
        const Vec2 normal(e.y(), -e.x());  // outward for a counter-clockwise polygon
        out = clipHalfPlane(out, normal, normal.dot(b[i]));
    }
    return out;
}

std::vector<Polygon2> subtract(const Polygon2& poly, const Polygon2& cut) {
    const Polygon2 overlap = intersect(poly, cut);
    if (overlap.empty() || area(overlap) <= 1e-12) return {poly};
    // Each piece lies outside one edge of `cut` and inside the edges before it; the order of the edges
    // decides the shapes. Try every cyclic start and keep the decomposition whose thinnest piece is
    // thickest (fewer slivers).
    std::vector<Polygon2> best;
    double bestWidth = -1.0;
    const std::size_t n = cut.size();
    for (std::size_t start = 0; start < n; ++start) {
        std::vector<Polygon2> result;
        Polygon2 rest = poly;
        for (std::size_t k = 0; k < n && !rest.empty(); ++k) {
            const std::size_t i = (start + k) % n;
            const Vec2 e = cut[(i + 1) % n] - cut[i];
            const Vec2 normal(e.y(), -e.x());
            const double offset = normal.dot(cut[i]);
            Polygon2 outside = clipHalfPlane(rest, -normal, -offset);
            if (!outside.empty() && area(outside) > 1e-12) result.push_back(outside);
            rest = clipHalfPlane(rest, normal, offset);
        }
        double w = std::numeric_limits<double>::infinity();
        for (const auto& r : result) w = std::min(w, width(r));
        if (w > bestWidth) {
            bestWidth = w;
            best = std::move(result);
        }
    }
    return best;
}

double area(const Polygon2& poly) {
    double a = 0.0;
    for (std::size_t i = 0; i < poly.size(); ++i) a += cross2(poly[i], poly[(i + 1) % poly.size()]);
    return 0.5 * a;
}

Polygon2 convexHull(std::vector<Vec2> pts) {
    std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    if (pts.size() < 3) return pts;
    Polygon2 h(2 * pts.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        while (k >= 2 && cross2(h[k - 1] - h[k - 2], pts[i] - h[k - 2]) <= 0) --k;
        h[k++] = pts[i];
    }
    for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross2(h[k - 1] - h[k - 2], pts[i - 1] - h[k - 2]) <= 0) --k;
        h[k++] = pts[i - 1];
    }
    h.resize(k - 1);
    return h;
}

double width(const Polygon2& poly) {
    double best = std::numeric_limits<double>::infinity();
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
        Vec2 e = poly[(i + 1) % n] - poly[i];
        if (e.norm() < 1e-12) continue;
        const Vec2 normal = Vec2(e.y(), -e.x()).normalized();
        double lo = 0.0;
        for (const auto& p : poly) lo = std::min(lo, normal.dot(p - poly[i]));
        best = std::min(best, -lo);
    }
    return best;
}

double Hole::reach() const {
    double r = 0.0;
    for (const auto& p : boundary) r = std::max(r, (p - center).norm());
    return r;
}

Hole roundHole(const Vec2& center, double radius, int segments, double phase) {
    return Hole{center, regularPolygon(segments, radius, RadiusKind::Inscribed, phase, center)};
}

std::vector<Polygon2> decomposePlate(const Polygon2& outer, const std::vector<Hole>& holes) {
    std::vector<Polygon2> pieces;
    if (holes.empty()) {
        pieces.push_back(outer);
        return pieces;
    }
    for (std::size_t j = 0; j < holes.size(); ++j) {
        const Hole& hj = holes[j];
        const double wj = hj.reach() * hj.reach();
        Polygon2 cell = outer;
        for (std::size_t k = 0; k < holes.size() && !cell.empty(); ++k) {
            if (k == j) continue;
            const Hole& hk = holes[k];
            const double wk = hk.reach() * hk.reach();
            // |p - cj|^2 - wj <= |p - ck|^2 - wk
            const Vec2 normal = 2.0 * (hk.center - hj.center);
            const double offset = hk.center.squaredNorm() - hj.center.squaredNorm() - wk + wj;
            cell = clipHalfPlane(cell, normal, offset);
        }
        const Vec2& c = hj.center;
        const std::size_t n = hj.boundary.size();
        for (std::size_t i = 0; i < n; ++i) {
            const Vec2& a = hj.boundary[i];
            const Vec2& b = hj.boundary[(i + 1) % n];
            const Vec2 u = a - c, w = b - c;
            Polygon2 piece = cell;
            // counter-clockwise of ray c->a
            piece = clipHalfPlane(piece, Vec2(u.y(), -u.x()), Vec2(u.y(), -u.x()).dot(c));
            // clockwise of ray c->b
            piece = clipHalfPlane(piece, Vec2(-w.y(), w.x()), Vec2(-w.y(), w.x()).dot(c));
            // beyond the edge a->b (outward normal of a counter-clockwise loop)
            const Vec2 e = b - a;
            const Vec2 ne(e.y(), -e.x());
            piece = clipHalfPlane(piece, -ne, -ne.dot(a));
            if (!piece.empty() && area(piece) > 1e-9) pieces.push_back(piece);
        }
    }
    return pieces;
}

// ---------------------------------------------------------------------------------------------
// 3-D
// ---------------------------------------------------------------------------------------------

Polytope Polytope::box(const Vec3& mn, const Vec3& mx) { return prism(rectangle(mn.head<2>(), mx.head<2>()), mn.z(), mx.z()); }

Polytope Polytope::prism(const Polygon2& poly, double z0, double z1) {
    std::vector<Vec3> a, b;
    for (const auto& p : poly) {
        a.emplace_back(p.x(), p.y(), z0);
        b.emplace_back(p.x(), p.y(), z1);
    }
    return loft(a, b);
}

Polytope Polytope::loft(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    if (a.size() != b.size() || a.size() < 3) throw std::invalid_argument("Polytope::loft: loops of equal size >= 3");
    Polytope p;
    const std::size_t n = a.size();
    p.faces.push_back(std::vector<Vec3>(a.rbegin(), a.rend()));
    p.faces.push_back(b);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        p.faces.push_back({a[i], a[j], b[j], b[i]});
    }
    // Orientation is fixed in toMesh (face normals are compared with the centroid).
    return p;
}

Polytope Polytope::clipped(const Vec3& normal, double offset) const {
    double scale = 1.0;
    for (const auto& f : faces)
        for (const auto& v : f) scale = std::max(scale, v.cwiseAbs().maxCoeff());
    const double eps = 1e-11 * scale * std::max(1.0, normal.norm());
    bool anyOut = false, anyIn = false;
    for (const auto& f : faces)
        for (const auto& v : f) {
            const double d = normal.dot(v) - offset;
            anyOut |= d > eps;
            anyIn |= d < -eps;
        }
    if (!anyOut) return *this;
    if (!anyIn) return Polytope{};
    Polytope out;
    std::vector<Vec3> capPoints;
    for (const auto& f : faces) {
        std::vector<Vec3> loop;
        const std::size_t n = f.size();
        for (std::size_t i = 0; i < n; ++i) {
            const Vec3& a = f[i];
            const Vec3& b = f[(i + 1) % n];
            const double da = normal.dot(a) - offset;
            const double db = normal.dot(b) - offset;
            if (da <= eps) loop.push_back(a);
            if (std::abs(da) <= eps) capPoints.push_back(a);
            if ((da < -eps && db > eps) || (da > eps && db < -eps)) {
                const Vec3 x = a + (b - a) * (da / (da - db));
                loop.push_back(x);
                capPoints.push_back(x);
            }
        }
        if (loop.size() >= 3) out.faces.push_back(loop);
    }
    // Cap: unique points sorted by angle around their centroid in the plane.
    std::vector<Vec3> unique;
    for (const auto& p : capPoints) {
        bool dup = false;
        for (const auto& q : unique) dup |= (p - q).norm() <= 1e-9 * scale;
        if (!dup) unique.push_back(p);
    }
    if (unique.size() >= 3) {
        Vec3 c = Vec3::Zero();
        for (const auto& p : unique) c += p;
        c /= static_cast<double>(unique.size());
        const Vec3 nz = normal.normalized();
        Vec3 ex = nz.unitOrthogonal();
        Vec3 ey = nz.cross(ex);
        std::sort(unique.begin(), unique.end(), [&](const Vec3& p, const Vec3& q) {
            return std::atan2((p - c).dot(ey), (p - c).dot(ex)) < std::atan2((q - c).dot(ey), (q - c).dot(ex));
        });
        out.faces.push_back(unique);  // counter-clockwise about +normal: outward
    }
    return out;
}

Polytope Polytope::transformed(const Eigen::Isometry3d& T) const {
    Polytope p = *this;
    for (auto& f : p.faces)
        for (auto& v : f) v = T * v;
    return p;
}

Mesh Polytope::toMesh() const {
    Mesh mesh;
    if (empty()) return mesh;
    double scale = 1.0;
    Vec3 centroid = Vec3::Zero();
    std::size_t count = 0;
    for (const auto& f : faces)
        for (const auto& v : f) {
            scale = std::max(scale, v.cwiseAbs().maxCoeff());
            centroid += v;
            ++count;
        }
    centroid /= static_cast<double>(count);
    const double weld = 1e-9 * scale;
    // Weld vertices.
    std::vector<std::vector<int>> loops;
    for (const auto& f : faces) {
        std::vector<int> loop;
        for (const auto& v : f) {
            int idx = -1;
            for (std::size_t k = 0; k < mesh.vertices.size(); ++k)
                if ((mesh.vertices[k] - v).norm() <= weld) {
                    idx = static_cast<int>(k);
                    break;
                }
            if (idx < 0) {
                idx = static_cast<int>(mesh.vertices.size());
                mesh.vertices.push_back(v);
            }
            if (loop.empty() || loop.back() != idx) loop.push_back(idx);
        }
        while (loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();
        if (loop.size() >= 3) loops.push_back(loop);
    }
    // Vertices in the interior of an edge of some face are not polytope vertices: drop them everywhere.
    std::set<int> interior;
    for (const auto& loop : loops) {
        const std::size_t n = loop.size();
        for (std::size_t i = 0; i < n; ++i) {
            const Vec3& p = mesh.vertices[loop[(i + n - 1) % n]];
            const Vec3& q = mesh.vertices[loop[i]];
            const Vec3& r = mesh.vertices[loop[(i + 1) % n]];
            const double len = (r - p).norm();
            if (len > 0 && (q - p).cross(r - p).norm() / len <= 1e-9 * scale && (q - p).dot(r - q) > 0)
                interior.insert(loop[i]);
        }
    }
    for (auto& loop : loops) {
        std::vector<int> kept;
        for (int v : loop)
            if (!interior.count(v)) kept.push_back(v);
        loop = kept;
    }
    // Fan triangulation with outward orientation.
    std::vector<std::array<int, 3>> tris;
    for (const auto& loop : loops) {
        if (loop.size() < 3) continue;
        Vec3 nrm = Vec3::Zero(), fc = Vec3::Zero();
        for (std::size_t i = 0; i < loop.size(); ++i) {
            const Vec3& a = mesh.vertices[loop[i]];
            const Vec3& b = mesh.vertices[loop[(i + 1) % loop.size()]];
            nrm += a.cross(b);
            fc += a;
        }
        fc /= static_cast<double>(loop.size());
        const bool flip = nrm.dot(fc - centroid) < 0;
        for (std::size_t i = 1; i + 1 < loop.size(); ++i) {
            std::array<int, 3> t{loop[0], loop[i], loop[i + 1]};
            if (flip) std::swap(t[1], t[2]);
            tris.push_back(t);
        }
    }
    // Compact vertex indices (interior vertices removed).
    std::vector<int> remap(mesh.vertices.size(), -1);
    Mesh out;
    for (auto& t : tris)
        for (int& v : t) {
            if (remap[v] < 0) {
                remap[v] = static_cast<int>(out.vertices.size());
                out.vertices.push_back(mesh.vertices[v]);
            }
            v = remap[v];
        }
    out.triangles = std::move(tris);
    return out;
}

// ---------------------------------------------------------------------------------------------
// Solids
// ---------------------------------------------------------------------------------------------

Polytope cylinder(int segments, double radius, RadiusKind kind, double z0, double z1, double phase) {
    return Polytope::prism(regularPolygon(segments, radius, kind, phase), z0, z1);
}

std::vector<Polytope> plateWithHoles(const Polygon2& outer, const std::vector<Hole>& holes, double z0, double z1) {
    std::vector<Polytope> out;
    for (const auto& poly : decomposePlate(outer, holes)) out.push_back(Polytope::prism(poly, z0, z1));
    return out;
}

std::vector<Polytope> tube(int segments, double innerRadius, double outerRadius, RadiusKind outerKind, double z0,
                           double z1, double phase) {
    return plateWithHoles(regularPolygon(segments, outerRadius, outerKind, phase),
                          {roundHole(Vec2::Zero(), innerRadius, segments, phase)}, z0, z1);
}

std::vector<Polytope> ringSegments(const Polygon2& section, double a0, double a1, int segments, bool inscribed) {
    std::vector<Polytope> out;
    const double step = (a1 - a0) / segments;
    const double s = inscribed ? 1.0 / std::cos(0.5 * std::abs(step)) : 1.0;
    auto loopAt = [&](double a) {
        std::vector<Vec3> loop;
        for (const auto& p : section) loop.emplace_back(s * p.x() * std::cos(a), s * p.x() * std::sin(a), p.y());
        return loop;
    };
    for (int k = 0; k < segments; ++k) out.push_back(Polytope::loft(loopAt(a0 + k * step), loopAt(a0 + (k + 1) * step)));
    return out;
}

PartBuilder& PartBuilder::add(const Polytope& piece, const Eigen::Isometry3d& T) {
    if (!piece.empty()) pieces_.push_back(piece.transformed(T));
    return *this;
}

PartBuilder& PartBuilder::add(const std::vector<Polytope>& pieces, const Eigen::Isometry3d& T) {
    for (const auto& p : pieces) add(p, T);
    return *this;
}

Part PartBuilder::build(double unit) const {
    Part part;
    part.name = name_;
    part.source = "built-in";
    for (const auto& poly : pieces_) {
        Mesh m = poly.toMesh();
        for (auto& v : m.vertices) v *= unit;
        ConvexPiece piece;
        piece.points = m.vertices;
        piece.triangles = m.triangles;
        part.pieces.push_back(std::move(piece));
        part.mesh.append(m);
    }
    return part;
}

// ---------------------------------------------------------------------------------------------
// Transforms
// ---------------------------------------------------------------------------------------------

Eigen::Isometry3d translation(const Vec3& t) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = t;
    return T;
}

Eigen::Isometry3d rotation(const Vec3& axis, double angle, const Vec3& t) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
    T.translation() = t;
    return T;
}

Eigen::Isometry3d ringInXz(const Vec3& center) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    T.translation() = center;
    return T;
}

Eigen::Isometry3d alongAxis(const Vec3& axis, const Vec3& origin) {
    const Vec3 z = axis.normalized();
    const Vec3 x = z.unitOrthogonal();
    const Vec3 y = z.cross(x);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear().col(0) = x;
    T.linear().col(1) = y;
    T.linear().col(2) = z;
    T.translation() = origin;
    return T;
}

Mesh transformed(const Mesh& mesh, const Eigen::Isometry3d& T) {
    Mesh m = mesh;
    for (auto& v : m.vertices) v = T * v;
    if (T.linear().determinant() < 0)
        for (auto& t : m.triangles) std::swap(t[1], t[2]);
    return m;
}

ConvexPiece transformed(const ConvexPiece& piece, const Eigen::Isometry3d& T) {
    ConvexPiece p = piece;
    for (auto& v : p.points) v = T * v;
    if (T.linear().determinant() < 0)
        for (auto& t : p.triangles) std::swap(t[1], t[2]);
    return p;
}

Part transformed(const Part& part, const Eigen::Isometry3d& T) {
    Part p = part;
    p.mesh = transformed(part.mesh, T);
    for (auto& piece : p.pieces) piece = transformed(piece, T);
    return p;
}

Part scaled(const Part& part, double factor) {
    Part p = part;
    for (auto& v : p.mesh.vertices) v *= factor;
    for (auto& piece : p.pieces)
        for (auto& v : piece.points) v *= factor;
    return p;
}

}  // namespace unbolt::assets
