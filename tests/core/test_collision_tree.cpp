// The collision checker's tree walk (both trees, every pruning) against brute force over all piece pairs:
// seeded poses near contact (touching, slightly penetrating, a few tolerances away) on the gear of bench_load
// at 10k triangles (one box piece in a tooth gap) and on a moving part of many surface pieces (an open tube in
// a ringed pipe). A pruning that dropped a pair which could be deeper than the tolerance, or closer than the
// search radius, changes isValid / penetrationDepth / signedDistance, or lets freeTravel / contactTravel run
// past the first contact that brute force finds along the motion.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/BulletShapes.h"
#include "core/CollisionChecker.h"
#include "core/Decomposition.h"
#include "tests/core/TestGeometry.h"

using namespace unbolt;

namespace {

/// Every (moving piece, fixed piece) pair, with GJK / EPA exactly as the checker calls them; only pairs whose
/// axis-aligned boxes are more than `grow` apart are passed over (their distance is larger than `grow`).
class BruteForce {
public:
    BruteForce(const Scene& scene, double tolerance) : tolerance_(tolerance), center_(scene.rotationCenter()) {
        for (const auto& piece : scene.moving().pieces) {
            moving_.push_back(detail::makeHullShape(piece.points));
            double r = 0;
            for (const auto& p : piece.points) r = std::max(r, (p - center_).norm());
            radius_.push_back(r);
            radiusAll_ = std::max(radiusAll_, r);
        }
        for (std::size_t i = 1; i < scene.parts.size(); ++i)
            for (const auto& piece : scene.parts[i].pieces) {
                fixed_.push_back(detail::makeHullShape(piece.points));
                btVector3 lo, hi;
                fixed_.back()->getAabb(identity_, lo, hi);
                fixedBox_.push_back({lo, hi});
            }
    }

    /// f(movingShape, tf, fixedShape, movingIndex) for each pair within `grow` by their boxes.
    template <typename F>
    void pairs(const Pose& pose, double grow, F&& f) const {
        const btTransform tf = detail::movingTransform(pose, center_);
        for (std::size_t m = 0; m < moving_.size(); ++m) {
            btVector3 lo, hi;
            moving_[m]->getAabb(tf, lo, hi);
            for (std::size_t k = 0; k < fixed_.size(); ++k) {
                const auto& [flo, fhi] = fixedBox_[k];
                bool apart = false;
                for (int a = 0; a < 3; ++a) apart = apart || flo[a] > hi[a] + grow || fhi[a] < lo[a] - grow;
                if (!apart) f(*moving_[m], tf, *fixed_[k], m);
            }
        }
    }

    double depth(const Pose& pose) const {
        double deepest = 0;
        pairs(pose, 0.0, [&](const btConvexShape& m, const btTransform& tf, const btConvexShape& f, std::size_t) {
            deepest = std::max(deepest, detail::pairDepth(m, tf, f, identity_));
        });
        return deepest;
    }

    double signedDistance(const Pose& pose, double radius) const {
        double best = radius;
        pairs(pose, radius, [&](const btConvexShape& m, const btTransform& tf, const btConvexShape& f, std::size_t) {
            btGjkEpaSolver2::sResults r;
            best = std::min(best, detail::pairDistance(m, tf, f, identity_, r) ? static_cast<double>(r.distance)
                                                                               : -detail::overlapDepth(m, tf, f, identity_));
        });
        return best;
    }

    /// The smallest per-pair bound of freeTravel (gap over approach rate along GJK's normal), or -1 when a pair is
    /// deeper than the tolerance.
    double freeTravel(const Pose& pose, const Eigen::Vector3d& dir, double radius) const {
        double travel = radius;
        bool deep = false;
        const btVector3 u = detail::toBt(dir);
        pairs(pose, radius, [&](const btConvexShape& m, const btTransform& tf, const btConvexShape& f, std::size_t) {
            btGjkEpaSolver2::sResults r;
            if (detail::pairDistance(m, tf, f, identity_, r)) {
                const double rate = r.distance > 1e-6 * tolerance_ ? -u.dot(tf.getBasis() * r.normal) : 1.0;
                if (rate > 1e-12) travel = std::min(travel, static_cast<double>(r.distance) / rate);
                return;
            }
            deep = deep || detail::overlapDepth(m, tf, f, identity_) > tolerance_;
            travel = std::min(travel, 0.0);
        });
        return deep ? -1.0 : travel;
    }

