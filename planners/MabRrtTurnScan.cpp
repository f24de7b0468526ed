// MabRrt's turn scan (SE(3), given directions, before the axis probes): free turns from the start about the
// first start_turn_axes directions are scanned, by single-state tests, for the angle where the part, just past
// its blocked pull along that axis, is valid (a keyway at any angle); there it turns and pulls. The tilt scan is
// the rest of the scan about axes that turn one way only; the scan walks are the screw walks it found due.
#include "planners/MabRrt.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

namespace unbolt::planners {

namespace ob = ompl::base;

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
constexpr int kScanWindowSteps = 4;  // the valid window around a scan hit: steps of a quarter spacing each way
constexpr int kRoundEdgeBisections = 3;  // a round pass's window edge: within a step / 2^3
constexpr int kPlayBisections = 8;  // a blocked turn's end: within turn_probe_stop / 2^8
constexpr double kFirstTurn = 0.2617993877991494;  // the first turn tested without turn_probe_stop (pi/12)
constexpr int kFreeTurnHalvings = 3;  // a turn valid at turn_probe_stop is free if valid at its halves down to / 2^3
constexpr int kScanAttempts = 2;     // turns and pulls from scan hits per axis, at most (a thread has hits everywhere)
constexpr int kScanTurnStride = 8;  // the scan tests the plain turn every this many spacings (its pulls: every one)
/// turn_scan_tilt_first as a spacing index (the scan's pulls run from 1 to this before the probes).
int tiltScanSpacings(const MabRrtParams& p) {
    return static_cast<int>(std::min<unsigned int>(p.tiltScanFirst, std::numeric_limits<int>::max() - 1));
}
}  // namespace

bool MabRrt::turnedValidAt(const Context& ctx, const DisplacementView& turnView, ob::State* scratch,
                           const Eigen::VectorXd& turn) {
    si_->copyState(scratch, root_->state);
    turnView.set(scratch, turn);
    return ctx.isValid(scratch);
}

