#include "core/detail/VertexTravel.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/detail/GapTravel.h"

namespace unbolt::detail {

double vertexTravel(const btConvexHullShape& moving, const btTransform& tf, const btConvexHullShape& fixed,
                    const WorldMotion& motion, const btVector3* axes, int count, double limit) {
    constexpr int kMaxPoints = 128;
    const int np = moving.getNumPoints();
    if (np > kMaxPoints) return -1.0;
    const btVector3 w = motion.spin * motion.axis;
    btVector3 at[kMaxPoints], velocity[kMaxPoints];
    double across = 0.0;  // the largest distance of a moving vertex from the turn's axis
    for (int i = 0; i < np; ++i) {
        at[i] = tf(moving.getUnscaledPoints()[i]);
        const btVector3 off = at[i] - motion.centre;
        velocity[i] = motion.v + w.cross(off);
        across = std::max(across, static_cast<double>((off - off.dot(motion.axis) * motion.axis).length()));
    }
    const double k0 = 0.5 * across * motion.spin * motion.spin;
    double best = -1.0;
    for (int a = 0; a < count; ++a) {
        const btVector3& u = axes[a];
        const double k = k0 * std::min(1.0, static_cast<double>(u.cross(motion.axis).length()));
        double alo = std::numeric_limits<double>::infinity(), ahi = -alo, vlo = alo, vhi = -alo;
        for (int i = 0; i < np; ++i) {
            const double p = u.dot(at[i]), r = u.dot(velocity[i]);
            alo = std::min(alo, p);
            ahi = std::max(ahi, p);
            vlo = std::min(vlo, r);
            vhi = std::max(vhi, r);
        }
        double blo = std::numeric_limits<double>::infinity(), bhi = -blo;
        for (int j = 0; j < fixed.getNumPoints(); ++j) {
            const double q = u.dot(fixed.getUnscaledPoints()[j]);
            blo = std::min(blo, q);
            bhi = std::max(bhi, q);
        }
        // Moving above fixed along u: its lowest vertex comes down at most at -vlo; below: its highest rises at vhi.
        best = std::max({best, gapTravel(alo - bhi, -vlo, k, limit), gapTravel(blo - ahi, vhi, k, limit)});
    }
    return best;
}

btVector3 flatNormal(const btConvexHullShape& hull) {
    if (hull.getNumPoints() != 3) return btVector3(0, 0, 0);
    const btVector3* p = hull.getUnscaledPoints();
    const btVector3 n = (p[1] - p[0]).cross(p[2] - p[0]);
    const double len = n.length();
    return len > 0 ? n / len : btVector3(0, 0, 0);
}

}  // namespace unbolt::detail
