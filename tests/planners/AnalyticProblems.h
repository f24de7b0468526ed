#pragma once

// Small analytic OMPL problems for the planners/ tests: plain validity checkers, no
// Bullet, no core. Each builder returns a fully set-up SpaceInformation and
// ProblemDefinition (start + goal); call unbolt::planners::test::seed() first.

#include <array>
#include <cstdint>
#include <string>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

namespace unbolt::planners::test {

struct AnalyticProblem {
    std::string name;
    ompl::base::SpaceInformationPtr si;
    ompl::base::ProblemDefinitionPtr pdef;
};

/// ompl::RNG::setSeed without OMPL's "already started" error message.
void seed(std::uint_fast32_t value);

/// The paper's 2-D tunnel: a point robot at the origin between two horizontal bars
/// (|x| <= barLength/2, width/2 <= |y| <= width/2 + barThickness) in [-bound, bound]^2.
/// Goal: past either end of the bars, |x| >= barLength/2 + 2.
struct TunnelSpec {
    double width{5.0};
    double barLength{60.0};  // longer than the paper-scale r0 = 25 probe, so that probe ends between the bars
    double barThickness{2.0};
    double bound{40.0};
};
bool tunnelFree(const TunnelSpec& spec, double x, double y);
AnalyticProblem makeTunnel(const TunnelSpec& spec);
AnalyticProblem makeTunnel(double width);

/// Analytic peg-in-bore (millimetres): translation of a peg in a blind bore of length
/// `depth` with radial clearance `clearance`. State = peg displacement from its inserted
/// pose. Valid iff z >= depth (fully out, free), or 0 <= z < depth and the radial offset
/// is <= clearance; z < 0 pushes into the block. Goal: z >= depth (peg fully out).
struct BoreSpec {
    double clearance{0.05};
    double depth{30.0};
    double lateralBound{20.0};
    double zLow{-10.0};
    double zHigh{60.0};
    /// Longest unchecked motion step as a fraction of the clearance.
    double stepFraction{0.2};
};
bool boreFree(const BoreSpec& spec, double x, double y, double z);
/// Translation-only R^3 version.
AnalyticProblem makeBore(const BoreSpec& spec = BoreSpec{});
/// SE(3) version: the same translation validity, rotation free (a point peg).
AnalyticProblem makeBoreSE3(const BoreSpec& spec = BoreSpec{});

/// An L passage (millimetres) for a point in R^3: a slot along +x (0 <= x <= length + c, |y|, |z| <= c),
/// then a shaft up +z at x = length (|x - length|, |y| <= c, z >= -c) to the free half-space z >= height.
/// Goal: z >= height. No single straight motion from the start reaches it.
AnalyticProblem makeLPassage(double clearance = 0.05, double length = 20.0, double height = 30.0);
/// The analytic bore of makeBore() tilted by `angle` (radians) about the x axis, in a [-40, 40]^3 box:
/// its axis is (0, -sin a, cos a); the goal is the peg past `depth` along that axis.
AnalyticProblem makeTiltedBore(double angle, const BoreSpec& spec = BoreSpec{});

/// The L passage of makeLPassage() with the whole scene turned by the rotation R (row-major 3 x 3): a point
/// x is free iff R^T x is free in the L passage; goal (R^T x)_z >= height; bounds [-60, 60]^3 hold every R.
AnalyticProblem makeRotatedLPassage(const std::array<double, 9>& rotation, double clearance = 0.05,
                                    double length = 20.0, double height = 30.0);
/// A rotation matrix (row-major) drawn uniformly from SO(3) with a seeded generator.
std::array<double, 9> randomRotation(std::uint_fast32_t seed);
/// The identity rotation.
std::array<double, 9> identityRotation();

/// A key in a lock (SE(3), millimetres and radians): a point body at the origin, |x|, |y| <= c and tilt
/// (rotation about x, y) <= cAngle everywhere below z = depth (above: free). Unturned (within cAngle) it may
/// move in z in [-push - c, c]; at the bottom (|z + push| <= c) it may turn about z in [-cAngle, turn + cAngle];
/// turned (within cAngle of `turn`) it may pull out along +z. Goal: z >= depth. push = 0: turn, then pull (a
/// key); push > 0: push, turn, pull (a bayonet). No pure translation from the start reaches the goal.
/// `axisOffset` > 0: the key's axis runs through the body's point (axisOffset, 0, 0), not through the origin
/// (the pose's rotation centre): the limits apply to that point, so a turn about the centre leaves the keyway.
/// `overturn` > 0: the key turns on past the keyway, up to turn + overturn (the keyway is not at its stop);
/// `underturn` > 0: it also turns the other way, down to -underturn.
AnalyticProblem makeKeyInLock(double turn = 0.6, double clearance = 0.05, double cAngle = 0.02, double depth = 10.0,
                              double push = 0.0, double axisOffset = 0.0, double overturn = 0.0,
                              double underturn = 0.0);
/// Rotation vector (world frame, radians) of an SE(3) state's orientation.
void rotationVector(const ompl::base::State* state, double* rv);
/// The common end of every analytic problem's setup: validity resolution, discrete motion validator, setup().
void finish(const ompl::base::SpaceInformationPtr& si, double resolution);
/// Rotation angle about z of an SE(3) state's orientation (radians, from its rotation vector).
double turnAboutZ(const ompl::base::State* state);

/// Free R^N box [-10, 10]^N, goal = the far corner region x_0 >= 9.
AnalyticProblem makeFreeBox(unsigned int dimension);

}  // namespace unbolt::planners::test
