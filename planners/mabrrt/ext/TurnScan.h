#pragma once
// The turn scan (SE(3), given directions, before the axis probes; an extension of MabRrt, TurnScan.cpp).
//
// Invariant: the scan tests single states (counted in scanStates) and adds to the tree only a turn from the
// start that is a checked free motion, then the pull from there (a sliding probe); about each axis it turns and
// pulls at most twice (a thread has hits at every angle). What it learns of the start's turns (reach, play, the
// tilts left for later) it shares with the axis probes (StartTurns); the screw walks it finds due run at once or,
// with turn_scan_walks_last, as the phase "scan walks" after the axis probes.
#include <array>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "planners/mabrrt/Context.h"
#include "planners/mabrrt/Core.h"
#include "planners/mabrrt/Phase.h"
#include "planners/mabrrt/ext/Probes.h"
#include "planners/mabrrt/ext/ScrewWalks.h"
#include "planners/mabrrt/ext/StartTurns.h"

namespace unbolt::planners::mabrrt {

class TurnScan {
public:
    TurnScan(std::shared_ptr<Probes> probes, std::shared_ptr<ScrewWalks> walks, std::shared_ptr<StartTurns> turns);
    /// Free turns from the start scanned for the angle a pull along their axis needs, then turned and pulled;
    /// true if that reached the goal. The screw walks it finds due run at once, or with turn_scan_walks_last
    /// wait for scanWalks().
    bool startTurns(const Context& ctx);
    /// turn_scan_tilt_first: the rest of the scan about the axes that turn but not freely both ways, after the
    /// axis probes (startTurns scanned their first spacings); true if it reached the goal.
    bool tilts(const Context& ctx);
    /// The screw walks startTurns left due, if any (once); true if the goal is reached.
    bool scanWalks(const Context& ctx);
    void clear();

private:
    /// The pulls from the start along a start turn axis, both senses (the scan's passes share them).
    struct ScanPulls {
        struct Pull {
            Eigen::VectorXd dir;
            double depth;  // where the part is tested along dir: just past the contact
        };
        bool probed{false};
        bool open{false};         // a pull along the axis is free: taken (no scan, no walk)
        int attempts{0};          // turns and pulls from scan hits so far
        std::vector<Pull> pulls;  // the blocked ones
    };
    /// Round: the multiples of turn_scan_round, both ways; Spacing: spacings `from` to `to`, both ways, then the
    /// screw walks due.
    enum class ScanPass { Round, Spacing };
    class TurnReach;    // the reach and angular play of the start's turns
    class ScanPullRun;  // one scanPulls() call

    /// The scan's pulls about the given start turn axes (indices into the given directions): the angle a pull
    /// along the axis needs, turned there and pulled; true if that reached the goal.
    bool scanPulls(const Context& ctx, const std::vector<Eigen::Index>& axes, ScanPass pass, int from = 1,
                   int to = std::numeric_limits<int>::max());
    /// The start turned by the rotation vector `turn` (turnView's, relative to the start) is valid (in `scratch`).
    bool turnedValidAt(const Context& ctx, const DisplacementView& turnView, ompl::base::State* scratch,
                       const Eigen::VectorXd& turn);

    std::shared_ptr<Probes> probes_;
    std::shared_ptr<ScrewWalks> walks_;
    std::shared_ptr<StartTurns> turns_;
    Core& core_;
    const TurnScanParams& p_;
    std::vector<Eigen::Vector3d> walkAxes_;  // turn_scan_walks_last: the scan's screw walks, still due
    double walkSpacing_{0.0};
    std::vector<ScanPulls> pulls_;  // by start turn axis
};

/// One part of the turn scan as a phase: "turn scan" (startTurns), "tilt scan" (tilts) or "scan walks".
class TurnScanPhase : public Phase {
public:
    enum class Part { StartTurns, Tilts, Walks };
    TurnScanPhase(std::shared_ptr<TurnScan> scan, Part part) : scan_(std::move(scan)), part_(part) {}
    const char* name() const override;
    When when() const override { return When::BeforeScaleSearch; }
    bool run(const Context& ctx) override;
    void clear() override { scan_->clear(); }

private:
    std::shared_ptr<TurnScan> scan_;
    Part part_;
};

}  // namespace unbolt::planners::mabrrt
