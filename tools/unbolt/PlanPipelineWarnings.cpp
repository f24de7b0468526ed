#include "tools/unbolt/PlanPipelineWarnings.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "core/PathCheck.h"

namespace unbolt::cli {

PenetrationProfile penetrationProfile(const ExtractionProblem& problem, const std::vector<Pose>& path) {
    PenetrationProfile profile;
    profile.threshold = kDeepPenetrationShare * problem.tolerance;
    if (path.empty()) return profile;
    const double radius = problem.scene->movingRadius();
    double travel = 0.0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) travel += pointTravel(path[i], path[i + 1], radius);
    const double step = std::max(std::min(problem.tolerance, problem.motionStep), travel / kProfileSamples);
    double deep = 0.0;
    Pose previous = path.front();
    forEachPoseAlong(path, step, radius, [&](const Pose& pose, std::size_t, double) {
        ++profile.posesSampled;
        // Pairs whose boxes overlap only: a pose that penetrates has such a pair.
        const double depth = std::max(0.0, -problem.checker->signedDistance(pose, 0.0));
        profile.maxDepth = std::max(profile.maxDepth, depth);
        if (depth > profile.threshold) deep += pointTravel(previous, pose, radius);
        previous = pose;
    });
    if (travel > 0)
        profile.deepShare = std::min(1.0, deep / travel);
    else
        profile.deepShare = profile.maxDepth > profile.threshold ? 1.0 : 0.0;
    return profile;
}

std::string penetrationWarning(const ExtractionProblem& problem, const PenetrationProfile& profile) {
    if (!(profile.deepShare >= kDeepLengthShare) || !(profile.maxDepth > profile.threshold)) return "";
    const std::string& u = problem.scene->units;
    std::ostringstream out;
    out.precision(3);
    out << "the path penetrates the fixed parts by more than half the tolerance along "
        << std::lround(100.0 * profile.deepShare) << " % of its length (up to " << profile.maxDepth << " " << u
        << ", tolerance " << problem.tolerance << " " << u << ": " << problem.toleranceSource
        << "): it holds only inside the tolerance, and the parts may not come apart without force. Check their "
           "fit, or plan with a smaller --penetration-tolerance to see whether a free passage exists";
    return out.str();
}

void writePenetration(const ExtractionProblem& problem, const std::vector<Pose>& path, nlohmann::json& result) {
    const auto t0 = std::chrono::steady_clock::now();
    const PenetrationProfile profile = penetrationProfile(problem, path);
    result["penetration"] = {{"max_depth", profile.maxDepth},
                             {"deep_threshold", profile.threshold},
                             {"deep_share", profile.deepShare},
                             {"poses_sampled", profile.posesSampled},
                             {"time_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
    const std::string warning = penetrationWarning(problem, profile);
    if (!warning.empty()) result["warnings"].push_back(warning);
}

}  // namespace unbolt::cli
