#pragma once
// What the benchmarked `mabrrt` takes from the problem it plans. A MabRrt made with make_shared<MabRrt>(si)
// and given to configurePlanner is the registry's `mabrrt` (its factory does exactly this).
#include <Eigen/Core>

#include <vector>

namespace unbolt {

struct ExtractionProblem;
struct Scene;

namespace planners {
class MabRrt;
}

/// Configures `planner` for `problem`: the scene scale L (problem.scale), the contact length of its slide tests
/// (the penetration tolerance), its turn radius (the moving part's radius: a turn's length per radian) and its
/// probe directions (faceNormalAxes of the scene; axis_probe_frame 3). Parameters set afterwards
/// (params().setParam) override these.
void configurePlanner(planners::MabRrt& planner, const ExtractionProblem& problem);

/// The scene's face-normal axes: the triangle normals of every part, d and -d one axis, merged largest
/// triangle first within MateVec-TRRT's mating cosine (0.95), ordered by the total area behind each axis (a
/// bore's end faces, a plate, a channel's walls come first).
std::vector<Eigen::VectorXd> faceNormalAxes(const Scene& scene, double mergeCosine = 0.95);

}  // namespace unbolt
