#pragma once
// view.html: one self-contained page (no network) to turn an assembly, scrub and play the moving part along its
// path, see the clearance along it and what the planner explored; for a disassembly, each part leaving in turn.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/Problem.h"
#include "core/Scene.h"
#include "tools/view/MeshPack.h"

namespace unbolt::view {

/// One part moving along a path, poses relative to its assembled pose about `center` (Scene::rotationCenter of
/// the scene where that part moves).
struct Track {
    std::size_t part = 0;  ///< index into Scene::parts
    std::string label;
    std::vector<Pose> poses;
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    double radius = 0.0;   ///< largest distance of the part's points from center (the time scale uses it)
};

struct ViewInput {
    std::string title;
    std::shared_ptr<const Scene> scene;
    std::vector<Track> tracks;     ///< played one after the other
    std::vector<Track> rawTracks;  ///< the planner's raw path (a plan), shown and played on request; may be empty
    /// When set, the clearance along tracks of part 0 (the problem's moving part) is sampled with it.
    const ExtractionProblem* problem = nullptr;
    bool rotation = false;          ///< poses carry a rotation (shown with the pose)
    nlohmann::json summary;         ///< shown as it is (result.json's headline fields, a sequence's)
    nlohmann::json minClearance;    ///< result.json's "min_clearance" (finer than the page's samples), or null
    nlohmann::json tree;            ///< planner.json's "tree", or null
    nlohmann::json steps;           ///< one object per track of a disassembly (part, time_s, ...), or null
    std::size_t displayTriangles = kDisplayTriangles;  ///< per part
    std::size_t clearanceSamples = 400;                ///< along each track, about
    double speed = 0.0;             ///< playback, scene units/s of the fastest point; <= 0: 0.1 L/s
};

/// What went into a page (what `unbolt view` prints).
struct ViewStats {
    std::size_t bytes = 0;
    std::size_t meshBytes = 0;         ///< base64 of the compressed meshes
    std::size_t trianglesShown = 0, trianglesTotal = 0;
    std::size_t clearanceSamples = 0;
    std::vector<std::string> notes;    ///< decimated parts, pieces left out
};

/// The page's data (what view.html embeds as JSON).
nlohmann::json viewData(const ViewInput& input, ViewStats* stats = nullptr);
/// The whole page; InputError when libjs-three is missing.
std::string viewHtml(const ViewInput& input, ViewStats* stats = nullptr);

/// Arrival time of each pose along a track at `speed` (no point of the part faster): t0 = 0,
/// t_i = t_{i-1} + pointTravel(p_{i-1}, p_i, radius) / speed.
std::vector<double> trackTimes(const std::vector<Pose>& poses, double radius, double speed);

/// The clearance (CollisionChecker::signedDistance, searched up to 0.1 L) at about `samples` poses along
/// `poses`, evenly in the fastest point's travel: {"t": [...], "d": [...], "p": [[x, y, z] translation, ...],
/// "search_radius"}. `times` as trackTimes gives them.
nlohmann::json clearanceProfile(const ExtractionProblem& problem, const std::vector<Pose>& poses,
                                const std::vector<double>& times, std::size_t samples);

}  // namespace unbolt::view
