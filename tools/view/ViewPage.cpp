#include "tools/view/ViewPage.h"

#include <algorithm>
#include <cmath>

#include "core/CollisionChecker.h"
#include "core/PathCheck.h"
#include "tools/view/Page.h"
#include "tools/view/PlannerFile.h"

namespace unbolt::view {

std::vector<double> trackTimes(const std::vector<Pose>& poses, double radius, double speed) {
    std::vector<double> t(poses.size(), 0.0);
    for (std::size_t i = 1; i < poses.size(); ++i) t[i] = t[i - 1] + pointTravel(poses[i - 1], poses[i], radius) / speed;
    return t;
}

nlohmann::json clearanceProfile(const ExtractionProblem& problem, const std::vector<Pose>& poses,
                                const std::vector<double>& times, std::size_t samples) {
    const double radius = problem.scene->movingRadius();
    double travel = 0.0;
    for (std::size_t i = 1; i < poses.size(); ++i) travel += pointTravel(poses[i - 1], poses[i], radius);
    const double search = 0.1 * problem.scale;
    nlohmann::json t = nlohmann::json::array(), d = nlohmann::json::array(), p = nlohmann::json::array();
    auto visit = [&](const Pose& pose, std::size_t segment, double u) {
        const double at = poses.size() < 2 ? 0.0 : times[segment] + u * (times[segment + 1] - times[segment]);
        t.push_back(at);
        d.push_back(problem.checker->signedDistance(pose, search));
        p.push_back({pose.translation.x(), pose.translation.y(), pose.translation.z()});
    };
    if (poses.size() < 2 || !(travel > 0)) {
        if (!poses.empty()) visit(poses.front(), 0, 0.0);
    } else {
        forEachPoseAlong(poses, travel / static_cast<double>(std::max<std::size_t>(samples, 2)), radius, visit);
    }
    return {{"t", t}, {"d", d}, {"p", p}, {"search_radius", search}};
}

namespace {

nlohmann::json trackJson(const Track& track, double speed, bool rotation) {
    nlohmann::json poses = nlohmann::json::array();
    for (const auto& p : track.poses) poses.push_back(poseArray(p, rotation));
    return {{"part", track.part},
            {"label", track.label},
            {"center", {track.center.x(), track.center.y(), track.center.z()}},
            {"poses", poses},
            {"times", trackTimes(track.poses, track.radius, speed)}};
}

nlohmann::json partsJson(const Scene& scene, std::size_t budget, ViewStats& stats) {
    nlohmann::json parts = nlohmann::json::array();
    for (const Part& part : scene.parts) {
        const Mesh shown = decimateForDisplay(part.mesh, budget);
        nlohmann::json j = {{"name", part.name}, {"mesh", packMesh(shown)},
                            {"source_triangles", part.mesh.triangles.size()}, {"pieces_count", part.pieces.size()}};
        stats.meshBytes += j["mesh"]["data"].get_ref<const std::string&>().size();
        stats.trianglesShown += shown.triangles.size();
        stats.trianglesTotal += part.mesh.triangles.size();
        if (shown.triangles.size() < part.mesh.triangles.size())
            stats.notes.push_back(part.name + ": " + std::to_string(part.mesh.triangles.size()) + " triangles shown as " +
                                  std::to_string(shown.triangles.size()) + " (display only)");
        j["pieces"] = packPieces(part.pieces, budget);
        if (j["pieces"].is_null())
            stats.notes.push_back(part.name + ": its " + std::to_string(part.pieces.size()) +
                                  " convex pieces exceed the display budget; not included");
        else
            stats.meshBytes += j["pieces"]["data"].get_ref<const std::string&>().size();
        parts.push_back(std::move(j));
    }
    return parts;
}

}  // namespace

nlohmann::json viewData(const ViewInput& in, ViewStats* statsOut) {
    ViewStats stats;
    const Scene& scene = *in.scene;
    const double speed = in.speed > 0 ? in.speed : 0.1 * scene.scale();
    nlohmann::json j;
    j["title"] = in.title;
    j["units"] = scene.units;
    j["scale"] = scene.scale();
    j["rotation"] = in.rotation;
    j["speed"] = speed;
    j["tolerance"] = in.problem ? in.problem->tolerance : 0.0;  // clearances below it are contact (the ramp's red)
    j["parts"] = partsJson(scene, in.displayTriangles, stats);
    j["tracks"] = nlohmann::json::array();
    for (const Track& t : in.tracks) {
        nlohmann::json tj = trackJson(t, speed, in.rotation);
        if (in.problem && t.part == 0 && !t.poses.empty()) {
            tj["clearance"] = clearanceProfile(*in.problem, t.poses, tj["times"].get<std::vector<double>>(),
                                               in.clearanceSamples);
            stats.clearanceSamples += tj["clearance"]["t"].size();
        }
        j["tracks"].push_back(std::move(tj));
    }
    j["raw_tracks"] = nlohmann::json::array();
    for (const Track& t : in.rawTracks) j["raw_tracks"].push_back(trackJson(t, speed, in.rotation));
    j["summary"] = in.summary;
    j["tree"] = in.tree;
    j["steps"] = in.steps;
    // result.json's minimum (sampled finer), placed in time along the first track.
    if (in.minClearance.is_object() && !in.tracks.empty() && in.minClearance.contains("segment")) {
        const auto times = trackTimes(in.tracks[0].poses, in.tracks[0].radius, speed);
        const std::size_t s = in.minClearance["segment"].get<std::size_t>();
        const double u = in.minClearance.value("t", 0.0);
        double at = 0.0;
        if (s + 1 < times.size()) at = times[s] + u * (times[s + 1] - times[s]);
        else if (!times.empty()) at = times.back();
        j["min_clearance"] = {{"t", at},
                              {"d", in.minClearance.value("distance", 0.0)},
                              {"at_least", in.minClearance.value("at_least", false)}};
    }
    j["notes"] = stats.notes;
    if (statsOut) *statsOut = std::move(stats);
    return j;
}

std::string viewHtml(const ViewInput& in, ViewStats* statsOut) {
    ViewStats stats;
    const std::string three = threeScripts();
    const nlohmann::json data = viewData(in, &stats);
    std::string html = fillTemplate(templateText("view.html"),
                                    {{"TITLE", htmlEscape(in.title)},
                                     {"STYLE", std::string(templateText("page.css"))},
                                     {"THREE", three},
                                     {"DATA", scriptSafe(data.dump())},
                                     {"SCRIPT", std::string(templateText("view.js"))}});
    stats.bytes = html.size();
    if (statsOut) *statsOut = std::move(stats);
    return html;
}

}  // namespace unbolt::view
