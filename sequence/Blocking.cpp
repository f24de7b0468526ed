#include "sequence/Blocking.h"

#include <algorithm>
#include <limits>

namespace unbolt::sequence {

namespace {

/// Smallest t >= 0 at which box a translated by t dir overlaps box b (infinity when it never does).
double entryDistance(const Aabb& a, const Aabb& b, const Eigen::Vector3d& dir) {
    double lo = 0.0, hi = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
        // overlap along k: a.min + t d <= b.max and a.max + t d >= b.min
        if (std::abs(dir[k]) < 1e-12) {
            if (a.min[k] > b.max[k] || a.max[k] < b.min[k]) return std::numeric_limits<double>::infinity();
            continue;
        }
        double t0 = (b.min[k] - a.max[k]) / dir[k], t1 = (b.max[k] - a.min[k]) / dir[k];
        if (t0 > t1) std::swap(t0, t1);
        lo = std::max(lo, t0);
        hi = std::min(hi, t1);
        if (lo > hi) return std::numeric_limits<double>::infinity();
    }
    return lo;
}

/// Translation along dir that takes box a past box b (a's lowest point along dir beyond b's highest).
double pastDistance(const Aabb& a, const Aabb& b, const Eigen::Vector3d& dir) {
    double aLow = 0.0, bHigh = 0.0;
    for (int k = 0; k < 3; ++k) {
        aLow += dir[k] * (dir[k] >= 0 ? a.min[k] : a.max[k]);
        bHigh += dir[k] * (dir[k] >= 0 ? b.max[k] : b.min[k]);
    }
    return std::max(0.0, bHigh - aLow);
}

}  // namespace

const std::vector<Eigen::Vector3d>& BlockingAnalysis::directions() {
    static const std::vector<Eigen::Vector3d> dirs = [] {
        std::vector<Eigen::Vector3d> d;
        // Axes first (the usual pulls), then face diagonals, then body diagonals.
        for (int nonzero = 1; nonzero <= 3; ++nonzero)
            for (int x = -1; x <= 1; ++x)
                for (int y = -1; y <= 1; ++y)
                    for (int z = -1; z <= 1; ++z)
                        if ((x != 0) + (y != 0) + (z != 0) == nonzero)
                            d.push_back(Eigen::Vector3d(x, y, z).normalized());
        return d;
    }();
    return dirs;
}

BlockingAnalysis::BlockingAnalysis(const MultiPartAssembly& assembly) : assembly_(assembly) {
    for (const auto& part : assembly.scene->parts) boxes_.push_back(part.bounds());
}

const CollisionChecker& BlockingAnalysis::pair(std::size_t part, std::size_t other) {
    auto& slot = pairs_[{part, other}];
    if (!slot) {
        slot = std::make_unique<CollisionChecker>(subScene(*assembly_.scene, part, {other}), assembly_.tolerance);
        ++built_;
    }
    return *slot;
}

double BlockingAnalysis::startDepth(std::size_t part, std::size_t other) {
    return pair(part, other).penetrationDepth(Pose{});
}

double BlockingAnalysis::pullTravel(std::size_t part, std::size_t other, const Eigen::Vector3d& dir, double limit) {
    const CollisionChecker& checker = pair(part, other);
    // Conservative advancement: each step goes as far as no piece pair can get deeper than the tolerance (a face
    // sliding on a face or leaving it does not limit it); a step below `stuck` is a contact that holds the part.
    const double stuck = 1e-6 * assembly_.scale;
    double t = 0.0;
    for (int i = 0; i < 256; ++i) {
        Pose pose;
        pose.translation = t * dir;
        const double free = checker.contactTravel(pose, dir, 0.0, limit - t, assembly_.tolerance);
        if (free < stuck) return t;
        if (t + free >= limit) return limit;
        t += free;
    }
    return t;  // not proven free: count it as stopped there
}

BlockingReport BlockingAnalysis::analyse(std::size_t part, const std::vector<bool>& present) {
    BlockingReport report;
    Aabb rest;
    std::vector<std::size_t> others;
    for (std::size_t i = 0; i < present.size(); ++i)
        if (present[i] && i != part) {
            others.push_back(i);
            rest.add(boxes_[i]);
        }
    const Aabb& box = boxes_[part];
    const double margin = 5e-2 * assembly_.scale;  // past the boxes by a visible gap
    for (const Eigen::Vector3d& dir : directions()) {
        const double escape = pastDistance(box, rest, dir) + margin;
        // Others in the order the swept box reaches them; stop once the nearest hit comes before the next box.
        std::vector<std::pair<double, std::size_t>> reached;
        for (std::size_t o : others) {
            const double e = entryDistance(box, boxes_[o], dir);
            if (e < escape) reached.push_back({e, o});
        }
        std::sort(reached.begin(), reached.end());
        double best = escape;
        std::size_t blocker = present.size();
        for (const auto& [entry, o] : reached) {
            if (entry >= best) break;
            const double t = pullTravel(part, o, dir, best);
            if (t < best) {
                best = t;
                blocker = o;
            }
        }
        if (blocker == present.size())
            report.free.push_back({dir, escape});
        else
            report.blockers.push_back(blocker);
    }
    std::stable_sort(report.free.begin(), report.free.end(),
                     [](const FreePull& a, const FreePull& b) { return a.length < b.length; });
    std::sort(report.blockers.begin(), report.blockers.end());
    report.blockers.erase(std::unique(report.blockers.begin(), report.blockers.end()), report.blockers.end());
    return report;
}

}  // namespace unbolt::sequence