bool MabRrt::scanStartTurns(const Context& ctx) {
    if (!p_.turnScan || !p_.turnProbes || !rotationPossible_ || p_.probeFrame != MabRrtParams::kFrameGiven ||
        givenDirections_.rows() != 3 || givenDirections_.cols() == 0 || goalMotion_ != nullptr)
        return false;
    const auto t0 = Clock::now();
    const std::size_t checks0 = counters_.motionChecks;
    DisplacementView turnView(si_->getStateSpace().get(), DisplacementView::Mode::Rotation);
    turnView.setReference(root_->state);
    ob::State* target = si_->allocState();
    const auto axes = std::min<Eigen::Index>(givenDirections_.cols(), p_.startTurnAxes);
    // 1. Single states, no motions (a long free turn is the validator's dearest motion): turned by
    //    turn_probe_stop each way about each axis. Valid: a free turn (up to 0.9 pi; the turn kept is checked
    //    as a motion). Invalid: bisected to where it stops; the smallest is the angular play, the scan's spacing
    //    (a keyway's window is about that wide).
    scanReach_.assign(static_cast<std::size_t>(axes), {0.0, 0.0});
    auto& reach = scanReach_;
    double play = std::numeric_limits<double>::infinity();
    const double first = p_.turnProbeStop > 0.0 ? p_.turnProbeStop : kFirstTurn;
    const auto turnedValid = [&](double angle, const Eigen::VectorXd& a) {
        return turnedValidAt(ctx, turnView, target, angle * a);
    };
    // A blocked sense's bracket [lo, hi] of where the turn stops, bisected to first / 2^kPlayBisections; one
    // that cannot matter stops early: at least the play found so far (not a new smallest) and below 4 x it (its
    // axis is not scanned for it). Refined later if the play drops or its axis is scanned after all.
    std::vector<std::array<double, 2>> upper(static_cast<std::size_t>(axes));
    const double resolution = std::ldexp(first, -kPlayBisections);
    const auto bisect = [&](Eigen::Index c, int k, bool early) {
        const Eigen::VectorXd dir = (k == 0 ? 1.0 : -1.0) * givenDirections_.col(c);
        double& lo = reach[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)];
        double& hi = upper[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)];
        while (hi - lo > 1.5 * resolution && !(early && lo >= play && hi <= 4.0 * play)) {
            const double mid = 0.5 * (lo + hi);
            (turnedValid(mid, dir) ? lo : hi) = mid;
        }
        if (lo > 0.0) play = std::min(play, lo);
    };
    for (Eigen::Index c = 0; c < axes && !ctx.stop(); ++c)
        for (int k = 0; k < 2; ++k) {
            const Eigen::VectorXd dir = (k == 0 ? 1.0 : -1.0) * givenDirections_.col(c);
            double lo = 0.0, hi = first;
            // A valid state at `first` may have jumped a wall (a foot turned past a plate's edge): the turn is
            // free only when the states at first / 2, first / 4, ... are valid too.
            bool free = turnedValid(first, dir);
            for (int j = 1; j <= kFreeTurnHalvings && free; ++j) {
                free = turnedValid(std::ldexp(first, -j), dir);
                if (!free) hi = std::ldexp(first, -j);
            }
            reach[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)] = free ? 0.9 * M_PI : lo;
            upper[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)] = free ? 0.9 * M_PI : hi;
        }
    // turn_scan_round: the axes free both ways (scanned whatever the play) try their round angles before any
    // bisection; the window steps use the smallest bracket's top as the play until the play is known.
    std::vector<Eigen::Index> freeBoth;
    double provisional = std::numeric_limits<double>::infinity();
    for (Eigen::Index c = 0; c < axes; ++c) {
        const auto& r = reach[static_cast<std::size_t>(c)];
        if (std::min(r[0], r[1]) >= first) freeBoth.push_back(c);
        for (int k = 0; k < 2; ++k)
            if (r[static_cast<std::size_t>(k)] < first)
                provisional = std::min(provisional, upper[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)]);
    }
    const auto report = [&](bool solved, const char* outcome) {
        counters_.stats.axisProbeSeconds += since(t0);
        counters_.stats.axisProbeChecks += counters_.motionChecks - checks0;
        OMPL_INFORM("%s: turn scan: %zu motion checks, %zu states tested, play %g rad, %s in %.4f s", getName().c_str(),
                    counters_.motionChecks - checks0, counters_.stats.scanStates, scanPlay_, outcome, since(t0));
        return solved;
    };
    scanPlay_ = std::isfinite(provisional) ? provisional : p_.turnProbeMin;
    if (scanPulls(ctx, freeBoth, ScanPass::Round)) {
        si_->freeState(target);
        return report(true, "solved at a round angle (the play not bisected)");
    }
    for (Eigen::Index c = 0; c < axes && !ctx.stop(); ++c)
        for (int k = 0; k < 2; ++k)
            if (reach[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)] < first) bisect(c, k, true);
    // The play is final: a sense stopped early whose bracket now straddles 4 x play, or whose axis another sense
    // qualifies for the scan, is bisected on (the scan's limit is its reach).
    for (Eigen::Index c = 0; c < axes && !ctx.stop(); ++c) {
        const auto& r = reach[static_cast<std::size_t>(c)];
        const bool scanned = std::max(r[0], r[1]) >= 4.0 * play;
        for (int k = 0; k < 2; ++k) {
            const double lo = r[static_cast<std::size_t>(k)], hi = upper[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)];
            if (scanned || (lo < 4.0 * play && hi > 4.0 * play)) bisect(c, k, false);
        }
    }
    for (Eigen::Index c = 0; c < axes; ++c)
        for (int k = 0; k < 2; ++k)
            OMPL_DEBUG("%s: turn scan: axis %ld (%g %g %g) %c: reach %g", getName().c_str(), static_cast<long>(c),
                       givenDirections_(0, c), givenDirections_(1, c), givenDirections_(2, c), k == 0 ? '+' : '-',
                       reach[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)]);
    if (!std::isfinite(play)) play = p_.turnProbeMin;
    si_->freeState(target);
    scanPlay_ = play;
    // 2. The axes that turn (4 spacings or more) are scanned. One that does not turn freely both ways (a tilt, or
    //    a key to its stop) is scanned turn_scan_tilt_first spacings far, and on after the axis probes if they fail.
    std::vector<Eigen::Index> scanned;
    scanTilts_.clear();
    for (Eigen::Index c = 0; c < axes; ++c) {
        const auto& r = reach[static_cast<std::size_t>(c)];
        if (std::max(r[0], r[1]) < 4.0 * play) continue;
        (std::min(r[0], r[1]) < first ? scanTilts_ : scanned).push_back(c);
    }
    const int tiltFirst = tiltScanSpacings(p_);
    // (a tilt's round angles go just before its first spacings: here if turn_scan_tilt_first > 0, else later)
    const bool solved = scanPulls(ctx, scanned, ScanPass::Spacing) ||
                        (tiltFirst > 0 && scanPulls(ctx, scanTilts_, ScanPass::Round)) ||
                        scanPulls(ctx, scanTilts_, ScanPass::Spacing, 1, tiltFirst);
    return report(solved, solved ? "solved" : "not solved");
}

