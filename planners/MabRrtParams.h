#pragma once

#include <cmath>

#include "planners/ScaleSearch.h"
#include "planners/SlidingWindowUcb.h"

namespace unbolt::planners {

/// Every MabRrt parameter and its default, in one place (the OMPL parameter names in quotes).
/// Lengths are fractions of the scene scale L. The Alg. 1 parameters (batch, growth, shrink,
/// steps, validity interval, jitter) live in `search`, with ScaleSearchParams' defaults; its
/// absolute lengths r0 / rmin / rmax are derived from the fractions below at solve time.
/// The default-constructed value is `mabrrt` (the best version); paper() is `mabrrt-paper`.
struct MabRrtParams {
    ScaleSearchParams search{withBurnIn()};  ///< "batch_size", "growth", "shrink", "max_steps", "alpha_min",
                                             ///< "alpha_max", "fibo_jitter", "burn_in_min_samples"
    double r0Fraction{0.1};                  ///< "r0_fraction": r0 = 0.1 L
    double rminFraction{1e-7};               ///< "rmin_fraction"
    double rmaxFraction{2.5};                ///< "rmax_fraction"
    unsigned int window{static_cast<unsigned int>(SlidingWindowUcb::kDefaultWindow)};  ///< "window", 256
    double beta{SlidingWindowUcb::kDefaultBeta};  ///< "beta", sqrt(2)
    double rewardUniform{1e8};                    ///< "reward_uniform", c_u
    double rewardPca{5.0};                        ///< "reward_pca", c_s
    double delta{1.0};                            ///< "delta": h_ext = delta r* (the paper gives no value)
    double range{0.0};                            ///< "range": steering distance, 0 = OMPL's RRT default
    double goalBias{0.0};                         ///< "goal_bias": uniform arm draws a goal sample (paper: none)
    double sceneScale{0.0};                       ///< "scene_scale": L, 0 = largest side of the translation bounds
    double radiusQuantile{0.9};                   ///< "cylinder_radius_quantile": R = this quantile of lateral spread
    double radiusFloor{0.05};                     ///< "cylinder_radius_floor": R >= floor x r*
    double isotropyRatio{1.5};                    ///< "pca_isotropy_ratio": 1 = off (the paper)
    // --- beyond the paper (issue 14); paper() turns each off ---
    bool axisProbes{true};         ///< "axis_probes": before Alg. 1, straight probes along the +-coordinate axes
                                   ///< from the start and, breadth first, from each probe's end (kept as tree edges)
    unsigned int axisProbeDepth{6};    ///< "axis_probe_depth": probes in a row (bends) at most
    unsigned int axisProbeBudget{96};  ///< "axis_probe_budget": probes in all, at most
    double axisProbeMinFraction{0.02}; ///< "axis_probe_min_travel": a shorter probe (x L) is not a new node (so
                                       ///< play inside the clearance does not branch the search)
    double probeRefine{1e-4};          ///< "probe_refine": a blocked probe creeps on from where the validator stopped
                                       ///< (up to one validator step short of the contact) in doubling steps from
                                       ///< this x L, to within it of the contact; 0 = off
    double axisProbeBackoff{1e-4};     ///< "axis_probe_backoff": a blocked probe's node is this x L short of where
                                       ///< it stopped (out of the contact it stopped in, for the next probe)
    bool connectArms{true};        ///< "connect_arms": two more arms, a straight probe along +-axis until blocked
    bool reanchor{false};          ///< "reanchor": a blocked probe re-anchors axis and cylinders at its end (off:
                                   ///< measured 10-100x slower on cross-pin, u-bolt, t-bolt without axis probes)
    double backwardCos{-0.5};      ///< "reanchor_backward_cos": re-anchor drops samples with cos(offset, incoming) below
    unsigned int reanchorBatches{2};  ///< "reanchor_batches": sphere batches at r* drawn per re-anchoring, at most
    bool rStarFromTree{true};      ///< "rstar_from_tree": r* grows to the axial height of the node added, not to
                                   ///< r_sample (a steered-short motion no longer throws the cylinders past the tree)
    unsigned int rStarShrinkAfter{64};  ///< "rstar_shrink_after": this many invalid cylinder samples in a row divide
                                        ///< r* by `shrink` (not below the scale search's r*); 0 = never (the paper)
    bool connectFirst{true};       ///< "connect_first": pull each connect arm once before the bandit decides
    double rewardConnect{1e8};     ///< "reward_connect": a probe earns this x its travel / L (as c_u x distance)
    double minProgressFraction{0.5};  ///< "connect_min_progress": a probe shorter than this x r* counts as blocked
    // --- frame-free probes (issue 14): no reliance on the world axes ---
    unsigned int probeFrame{kFrameGiven};  ///< "axis_probe_frame": the probes' directions: 0 the coordinate axes,
                                           ///< 1 a random orthonormal frame (the planner's seeded RNG), 2 the
                                           ///< principal axes of the scale search's valid samples (it runs first),
                                           ///< 3 the directions given by setProbeDirections() (the registry: the
                                           ///< scene's face-normal axes, largest area first), else as 1
    double turnProbeStop{0.2617993877991494};  ///< "turn_probe_stop": a free turn probe leaves a node every this many
                                               ///< radians (pi/12, MateVec-TRRT's turn step), probed along the turn's
                                               ///< axis (turn, then pull); 0 = none
    unsigned int startTurnAxes{8};  ///< "start_turn_axes": in SE(3) with given directions, turn probes from the
                                    ///< start about the first this many of them (a key, a bayonet's lug); 0 = none
    unsigned int probeSlides{16};  ///< "probe_slides": a blocked probe slides on along the contact's tangent up to
                                   ///< this many times (found by short test motions; 0 = stop where blocked)
    unsigned int slideBisections{8};  ///< "slide_bisections": bisection steps for the tangent's angle
    double contactLength{0.0};     ///< "contact_length": length of a contact (the validator's penetration
                                   ///< tolerance, absolute): the slide test motions' length; 0 = 1e-4 L
    unsigned int refineBisections{6};  ///< "probe_refine_bisections": a refined probe's contact is then bisected
                                       ///< this many times within probe_refine x L (a sharper tangent)
    bool connectSlides{true};      ///< "connect_slides": connect arms slide along contacts as the probes do

