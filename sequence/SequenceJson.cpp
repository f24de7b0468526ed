#include "sequence/SequenceJson.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>

namespace unbolt::sequence {

using nlohmann::json;

std::string stepFolder(std::size_t k, const std::string& partName) {
    char number[16];
    std::snprintf(number, sizeof number, "%02zu", k + 1);
    return "steps/" + std::string(number) + "-" + partName;
}

namespace {

json names(const MultiPartAssembly& a, const std::vector<std::size_t>& parts) {
    json out = json::array();
    for (std::size_t p : parts) out.push_back(a.name(p));
    return out;
}

json poseJson(const Pose& p, bool rotation) {
    json a = {p.translation.x(), p.translation.y(), p.translation.z()};
    if (rotation)
        for (double v : {p.rotation.x(), p.rotation.y(), p.rotation.z(), p.rotation.w()}) a.push_back(v);
    return a;
}

json checkJson(const PathCheckResult& c, const char* geometry) {
    return {{"geometry", geometry},         {"valid", c.valid},
            {"max_depth", c.maxDepth},      {"ends_in_goal", c.endsInGoal},
            {"poses_checked", c.posesChecked}, {"first_invalid_segment", c.firstInvalidSegment}};
}

}  // namespace

std::string sequenceJson(const MultiPartAssembly& a, const SequenceResult& r) {
    json doc;
    doc["assembly"] = a.label;
    doc["sequence_planner"] = r.sequencePlanner;
    doc["part_planner"] = r.partPlanner;
    doc["seed"] = r.seed;
    doc["success"] = r.success;
    doc["status"] = r.status;
    doc["time_s"] = r.seconds;
    doc["collision_checks"] = r.checks;
    doc["rounds"] = r.rounds;
    doc["tries"] = r.attempts.size();
    doc["units"] = a.scene->units;
    doc["penetration_tolerance"] = a.tolerance;
    doc["state_space"] = a.rotation ? "SE3" : "R3";
    doc["pose_convention"] = "x' = R (x - c) + c + t, c = the step's rotation_center; path: [x, y, z] (R3) or "
                             "[x, y, z, qx, qy, qz, qw] (SE3)";
    std::vector<std::size_t> all, fixed;
    for (std::size_t i = 0; i < a.size(); ++i) {
        all.push_back(i);
        if (a.fixed[i]) fixed.push_back(i);
    }
    doc["parts"] = names(a, all);
    doc["fixed"] = names(a, fixed);
    std::vector<std::size_t> order;
    for (const Step& s : r.steps) order.push_back(s.part);
    doc["order"] = names(a, order);
    doc["steps"] = json::array();
    doc["precedence"] = json::array();
    for (std::size_t k = 0; k < r.steps.size(); ++k) {
        const Step& s = r.steps[k];
        const CandidateResult& c = s.result;
        json step = {{"step", k + 1},
                     {"part", a.name(s.part)},
                     {"round", s.round},
                     {"method", c.method},
                     {"status", c.status},
                     {"time_s", c.seconds},
                     {"slice_s", s.slice},
                     {"collision_checks", c.checks},
                     {"rotation_center", {c.rotationCenter.x(), c.rotationCenter.y(), c.rotationCenter.z()}},
                     {"present", names(a, s.present)},
                     {"blocked_by", names(a, s.blockedBy)},
                     {"path_check", checkJson(c.pieces, "convex pieces")},
                     {"triangle_check", checkJson(c.triangles, "original triangle meshes")},
                     {"path_csv", stepFolder(k, a.name(s.part)) + "/path.csv"},
                     {"path_states", c.path.size()}};
        step["path"] = json::array();
        for (const Pose& p : c.path) step["path"].push_back(poseJson(p, a.rotation));
        doc["steps"].push_back(std::move(step));
        // Precedence: the blockers that came out before it (a fixed part that blocked it stays and is no edge).
        std::vector<std::size_t> after;
        for (std::size_t b : s.blockedBy)
            if (std::find(order.begin(), order.begin() + static_cast<long>(k), b) != order.begin() + static_cast<long>(k))
                after.push_back(b);
        if (!after.empty()) doc["precedence"].push_back({{"part", a.name(s.part)}, {"after", names(a, after)}});
    }
    doc["remaining"] = names(a, r.remaining);
    doc["attempts"] = json::array();
    for (const Attempt& t : r.attempts)
        doc["attempts"].push_back({{"part", a.name(t.part)},
                                   {"round", t.round},
                                   {"solved", t.solved},
                                   {"status", t.status},
                                   {"method", t.method},
                                   {"time_s", t.seconds},
                                   {"slice_s", t.slice},
                                   {"collision_checks", t.checks},
                                   {"present", t.present},
                                   {"blockers", names(a, t.blockers)}});
    doc["pair_structures_built"] = r.structuresBuilt;
    return doc.dump(2) + "\n";
}

}  // namespace unbolt::sequence
