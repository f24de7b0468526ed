#include "registry/ConfigurePlanner.h"

#include <algorithm>
#include <cmath>

#include "core/Problem.h"
#include "planners/MabRrt.h"

namespace unbolt {

void configurePlanner(planners::MabRrt& planner, const ExtractionProblem& problem) {
    planner.setSceneScale(problem.scale);
    planner.setContactLength(problem.tolerance);               // slide tests: one tolerance long
    planner.setTurnRadius(problem.scene->movingRadius());      // a turn's length per radian
    planner.setProbeDirections(faceNormalAxes(*problem.scene));  // the probes' frame (frame-free)
}

std::vector<Eigen::VectorXd> faceNormalAxes(const Scene& scene, double mergeCosine) {
    struct Normal {
        Eigen::Vector3d n;
        double area;
    };
    std::vector<Normal> normals;
    for (const Part& part : scene.parts)
        for (const auto& t : part.mesh.triangles) {
            const auto& v = part.mesh.vertices;
            const Eigen::Vector3d n = (v[static_cast<std::size_t>(t[1])] - v[static_cast<std::size_t>(t[0])])
                                          .cross(v[static_cast<std::size_t>(t[2])] - v[static_cast<std::size_t>(t[0])]);
            const double len = n.norm();
            if (len > 0.0 && std::isfinite(len)) normals.push_back({n / len, 0.5 * len});
        }
    std::stable_sort(normals.begin(), normals.end(), [](const Normal& a, const Normal& b) { return a.area > b.area; });
    std::vector<Normal> axes;
    for (const Normal& n : normals) {
        auto it = std::find_if(axes.begin(), axes.end(), [&](const Normal& a) { return std::abs(a.n.dot(n.n)) > mergeCosine; });
        if (it == axes.end())
            axes.push_back(n);
        else
            it->area += n.area;
    }
    std::stable_sort(axes.begin(), axes.end(), [](const Normal& a, const Normal& b) { return a.area > b.area; });
    std::vector<Eigen::VectorXd> out;
    for (const Normal& a : axes) out.emplace_back(a.n);
    return out;
}

}  // namespace unbolt