    // --- rotation (issue 15): in a space with SO(3); paper() and R^N spaces: off ---
    bool rotation{true};           ///< "rotation": Alg. 1 also finds an angular radius w*, the PCA runs over
                                   ///< (translation, rho x rotation vector), rho = r* / w*, so the axis can be a
                                   ///< screw; cylinders and connect arms move along it (off: the start's rotation)
    double angularR0{0.1};         ///< "angular_r0": first angular radius of the search (radians)
    double angularRmin{1e-6};      ///< "angular_rmin" (radians)
    double angularRmax{3.14159};   ///< "angular_rmax" (radians)
    bool rotationArm{true};        ///< "rotation_arm": a sixth arm (with connect_arms) turning a random tree node
                                   ///< by a rotation vector of norm <= w* (translation kept)

    bool turnProbes{true};         ///< "turn_probes": the axis probes also turn about each translation leg's
                                   ///< direction, both ways (push, turn, pull; a key; a bayonet)
    double turnProbeMin{0.02};     ///< "turn_probe_min": a shorter turn (radians) is not a new node, nor one moving the
                                   ///< part less than axis_probe_min_travel (angle x turn_radius); pivot slides gain it
    unsigned int turnPivotSlides{16};  ///< "turn_pivot_slides": where a turn probe about the rotation centre stops,
                                       ///< it goes on, sliding up to this many times in (translation, turn_radius x
                                       ///< rotation vector) while each slide gains turn_probe_min: it may move while
                                       ///< it turns (a pivot elsewhere); that end is probed after the plain one's
    unsigned int connectEndProbes{12};  ///< "connect_end_probes": a connect arm that moved (in SE(3)) probes on
                                        ///< from its end, at most this many probes (turn, then pull); 0 = off