    /// The smallest per-pair bound of contactTravel, or -1 when a pair is deeper than the tolerance.
    double contactTravel(const Pose& pose, const Eigen::Vector3d& velocity, double spin, double radius,
                         double limit) const {
        const btVector3 v = detail::toBt(velocity);
        double travel = (radius + limit) / (velocity.norm() + spin * radiusAll_);
        bool deep = false;
        pairs(pose, radius, [&](const btConvexShape& m, const btTransform& tf, const btConvexShape& f, std::size_t i) {
            auto closing = [&](const btVector3& n) { return -n.dot(v) + spin * radius_[i]; };
            btGjkEpaSolver2::sResults r;
            double sd = 0.0, rate = velocity.norm() + spin * radius_[i];
            if (detail::pairDistance(m, tf, f, identity_, r)) {
                sd = r.distance;
                if (sd > 1e-6 * tolerance_) rate = closing(tf.getBasis() * r.normal);
            } else if (btGjkEpaSolver2::Penetration(&m, tf, &f, identity_, detail::gjkGuess(tf, identity_), r, false)) {
                sd = std::min(0.0, static_cast<double>(r.distance));
                deep = deep || -sd > tolerance_;
                rate = closing(tf.getBasis() * r.normal);
            }
            if (rate > 1e-12 * (velocity.norm() + spin * radiusAll_))
                travel = std::min(travel, std::max(0.0, (sd + limit) / rate));
        });
        return deep ? -1.0 : travel;
    }

private:
    double tolerance_;
    Eigen::Vector3d center_;
    btTransform identity_ = btTransform::getIdentity();
    std::vector<std::unique_ptr<btConvexHullShape>> moving_, fixed_;
    std::vector<std::pair<btVector3, btVector3>> fixedBox_;
    std::vector<double> radius_;
    double radiusAll_ = 0;
};

Part surfacePart(const std::string& name, const Mesh& mesh) {
    Part p;
    p.name = name;
    p.source = "test";
    p.mesh = mesh;
    p.pieces = surfacePieces(mesh);
    return p;
}

Pose moved(const Pose& p, const Eigen::Vector3d& velocity, const Eigen::Vector3d& axis, double spin, double s) {
    Pose q = p;
    q.translation += s * velocity;
    q.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(s * spin, axis)) * p.rotation;
    return q;
}

/// Poses near contact: along a seeded direction (and a small seeded turn) the first contact found by bisection on
/// the brute-force depth, then moved back or on by a few tolerances.
std::vector<Pose> posesNearContact(const BruteForce& brute, double tolerance, double reach, double turn, int count,
                                   std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double offsets[] = {-4.0, -1.5, -0.6, 0.0, 0.0, 0.4, 0.9, 1.6, 3.0};  // in tolerances, + = deeper
    std::vector<Pose> poses;
    for (int attempt = 0; attempt < 100 * count && static_cast<int>(poses.size()) < 9 * count; ++attempt) {
        const Eigen::Vector3d dir = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
        const Eigen::Vector3d axis = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
        Pose base;
        base.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(turn * u(rng), axis));
        auto at = [&](double s) {
            Pose p = base;
            p.translation = s * dir;
            return p;
        };
        if (brute.depth(at(0)) > 0 || brute.depth(at(reach)) == 0) continue;
        double lo = 0, hi = reach;
        for (int i = 0; i < 40; ++i) (brute.depth(at(0.5 * (lo + hi))) > 0 ? hi : lo) = 0.5 * (lo + hi);
        for (double k : offsets) poses.push_back(at(hi + k * tolerance * (1.0 + 0.2 * u(rng))));
    }
    return poses;
}

