#pragma once
// The paper's core of MabRrt (Alg. 1-3) as the extensions see it: the tree, what the scale search and the bandit
// have found (r*, the PCA cylinders, the anchor), the views the displacements are read in, and the scene's
// lengths every part shares (L, the turn radius, the contact length, the probes' backoff). MabRrt owns one; the
// extensions get it by reference (planners/mabrrt/ext/), so none needs the planner itself.
#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include "planners/MabRrtParams.h"
#include "planners/MabRrtTrace.h"
#include "planners/PcaCylinderSampler.h"
#include "planners/ScaleSearch.h"
#include "planners/TranslationView.h"
#include "planners/mabrrt/Context.h"
#include "planners/mabrrt/Tree.h"

namespace unbolt::planners::mabrrt {

/// Arms at most: the core's 3, the two connect arms, the rotation arm and the two local arms.
constexpr std::size_t kArms = 8;
/// The first arm index of an extension arm (the core's are 0, 1, 2).
constexpr int kFirstExtensionArm = 3;
/// Degrees per radian: the log prints angles in degrees (as the summaries do).
constexpr double kDegrees = 57.29577951308232;

/// The core's search state (Alg. 1-3), reset as a whole by MabRrt::clear().
struct SearchState {
    std::unique_ptr<ScaleSearch> search;
    ScaleSearchResult scaleResult;
    ScaleSearchResult angularResult;
    double jointRadius{0.0};                   // r* of the joint search (SE(3))
    std::vector<Eigen::VectorXd> jointPoints;  // valid joint (translation + rotation) burn-in samples
    std::unique_ptr<PcaCylinderSampler> pca;
    Eigen::VectorXd startTranslation;
    Motion* anchor{nullptr};  // cylinders and probes start here (the start until re-anchored)
    Eigen::VectorXd anchorTranslation;
    double rStar{0.0};
    bool initialised{false};
    bool ranBefore{false};  // the phases before Alg. 1 ran (once after clear())
    bool ranAfter{false};
    std::size_t cylinderMisses{0};  // invalid cylinder samples in a row
    std::size_t iterations{0};
    std::array<std::size_t, kArms> armPulls{};
    std::array<std::size_t, kArms> armValid{};
    MabRrtTrace trace;
};

struct Core : SearchState {
    Core(const ompl::base::SpaceInformationPtr& spaceInformation, const MabRrtParams& params, Counters& counters);

    /// Forgets the search (clear()): the search state, the probe frame; the tree is emptied separately.
    void resetSearch();

    ompl::base::SpaceInformationPtr si;
    const MabRrtParams& p;  // the planner's parameters (one table: planners/mabrrt/ParamTable.h)
    std::string name;       // the planner's name, for the log
    Tree tree;
    DisplacementView view;       // what the arms sample in: translation, or translation + rho x rotation
    DisplacementView probeView;  // the axis probes': translation only
    bool rotationPossible{false};      // rotation on and the space has SO(3)
    Eigen::MatrixXd givenDirections;   // MabRrt::setProbeDirections(), one unit direction per column
    Eigen::MatrixXd probeFrame;        // the probes' frame (drawn once after clear()): one direction per column
    ompl::RNG rng;
    double sceneScaleUsed{0.0};  // L, rmin and rmax of the last scale search
    double rmin{0.0};
    double rmax{0.0};
    /// Called with the new anchor when it moves (after Alg. 1: the start; after a re-anchoring).
    std::vector<std::function<void(Motion*)>> anchorListeners;

    /// Cylinders and probes start at `node` (its translation in `view`) from now on.
    void moveAnchor(Motion* node, const Eigen::VectorXd& translation);
    /// True when the arms move in translation and rotation (rotation on, space with SO(3)).
    bool rotationInUse() const { return view.mode() == DisplacementView::Mode::Full; }
    /// r* of the scale search the arms use: the joint one in SE(3), else Alg. 1's.
    double baseRadius() const { return rotationInUse() ? jointRadius : scaleResult.radius; }
    /// L before the scale search has fixed it (scene_scale, else the largest side of the bounds).
    double sceneScaleOrExtent() const;
    /// Length per radian of a turn: turn_radius, else rho once the scale search has found it, else L / 4.
    double turnRadius() const;
    /// Length of a contact: contact_length, else 1e-4 L.
    double contactLengthInUse() const;
    /// How far a probe leg's node (translation or turn) stays short of its contact (length): axis_probe_backoff
    /// x L, at least axis_probe_backoff_contacts contact lengths, and in SE(3) at least se3_probe_clearance.
    double probeBackoff() const;
    /// The probes' frame in `dimension` coordinates, drawn once after clear() (axis_probe_frame: the given
    /// directions, world axes, a random frame or the scale search's principal axes).
    const Eigen::MatrixXd& frame(unsigned int dimension);

    /// turn_radius 0, before the scale search: a part of size L turns about its centre, its points at most about
    /// L / 4 from it on the parts these scenes hold (the registry gives the moving part's radius instead).
    static constexpr double kTurnRadiusFraction = 0.25;
    /// contact_length 0: 1e-4 L, the order of the default penetration tolerance (1e-3 L) over ten.
    static constexpr double kContactFraction = 1e-4;
};

}  // namespace unbolt::planners::mabrrt