    double turnRadius{0.0};          ///< "turn_radius": how far a turn of 1 rad moves the part (absolute; the part's
                                     ///< largest distance from its rotation centre): turn probes' refine steps
                                     ///< and slide tests are lengths / it; 0 = rho after Alg. 1, L / 4 before
    double screwProbeMinShare{0.5};  ///< "screw_probe_min_share": after Alg. 1 in SE(3), a screw axis whose rotation
                                     ///< part has at least this norm is probed as a turn from the start (sliding
                                     ///< along its limits), then probed on from its end; > 1 = off
    // --- screw walks (issue 15): a helix about a candidate axis, its pitch found step by step ---
    bool screwWalk{true};            ///< "screw_walk": after the screw probe, walk helices from the start about the
                                     ///< screw axis's turn and the first start_turn_axes probe directions, both
                                     ///< ways, interleaved: turn a step, find the axial offset that is free
    double screwWalkStep{0.08726646259971647};  ///< "screw_walk_step": turn per step (radians, 5 deg)
    double screwWalkMaxTurn{50.26548245743669}; ///< "screw_walk_max_turn": a walk stops after this much turn (8 turns)
    unsigned int screwWalkSearch{12};  ///< "screw_walk_search": axial offsets tried each way per blocked step
    double screwWalkResolution{0.25};  ///< "screw_walk_resolution": the offsets' spacing, x r* of the translation
                                       ///< scale search (the local play's scale; scene units and pitch follow)
    bool screwWalkCentre{true};      ///< "screw_walk_centre": a corrected step, or a free one whose neighbour offset
                                     ///< is blocked (grazing a flank), goes to the middle of its free offsets (ends
                                     ///< found by states, the middle checked as a motion): clearance for the replay
    double se3ProbeClearance{3.0};   ///< "se3_probe_clearance": in SE(3), a blocked probe leg's node (translation or
                                     ///< turn) backs off at least this x contact_length (a contact the validator
                                     ///< accepts is up to 2 tolerances deep): turns start and end clear; 0 = off
    bool turnScan{true};             ///< "turn_scan": before the axis probes (SE(3), given directions), turn from the
                                     ///< start about each of the first start_turn_axes; where a turn is free, scan
                                     ///< its angles (spacing: the smallest blocked turn, the angular play) for one
                                     ///< where the part, just past its blocked pull along that axis, is valid (a
                                     ///< keyway at any angle), then turn there and pull
    bool walksAfterProbes{true};     ///< "turn_scan_walks_last": the screw walks the turn scan finds due (a free turn
                                     ///< whose pulls stay blocked) run after the axis probes, which take a tilt
                                     ///< (turn_pivot_slides) without them (off: at once, before the probes)

    unsigned int tiltScanFirst{0};   ///< "turn_scan_tilt_first": about an axis the turn scan finds turning, but not
                                     ///< freely both ways (a tilt: a bracket leaning out against one side; a lock's
                                     ///< key turning to its stop), at most this many spacings are scanned before the
                                     ///< axis probes (whose turn probes take both), the rest after them if they fail
    double scanRoundAngle{0.2617993877991494};  ///< "turn_scan_round": the scan first tries the multiples of this
                                                ///< angle (radians, pi/12 = 15 deg: designed parts turn by round
                                                ///< angles, 45 or 90 deg), then every spacing (an axis free both
                                                ///< ways: before the play is bisected); 0 = off
    bool tiltTurnsFirst{true};       ///< "tilt_turns_first": from the start, the turn probes about those axes (and
                                     ///< their pivot slides) run before the translation probes (a tilt is the lead)

    // --- fewer, cheaper probe checks (issue 14); paper() turns each off ---
    double backoffContacts{2.0};  ///< "axis_probe_backoff_contacts": a leg's node is also at least this many contact
                                  ///< lengths short of the contact (the validator accepts a contact up to one deep:
                                  ///< a node inside it makes the next leg crawl one tolerance per query); 0 = off
    bool slidesLast{true};  ///< "axis_probe_slides_last": from each node, the straight probes along every axis
                            ///< first; the slides of those blocked at once (travel < axis_probe_min_travel) only
                            ///< after, if none reached the goal (off: each probe slides at once)
    bool nearerFirst{true};  ///< "axis_probe_nearer_first": of an axis's two senses, the one with less room to the
                             ///< state bounds is probed first (the nearer side of the assembly; off: + first)

    static constexpr unsigned int kFrameWorld = 0;
    static constexpr unsigned int kFrameRandom = 1;
    static constexpr unsigned int kFramePca = 2;
    static constexpr unsigned int kFrameGiven = 3;

    /// The paper's algorithm as published: Alg. 1 without extra burn-in batches, no isotropy fallback,
    /// three arms.
    static MabRrtParams paper() {
        MabRrtParams p;
        p.search.minValidSamples = 0;
        p.axisProbes = false;
        p.connectFirst = false;
        p.rStarFromTree = false;
        p.rStarShrinkAfter = 0;
        p.isotropyRatio = 1.0;
        p.connectArms = false;
        p.reanchor = false;
        p.probeSlides = 0;
        p.connectSlides = false;
        p.rotation = false;
        p.rotationArm = false;
        p.turnProbes = false;
        p.turnPivotSlides = 0;
        p.connectEndProbes = 0;
        p.screwWalk = false;
        p.turnScan = false;
        p.scanRoundAngle = 0.0;
        p.backoffContacts = 0.0;
        p.slidesLast = false;
        p.nearerFirst = false;
        return p;
    }

private:
    static ScaleSearchParams withBurnIn() {
        ScaleSearchParams s;
        s.minValidSamples = 64;  // a 6-sample principal axis is not stable (see ScaleSearchParams)
        return s;
    }
};

}  // namespace unbolt::planners