/// Every query of the checker against brute force at each pose.
void compareWithBruteForce(const std::shared_ptr<Scene>& scene, double tolerance, double reach, double turn, int count,
                           std::uint64_t seed) {
    const CollisionChecker checker(scene, tolerance);
    const BruteForce brute(*scene, tolerance);
    const auto poses = posesNearContact(brute, tolerance, reach, turn, count, seed);
    std::mt19937_64 rng(seed + 1);
    std::normal_distribution<double> g(0.0, 1.0);
    const double radius = 5 * tolerance;
    int valid = 0, invalid = 0, limited = 0;
    for (const Pose& pose : poses) {
        const double depth = brute.depth(pose);
        ASSERT_EQ(checker.isValid(pose), depth <= tolerance) << "brute depth " << depth;
        valid += depth <= tolerance;
        invalid += depth > tolerance;
        ASSERT_NEAR(checker.penetrationDepth(pose), depth, 1e-12);
        ASSERT_NEAR(checker.signedDistance(pose, radius), brute.signedDistance(pose, radius), 1e-12);
        const double clearance = checker.clearance(pose, radius);
        if (depth > tolerance) {
            ASSERT_LT(clearance, -tolerance);
        } else {
            ASSERT_NEAR(clearance, brute.signedDistance(pose, radius), 1e-12);
        }

        const Eigen::Vector3d dir = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
        const double free = checker.freeTravel(pose, dir, radius);
        const double freeBound = brute.freeTravel(pose, dir, radius);
        if (freeBound < 0) {
            ASSERT_LT(free, 0.0);
        } else {
            ASSERT_GE(free, freeBound - 1e-12);  // a visited pair gives what brute force gives
            // and no pair skipped could have come closer: no penetration along the way
            for (int k = 1; k <= 8 && free > 0; ++k) {
                Pose q = pose;
                q.translation += (free * k / 8) * dir;
                ASSERT_LE(brute.depth(q), std::max(depth, 1e-9 * tolerance)) << "freeTravel " << free;
            }
            limited += free < radius;
        }

        const Eigen::Vector3d velocity = 0.5 * Eigen::Vector3d(g(rng), g(rng), g(rng));
        const Eigen::Vector3d axis = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
        const double spin = std::abs(g(rng)) * 0.01, limit = 0.5 * tolerance;
        const double travel = checker.contactTravel(pose, velocity, spin, radius, limit);
        const double travelBound = brute.contactTravel(pose, velocity, spin, radius, limit);
        if (travelBound < 0) {
            ASSERT_LT(travel, 0.0);
        } else if (depth <= limit) {
            ASSERT_GE(travel, travelBound - 1e-12);
            for (int k = 1; k <= 8; ++k)
                ASSERT_LE(brute.depth(moved(pose, velocity, axis, spin, travel * k / 8)), limit * (1 + 1e-9))
                    << "contactTravel " << travel;
            // Turning about the part's own long axis z (as it is posed): the tree's nodes are bounded by their
            // distance from that axis; still no pose along the bound deeper than the limit.
            const Eigen::Vector3d own = pose.rotation * Eigen::Vector3d::UnitZ();
            const double spinOwn = 20 * spin;
            const double travelOwn = checker.contactTravel(pose, velocity, (spinOwn * own).eval(), radius, limit);
            ASSERT_GE(travelOwn, 0.0);
            for (int k = 1; k <= 8; ++k)
                ASSERT_LE(brute.depth(moved(pose, velocity, own, spinOwn, travelOwn * k / 8)), limit * (1 + 1e-9))
                    << "contactTravel about the part's axis " << travelOwn;
        }
    }
    // The poses cover both verdicts and motions that contact limits.
    ASSERT_EQ(static_cast<int>(poses.size()), 9 * count);
    EXPECT_GT(valid, count);
    EXPECT_GT(invalid, count / 2);
    EXPECT_GT(limited, count / 2);
}

}  // namespace

TEST(CollisionTree, GearAtTenThousandTrianglesMatchesBruteForce) {
    // bench_load's gear at 10k: 24 teeth, arcs of 8 segments, 6 rings (10,752 surface pieces), a box in a gap.
    const Mesh gear = gearMesh(20.0, 24.0, 10.0, 24, 8, 6);
    Mesh box = boxMesh(Eigen::Vector3d(20.2, -0.7, -5.0), Eigen::Vector3d(23.0, 0.7, 15.0));
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.2 * 2 * M_PI / 24, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (auto& v : box.vertices) v = rot * v;
    Part probe;
    probe.name = "box";
    probe.mesh = box;
    probe.pieces.push_back(ConvexPiece::fromMesh(box));
    auto scene = test::twoPartScene(probe, surfacePart("gear", gear));
    ASSERT_GT(scene->parts[1].pieces.size(), 10000u);
    compareWithBruteForce(scene, 0.005, 1.0, 0.02, 12, 18);
}

TEST(CollisionTree, ManyPieceMovingPartMatchesBruteForce) {
    // An open tube of 288 surface pieces (24-gon, apothem 4, 20 long) in a ringed 24-gon pipe (bore apothem 4.1).
    Mesh tube = openTubeMesh(4.0, 20.0, 24, 6);
    for (auto& v : tube.vertices) v.z() += 90.0;
    auto scene = test::twoPartScene(surfacePart("tube", tube), surfacePart("pipe", pipeMesh(4.1, 8.0, 200.0, 24, 10)));
    ASSERT_GT(scene->parts[0].pieces.size(), 200u);
    compareWithBruteForce(scene, 0.005, 0.5, 0.03, 5, 7);
}