bool MabRrt::scanTilts(const Context& ctx) {
    if (scanTilts_.empty() || goalMotion_ != nullptr || ctx.stop()) return goalMotion_ != nullptr;
    const auto t0 = Clock::now();
    const std::size_t checks0 = counters_.motionChecks;
    const std::vector<Eigen::Index> axes = std::move(scanTilts_);
    scanTilts_.clear();
    const int tiltFirst = tiltScanSpacings(p_);
    const bool solved = (tiltFirst == 0 && scanPulls(ctx, axes, ScanPass::Round)) ||
                        scanPulls(ctx, axes, ScanPass::Spacing, tiltFirst + 1);
    counters_.stats.axisProbeSeconds += since(t0);
    counters_.stats.axisProbeChecks += counters_.motionChecks - checks0;
    OMPL_INFORM("%s: tilt scan: %zu motion checks, %s in %.4f s", getName().c_str(), counters_.motionChecks - checks0,
                solved ? "solved" : "not solved", since(t0));
    return solved;
}

bool MabRrt::scanPulls(const Context& ctx, const std::vector<Eigen::Index>& axes, ScanPass pass,
                       int from, int to) {
    const bool round = pass == ScanPass::Round;
    if (axes.empty() || (round ? !(p_.scanRoundAngle > 0.0) : from > to)) return false;
    DisplacementView turnView(si_->getStateSpace().get(), DisplacementView::Mode::Rotation);
    turnView.setReference(root_->state);
    ob::State* target = si_->allocState();
    ob::State* reached = si_->allocState();
    const double play = scanPlay_;
    auto& reach = scanReach_;
    const auto turnedValid = [&](double angle, const Eigen::VectorXd& a) {
        return turnedValidAt(ctx, turnView, target, angle * a);
    };
    const Context probes = ctx.withView(probeView_);
    bool solved = false;
    std::vector<Eigen::Vector3d> walkAxes;  // the free turns' axes, for screw walks if the scans fail
    double axialPlay = std::numeric_limits<double>::infinity();
    // About each axis (one that turns 4 plays or more), the pulls along it from the start: where one is blocked,
    // the part just past that contact is valid only at the angle that lets it through.
    for (std::size_t ai = 0; ai < axes.size() && !solved && !ctx.stop(); ++ai) {
        const Eigen::Index c = axes[ai];
        auto& r = reach[static_cast<std::size_t>(c)];
        const Eigen::VectorXd a = givenDirections_.col(c);
        using Pull = ScanPulls::Pull;
        if (scanPullCache_.size() <= static_cast<std::size_t>(c))
            scanPullCache_.resize(static_cast<std::size_t>(c) + 1);
        ScanPulls& cached = scanPullCache_[static_cast<std::size_t>(c)];  // probed once per solve (both passes)
        if (!cached.probed) {
            cached.probed = true;
            for (const double sgn : {1.0, -1.0}) {
                bool clear = false;
                const double t = probe(probes, root_, sgn * a, target, reached, 0.0, 0.0, nullptr, &clear);
                if (!clear) cached.pulls.push_back({sgn * a, t + probeBackoff()});
                if (clear && !cached.open) solved = checkGoal(addMotion(reached, root_, kTagAxisProbe));
                cached.open = cached.open || clear;
            }
        }
        if (cached.open) continue;
        const std::vector<Pull>& pulls = cached.pulls;
        // Nearest angles first, both senses, both pulls: the first valid state is the window's edge; its middle
        // (steps of a quarter spacing) is where the turn goes.
        const auto posed = [&](double angle, const Pull& pull) {
            si_->copyState(target, root_->state);
            turnView.set(target, angle * a);
            probeView_.set(target, probeView_.get(root_->state) + pull.depth * pull.dir);
            return ctx.isValid(target, &counters_.stats.turnScanPulls);
        };
        const double limit = std::max(r[0], r[1]);
        int& attempts = cached.attempts;  // (both passes: at most kScanAttempts about an axis)
        // The part posed at `angle`, just past `pull`'s contact, is valid: centre on that window, turn there, pull.
        const auto tryPull = [&](double angle, const Pull& pull) {
            if (solved || attempts >= kScanAttempts || !posed(angle, pull)) return;
            double lo = angle, hi = angle;
            const double w = 0.25 * play;
            for (int j = 0; j < kScanWindowSteps && posed(hi + w, pull); ++j) hi += w;
            for (int j = 0; j < kScanWindowSteps && posed(lo - w, pull); ++j) lo -= w;
            // The round pass may step by a provisional play, coarser than the window: each edge is bisected
            // within its last step, so the turn still goes to the window's middle.
            for (int e = 0; round && e < 2; ++e) {
                double& edge = e == 0 ? hi : lo;
                const double sgn = e == 0 ? 1.0 : -1.0;
                for (int j = 1; j <= kRoundEdgeBisections; ++j) {
                    const double step = sgn * std::ldexp(w, -j);
                    if (posed(edge + step, pull)) edge += step;
                }
            }
            const double mid = 0.5 * (lo + hi);
            si_->copyState(target, root_->state);
            turnView.set(target, mid * a);
            OMPL_DEBUG("%s: turn scan: axis %ld, pull window [%g, %g] rad", getName().c_str(), static_cast<long>(c), lo,
                       hi);
            double& turnEnd = r[static_cast<std::size_t>(mid > 0.0 ? 0 : 1)];
            if (!(std::abs(mid) < turnEnd)) return;
            std::pair<ob::State*, double> last{reached, 0.0};
            if (!ctx.checkMotion(root_->state, target, last)) {  // the turn stops short: no angle past it
                turnEnd = std::min(turnEnd, last.second * std::abs(mid));
                return;
            }
            Motion* turned = addMotion(target, root_, kTagAxisProbe);
            ++counters_.stats.turnProbes;
            if (checkGoal(turned)) {
                solved = true;
                return;
            }
            double travel = 0.0;
            ++counters_.stats.axisProbes;
            Motion* end =
                slideProbe(probes, turned, pull.dir, kTagAxisProbe, p_.probeSlides, probeBackoff(), 0.0, &travel);
            if (goalMotion_ == nullptr && travel >= p_.axisProbeMinFraction * sceneScaleOrExtent())
                probeFrom(ctx, end, p_.connectEndProbes, kEndProbeDepth);
            solved = goalMotion_ != nullptr;
            ++attempts;  // a thread has hits at every angle: a helix, not a keyway
        };
        // turn_scan_round: the multiples of that angle (nearest first, both senses).
        const double step = p_.scanRoundAngle;
        for (int i = 1; round && i * step < limit && !solved && attempts < kScanAttempts && !ctx.stop(); ++i)
            for (int k = 0; k < 2 && !solved; ++k) {
                const double angle = (k == 0 ? 1.0 : -1.0) * i * step;
                if (std::abs(angle) >= r[static_cast<std::size_t>(k)]) continue;
                for (const Pull& pull : pulls) tryPull(angle, pull);
            }
        if (round) continue;  // (no walks: the spacing pass decides those)
        for (const Pull& pull : pulls) axialPlay = std::min(axialPlay, pull.depth - probeBackoff());
        walkAxes.push_back(a);
        for (int i = from; i <= to && i * play < limit && !solved && attempts < kScanAttempts && !ctx.stop(); ++i)
            for (int k = 0; k < 2 && !solved && attempts < kScanAttempts; ++k) {
                const double sgn = k == 0 ? 1.0 : -1.0;
                const double angle = sgn * i * play;
                if (std::abs(angle) >= r[static_cast<std::size_t>(k)]) continue;
                // Only a turn that gets there can use a hit: where the part turned (not pulled) is invalid, the
                // turn stops short of it, so no angle past it is reached (tested every few spacings).
                if (i % kScanTurnStride == 0 && !turnedValid(angle, a)) {
                    r[static_cast<std::size_t>(k)] = std::abs(angle);
                    continue;
                }
                for (const Pull& pull : pulls) tryPull(angle, pull);
            }
    }
    si_->freeState(target);
    si_->freeState(reached);
    // A free turn whose pulls are blocked at every angle: a thread? Screw walks about those axes, the axial
    // offsets spaced by screw_walk_resolution x the axial play found by the pulls.
    if (!solved && !walkAxes.empty() && !ctx.stop() && std::isfinite(axialPlay) && axialPlay > 0.0) {
        if (p_.walksAfterProbes) {  // (a tilt scan's join those still due: the finer spacing)
            const double spacing = p_.screwWalkResolution * axialPlay;
            scanWalkSpacing_ = scanWalkAxes_.empty() ? spacing : std::min(scanWalkSpacing_, spacing);
            scanWalkAxes_.insert(scanWalkAxes_.end(), walkAxes.begin(), walkAxes.end());
        } else {  // at once (its time and checks count in this scan's)
            screwWalks(ctx, walkAxes, p_.screwWalkResolution * axialPlay);
            solved = goalMotion_ != nullptr;
        }
    }
    return solved;
}

void MabRrt::runScanWalks(const Context& ctx) {
    if (scanWalkAxes_.empty() || goalMotion_ != nullptr || ctx.stop()) return;
    const auto t0 = Clock::now();
    const std::size_t checks0 = counters_.motionChecks;
    const std::vector<Eigen::Vector3d> axes = std::move(scanWalkAxes_);
    scanWalkAxes_.clear();
    screwWalks(ctx, axes, scanWalkSpacing_);
    counters_.stats.axisProbeSeconds += since(t0);
    counters_.stats.axisProbeChecks += counters_.motionChecks - checks0;
}

}  // namespace unbolt::planners
