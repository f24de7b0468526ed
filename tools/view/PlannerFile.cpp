#include "tools/view/PlannerFile.h"

#include <map>

#include "core/AtomicFile.h"
#include "core/Errors.h"

namespace unbolt::view {

nlohmann::json poseArray(const Pose& p, bool rotation) {
    nlohmann::json a = {p.translation.x(), p.translation.y(), p.translation.z()};
    if (rotation)
        for (double v : {p.rotation.x(), p.rotation.y(), p.rotation.z(), p.rotation.w()}) a.push_back(v);
    return a;
}

Pose poseFromArray(const nlohmann::json& a, const std::string& where) {
    if (!a.is_array() || (a.size() != 3 && a.size() != 7))
        throw InputError(where, "a pose must be [x, y, z] or [x, y, z, qx, qy, qz, qw]");
    for (const auto& v : a)
        if (!v.is_number()) throw InputError(where, "a pose holds a non-number");
    Pose p;
    p.translation = {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
    if (a.size() == 7) {
        p.rotation = Eigen::Quaterniond(a[6].get<double>(), a[3].get<double>(), a[4].get<double>(), a[5].get<double>());
        if (p.rotation.norm() < 1e-9) throw InputError(where, "a pose's quaternion is zero");
        p.rotation.normalize();
    }
    return p;
}

nlohmann::json plannerJson(const ompl::base::PlannerData& data, const ExtractionProblem& problem,
                           const std::vector<Pose>& rawPath, std::size_t maxEdges) {
    const std::size_t edgesTotal = data.numEdges(), verticesTotal = data.numVertices();
    maxEdges = std::max<std::size_t>(maxEdges, 1);
    nlohmann::json vertices = nlohmann::json::array(), edges = nlohmann::json::array();
    std::map<unsigned int, std::size_t> kept;  // planner-data index -> index in `vertices`
    auto keep = [&](unsigned int v) {
        const auto [it, added] = kept.emplace(v, kept.size());
        if (added) {
            const Pose p = problem.poseOf(data.getVertex(v).getState());
            vertices.push_back({float(p.translation.x()), float(p.translation.y()), float(p.translation.z())});  // display precision
        }
        return it->second;
    };
    if (edgesTotal > 0) {
        const std::size_t stride = (edgesTotal + maxEdges - 1) / maxEdges;
        std::size_t e = 0;
        std::vector<unsigned int> out;
        for (unsigned int v = 0; v < verticesTotal; ++v) {
            data.getEdges(v, out);
            for (unsigned int w : out)
                if (e++ % stride == 0) {
                    const std::size_t a = keep(v);
                    edges.push_back({a, keep(w)});
                }
        }
    } else {
        const std::size_t stride = (verticesTotal + maxEdges - 1) / maxEdges;
        for (unsigned int v = 0; v < verticesTotal; v += static_cast<unsigned int>(std::max<std::size_t>(stride, 1)))
            keep(v);
    }
    nlohmann::json raw = nlohmann::json::array();
    for (const auto& p : rawPath) raw.push_back(poseArray(p, problem.rotation));
    return {{"tree",
             {{"vertices", vertices},
              {"edges", edges},
              {"vertices_total", verticesTotal},
              {"edges_total", edgesTotal},
              {"sampled", edges.size() < edgesTotal || kept.size() < verticesTotal}}},
            {"raw_path", raw}};
}

void writePlannerFile(const std::string& file, const ompl::base::PlannerData& data, const ExtractionProblem& problem,
                      const std::vector<Pose>& rawPath, std::size_t maxEdges) {
    writeFileAtomic(file, plannerJson(data, problem, rawPath, maxEdges).dump() + "\n");
}

}  // namespace unbolt::view