TEST(CollisionTree, ManyPieceMovingPartAgainstSolidPieces) {
    // The same tube among solid boxes (their face normals are tested too): four blocks around it, one across.
    Mesh tube = openTubeMesh(4.0, 20.0, 24, 6);
    Part blocks;
    blocks.name = "blocks";
    for (const auto& [lo, hi] : std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>{
             {{4.3, -2, 0}, {6, 2, 20}}, {{-6, -2, 0}, {-4.3, 2, 20}}, {{-2, 4.3, 0}, {2, 6, 20}},
             {{-2, -6, 5}, {2, -4.3, 15}}, {{-1, -1, 20.1}, {1, 1, 22}}}) {
        Mesh b = boxMesh(lo, hi);
        const Eigen::Matrix3d r = Eigen::AngleAxisd(0.01, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
        const Eigen::Vector3d c = 0.5 * (lo + hi);
        for (auto& v : b.vertices) v = c + r * (v - c);
        blocks.pieces.push_back(ConvexPiece::fromMesh(b));
        blocks.mesh = b;  // (the mesh is not used by the checker)
    }
    auto scene = test::twoPartScene(surfacePart("tube", tube), blocks);
    compareWithBruteForce(scene, 0.005, 1.0, 0.03, 8, 11);
}

TEST(CollisionTree, SolidPiecesOnBothSidesMatchBruteForce) {
    // A plus-shaped solid part (two boxes, slightly turned) among the blocks above: every contact is between
    // two complete hulls, which the separating axis theorem judges instead of EPA (face and edge contacts).
    const Eigen::Matrix3d r = Eigen::AngleAxisd(0.02, Eigen::Vector3d(3, -1, 2).normalized()).toRotationMatrix();
    Part plus;
    plus.name = "plus";
    for (const auto& [lo, hi] : std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>{
             {{-3.5, -1.5, 1}, {3.5, 1.5, 19}}, {{-1.5, -3.5, 2}, {1.5, 3.5, 18}}}) {
        Mesh b = boxMesh(lo, hi);
        for (auto& v : b.vertices) v = r * v;
        plus.pieces.push_back(ConvexPiece::fromMesh(b));
        plus.mesh = b;
    }
    Part blocks;
    blocks.name = "blocks";
    for (const auto& [lo, hi] :
         std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>{{{4.3, -2, 0}, {6, 2, 20}},
                                                                  {{-6, -2, 0}, {-4.3, 2, 20}},
                                                                  {{-2, 4.3, 0}, {2, 6, 20}},
                                                                  {{-2, -6, 5}, {2, -4.3, 15}},
                                                                  {{-1, -1, 20.1}, {1, 1, 22}}}) {
        Mesh b = boxMesh(lo, hi);
        blocks.pieces.push_back(ConvexPiece::fromMesh(b));
        blocks.mesh = b;
    }
    auto scene = test::twoPartScene(plus, blocks);
    compareWithBruteForce(scene, 0.005, 1.5, 0.03, 10, 23);
}

TEST(CollisionTree, QueriesAtOnePoseOnTwoScenesKeepTheirOwnAnswers) {
    // Two scenes with the same piece indices, queried in turn at the same pose (GJK's answers are remembered per
    // placement): each checker's contactTravel equals that of a checker of its own scene asked only once.
    const auto scene = [](double gap) {
        Mesh rod = boxMesh(Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 10));
        Part moving;
        moving.name = "rod";
        moving.mesh = rod;
        moving.pieces.push_back(ConvexPiece::fromMesh(rod));
        Mesh wall = boxMesh(Eigen::Vector3d(1 + gap, -5, 0), Eigen::Vector3d(3, 5, 10));
        Part fixed;
        fixed.name = "wall";
        fixed.mesh = wall;
        fixed.pieces.push_back(ConvexPiece::fromMesh(wall));
        return test::twoPartScene(moving, fixed);
    };
    const auto near = scene(0.002), far = scene(0.3);
    const CollisionChecker a(near, 0.01), b(far, 0.01);
    const Pose pose = test::at(0.001, 0, 0);
    const Eigen::Vector3d v(1, 0.2, 0);
    for (int round = 0; round < 3; ++round) {
        const double ta = a.contactTravel(pose, v, 0.0, 1.0, 0.005), tb = b.contactTravel(pose, v, 0.0, 1.0, 0.005);
        EXPECT_EQ(ta, CollisionChecker(near, 0.01).contactTravel(pose, v, 0.0, 1.0, 0.005)) << "round " << round;
        EXPECT_EQ(tb, CollisionChecker(far, 0.01).contactTravel(pose, v, 0.0, 1.0, 0.005)) << "round " << round;
        EXPECT_LT(ta, tb);  // the near wall limits the motion sooner
    }
}
