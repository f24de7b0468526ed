// The turn scan (TurnScan.h; SE(3), given directions, before the axis probes): free turns from the start about the
// first start_turn_axes directions are scanned, by single-state tests, for the angle where the part, just past
// its blocked pull along that axis, is valid (a keyway at any angle); there it turns and pulls. The tilt scan is
// the rest of the scan about axes that turn one way only; the scan walks are the screw walks it found due.
#include "planners/mabrrt/ext/TurnScan.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

namespace unbolt::planners::mabrrt {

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
constexpr int kScanTurnStride = 8;
/// A free turn's reach: at most 0.9 pi (slerp goes the short way; the turn kept is checked as a motion).
constexpr double kFreeTurn = 0.9 * 3.14159265358979323846;
/// An axis is scanned when it turns this many angular plays (a keyway's window is about one play wide).
constexpr double kScannedPlays = 4.0;  // the scan tests the plain turn every this many spacings (its pulls: every one)
/// turn_scan_tilt_first as a spacing index (the scan's pulls run from 1 to this before the probes).
int tiltScanSpacings(const MabRrtParams& p) {
    return static_cast<int>(std::min<unsigned int>(p.tiltScanFirst, std::numeric_limits<int>::max() - 1));
}
}  // namespace

TurnScan::TurnScan(std::shared_ptr<Probes> probes, std::shared_ptr<ScrewWalks> walks, std::shared_ptr<StartTurns> turns)
    : probes_(std::move(probes)), walks_(std::move(walks)), turns_(std::move(turns)), core_(probes_->core()),
      p_(core_.p) {}

void TurnScan::clear() {
    *turns_ = StartTurns{};
    walkAxes_.clear();
    walkSpacing_ = 0.0;
    pulls_.clear();
}

bool TurnScan::turnedValidAt(const Context& ctx, const DisplacementView& turnView, ob::State* scratch,
                           const Eigen::VectorXd& turn) {
    core_.si->copyState(scratch, core_.tree.root()->state);
    turnView.set(scratch, turn);
    return ctx.isValid(scratch);
}

/// How far the start turns each way about each start turn axis (StartTurns::reach), by single states, no motions (a
/// long free turn is the validator's dearest motion): turned by `first` each way about each axis. Valid: a free
/// turn (up to 0.9 pi; the turn kept is checked as a motion). Invalid: bisected to where it stops; the smallest
/// is the angular play, the scan's spacing (a keyway's window is about that wide).
class TurnScan::TurnReach {
public:
    TurnReach(TurnScan& planner, const Context& ctx, Eigen::Index axes, double first)
        : m_(planner), ctx_(ctx), axes_(axes), first_(first), resolution_(std::ldexp(first, -kPlayBisections)),
          turnView_(planner.core_.si->getStateSpace().get(), DisplacementView::Mode::Rotation),
          target_(planner.core_.si->allocState()), upper_(static_cast<std::size_t>(axes)) {
        turnView_.setReference(m_.core_.tree.root()->state);
        m_.turns_->reach.assign(static_cast<std::size_t>(axes), {0.0, 0.0});
    }
    ~TurnReach() { m_.core_.si->freeState(target_); }
    TurnReach(const TurnReach&) = delete;
    TurnReach& operator=(const TurnReach&) = delete;

    /// Each sense's first test: free, or a bracket [0, hi] of where it stops. A valid state at `first` may have
    /// jumped a wall (a foot turned past a plate's edge): the turn is free only when the states at first / 2,
    /// first / 4, ... are valid too.
    void test() {
        for (Eigen::Index c = 0; c < axes_ && !ctx_.stop(); ++c)
            for (int k = 0; k < 2; ++k) {
                double hi = first_;
                bool free = valid(c, k, first_);
                for (int j = 1; j <= kFreeTurnHalvings && free; ++j) {
                    free = valid(c, k, std::ldexp(first_, -j));
                    if (!free) hi = std::ldexp(first_, -j);
                }
                reach(c, k) = free ? kFreeTurn : 0.0;
                upper(c, k) = free ? kFreeTurn : hi;
            }
    }
    /// The axes free both ways (scanned whatever the play).
    std::vector<Eigen::Index> freeBothWays() {
        std::vector<Eigen::Index> out;
        for (Eigen::Index c = 0; c < axes_; ++c)
            if (std::min(reach(c, 0), reach(c, 1)) >= first_) out.push_back(c);
        return out;
    }
    /// Until the play is known, the window steps use the smallest bracket's top.
    double provisionalPlay() {
        double provisional = std::numeric_limits<double>::infinity();
        for (Eigen::Index c = 0; c < axes_; ++c)
            for (int k = 0; k < 2; ++k)
                if (reach(c, k) < first_) provisional = std::min(provisional, upper(c, k));
        return std::isfinite(provisional) ? provisional : m_.core_.p.turnProbeMin;
    }
    /// The angular play: every blocked sense bisected, one that cannot matter stopped early; then the final play
    /// refines a sense stopped early whose bracket straddles 4 x play, or whose axis another sense qualifies for
    /// the scan (the scan's limit is its reach).
    double play() {
        for (Eigen::Index c = 0; c < axes_ && !ctx_.stop(); ++c)
            for (int k = 0; k < 2; ++k)
                if (reach(c, k) < first_) bisect(c, k, true);
        for (Eigen::Index c = 0; c < axes_ && !ctx_.stop(); ++c) {
            const bool scanned = std::max(reach(c, 0), reach(c, 1)) >= kScannedPlays * play_;
            for (int k = 0; k < 2; ++k)
                if (scanned || (reach(c, k) < kScannedPlays * play_ && upper(c, k) > kScannedPlays * play_))
                    bisect(c, k, false);
        }
        for (Eigen::Index c = 0; c < axes_; ++c)
            for (int k = 0; k < 2; ++k)
                OMPL_DEBUG("%s: turn scan: axis %ld %c: reach %g deg", m_.core_.name.c_str(), static_cast<long>(c),
                           k == 0 ? '+' : '-', reach(c, k) * kDegrees);
        return std::isfinite(play_) ? play_ : m_.core_.p.turnProbeMin;
    }

private:
    double& reach(Eigen::Index c, int k) { return m_.turns_->reach[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)]; }
    double& upper(Eigen::Index c, int k) { return upper_[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)]; }
    bool valid(Eigen::Index c, int k, double angle) {
        const Eigen::VectorXd dir = (k == 0 ? 1.0 : -1.0) * m_.core_.givenDirections.col(c);
        return m_.turnedValidAt(ctx_, turnView_, target_, angle * dir);
    }
    /// A blocked sense's bracket [lo, hi] of where the turn stops, bisected to first / 2^kPlayBisections; `early`:
    /// one that cannot matter stops at once: at least the play found so far (not a new smallest) and below
    /// 4 x it (its axis is not scanned for it).
    void bisect(Eigen::Index c, int k, bool early) {
        double& lo = reach(c, k);
        double& hi = upper(c, k);
        while (hi - lo > 1.5 * resolution_ && !(early && lo >= play_ && hi <= kScannedPlays * play_)) {
            const double mid = 0.5 * (lo + hi);
            (valid(c, k, mid) ? lo : hi) = mid;
        }
        if (lo > 0.0) play_ = std::min(play_, lo);
    }

    TurnScan& m_;
    const Context ctx_;
    Eigen::Index axes_;
    double first_, resolution_;
    DisplacementView turnView_;
    ob::State* target_;
    std::vector<std::array<double, 2>> upper_;
    double play_{std::numeric_limits<double>::infinity()};
};

bool TurnScan::startTurns(const Context& ctx) {
    if (!p_.turnScan || !core_.p.turnProbes || !core_.rotationPossible || core_.p.probeFrame != MabRrtParams::kFrameGiven ||
        core_.givenDirections.rows() != 3 || core_.givenDirections.cols() == 0 || core_.tree.solved())
        return false;
    const auto t0 = Clock::now();
    const std::size_t checks0 = ctx.counters().motionChecks;
    const auto axes = std::min<Eigen::Index>(core_.givenDirections.cols(), core_.p.startTurnAxes);
    const double first = core_.p.turnProbeStop > 0.0 ? core_.p.turnProbeStop : kFirstTurn;
    const auto report = [&](bool solved, const char* outcome) {
        ctx.stats().axisProbeSeconds += since(t0);
        ctx.stats().axisProbeChecks += ctx.counters().motionChecks - checks0;
        OMPL_INFORM("%s: turn scan: %zu motion checks, %zu states tested, play %g deg, %s in %.4f s", core_.name.c_str(),
                    ctx.counters().motionChecks - checks0, ctx.stats().scanStates, turns_->play * kDegrees, outcome,
                    since(t0));
        return solved;
    };
    double play = 0.0;
    {
        TurnReach reach(*this, ctx, axes, first);
        reach.test();
        // turn_scan_round: the axes free both ways try their round angles before any bisection.
        const std::vector<Eigen::Index> freeBoth = reach.freeBothWays();
        turns_->play = reach.provisionalPlay();
        if (scanPulls(ctx, freeBoth, ScanPass::Round)) return report(true, "solved at a round angle (the play not bisected)");
        play = reach.play();
    }
    turns_->play = play;
    // The axes that turn (4 spacings or more) are scanned. One that does not turn freely both ways (a tilt, or a
    // key to its stop) is scanned turn_scan_tilt_first spacings far, and on after the axis probes if they fail.
    std::vector<Eigen::Index> scanned;
    turns_->tilts.clear();
    for (Eigen::Index c = 0; c < axes; ++c) {
        const auto& r = turns_->reach[static_cast<std::size_t>(c)];
        if (std::max(r[0], r[1]) < kScannedPlays * play) continue;
        (std::min(r[0], r[1]) < first ? turns_->tilts : scanned).push_back(c);
    }
    const int tiltFirst = tiltScanSpacings(core_.p);
    // (a tilt's round angles go just before its first spacings: here if turn_scan_tilt_first > 0, else later)
    const bool solved = scanPulls(ctx, scanned, ScanPass::Spacing) ||
                        (tiltFirst > 0 && scanPulls(ctx, turns_->tilts, ScanPass::Round)) ||
                        scanPulls(ctx, turns_->tilts, ScanPass::Spacing, 1, tiltFirst);
    return report(solved, solved ? "solved" : "not solved");
}

bool TurnScan::tilts(const Context& ctx) {
    if (turns_->tilts.empty() || core_.tree.solved() || ctx.stop()) return core_.tree.solved();
    const auto t0 = Clock::now();
    const std::size_t checks0 = ctx.counters().motionChecks;
    const std::vector<Eigen::Index> axes = std::move(turns_->tilts);
    turns_->tilts.clear();
    const int tiltFirst = tiltScanSpacings(core_.p);
    const bool solved = (tiltFirst == 0 && scanPulls(ctx, axes, ScanPass::Round)) ||
                        scanPulls(ctx, axes, ScanPass::Spacing, tiltFirst + 1);
    ctx.stats().axisProbeSeconds += since(t0);
    ctx.stats().axisProbeChecks += ctx.counters().motionChecks - checks0;
    OMPL_INFORM("%s: tilt scan: %zu motion checks, %s in %.4f s", core_.name.c_str(), ctx.counters().motionChecks - checks0,
                solved ? "solved" : "not solved", since(t0));
    return solved;
}

/// One TurnScan::scanPulls() call: about each axis, the pulls along it from the start (probed once per solve, shared by
/// the passes); where one is blocked, the part just past that contact is valid only at the angle that lets it
/// through: the scan looks for that angle, turns there and pulls.
class TurnScan::ScanPullRun {
public:
    using Pull = ScanPulls::Pull;

    ScanPullRun(TurnScan& planner, const Context& ctx, bool round)
        : m_(planner), ctx_(ctx), probes_(ctx.withView(planner.core_.probeView)), round_(round), play_(planner.turns_->play),
          turnView_(planner.core_.si->getStateSpace().get(), DisplacementView::Mode::Rotation),
          target_(planner.core_.si->allocState()), reached_(planner.core_.si->allocState()) {
        turnView_.setReference(m_.core_.tree.root()->state);
    }
    ~ScanPullRun() {
        m_.core_.si->freeState(target_);
        m_.core_.si->freeState(reached_);
    }
    ScanPullRun(const ScanPullRun&) = delete;
    ScanPullRun& operator=(const ScanPullRun&) = delete;

    /// Scans about start turn axis c (spacings from..to in the spacing pass); true if that reached the goal.
    bool scan(Eigen::Index c, int from, int to) {
        const Eigen::VectorXd a = m_.core_.givenDirections.col(c);
        ScanPulls& cached = pullsAbout(c, a);
        if (solved_ || cached.open) return solved_;
        if (round_) {
            roundAngles(c, a, cached);
            return solved_;  // (no walks: the spacing pass decides those)
        }
        for (const Pull& pull : cached.pulls) axialPlay_ = std::min(axialPlay_, pull.depth - m_.core_.probeBackoff());
        walkAxes_.push_back(a);
        spacings(c, a, cached, from, to);
        return solved_;
    }

    /// A free turn whose pulls are blocked at every angle: a thread? Screw walks about those axes, the axial
    /// offsets spaced by screw_walk_resolution x the axial play found by the pulls.
    bool walks() {
        const auto& p = m_.core_.p;
        if (solved_ || walkAxes_.empty() || ctx_.stop() || !std::isfinite(axialPlay_) || !(axialPlay_ > 0.0))
            return solved_;
        const double spacing = p.screwWalkResolution * axialPlay_;
        if (p.walksAfterProbes) {  // (a tilt scan's join those still due: the finer spacing)
            m_.walkSpacing_ = m_.walkAxes_.empty() ? spacing : std::min(m_.walkSpacing_, spacing);
            m_.walkAxes_.insert(m_.walkAxes_.end(), walkAxes_.begin(), walkAxes_.end());
            return false;
        }
        m_.walks_->walk(ctx_, walkAxes_, spacing);  // at once (its time and checks count in this scan's)
        return m_.core_.tree.solved();
    }

private:
    /// The pulls from the start along +-a, probed once per solve; a clear one is taken (the axis is open).
    ScanPulls& pullsAbout(Eigen::Index c, const Eigen::VectorXd& a) {
        auto& cache = m_.pulls_;
        if (cache.size() <= static_cast<std::size_t>(c)) cache.resize(static_cast<std::size_t>(c) + 1);
        ScanPulls& cached = cache[static_cast<std::size_t>(c)];
        if (cached.probed) return cached;
        cached.probed = true;
        for (const double sgn : {1.0, -1.0}) {
            bool clear = false;
            const double t = m_.probes_->probe(probes_, m_.core_.tree.root(), sgn * a, target_, reached_, 0.0, 0.0, nullptr, &clear);
            if (!clear) cached.pulls.push_back({sgn * a, t + m_.core_.probeBackoff()});
            if (clear && !cached.open) solved_ = m_.core_.tree.checkGoal(m_.core_.tree.add(reached_, m_.core_.tree.root(), kTagAxisProbe));
            cached.open = cached.open || clear;
        }
        return cached;
    }

    /// turn_scan_round: the multiples of that angle (nearest first, both senses).
    void roundAngles(Eigen::Index c, const Eigen::VectorXd& a, ScanPulls& cached) {
        auto& r = m_.turns_->reach[static_cast<std::size_t>(c)];
        const double limit = std::max(r[0], r[1]), step = m_.p_.scanRoundAngle;
        for (int i = 1; i * step < limit && !solved_ && cached.attempts < kScanAttempts && !ctx_.stop(); ++i)
            for (int k = 0; k < 2 && !solved_; ++k) {
                const double angle = (k == 0 ? 1.0 : -1.0) * i * step;
                if (std::abs(angle) >= r[static_cast<std::size_t>(k)]) continue;
                for (const Pull& pull : cached.pulls) tryPull(c, a, cached, angle, pull);
            }
    }

    /// Spacings from..to of the angular play, both senses.
    void spacings(Eigen::Index c, const Eigen::VectorXd& a, ScanPulls& cached, int from, int to) {
        auto& r = m_.turns_->reach[static_cast<std::size_t>(c)];
        const double limit = std::max(r[0], r[1]);
        for (int i = from; i <= to && i * play_ < limit && !solved_ && cached.attempts < kScanAttempts && !ctx_.stop();
             ++i)
            for (int k = 0; k < 2 && !solved_ && cached.attempts < kScanAttempts; ++k) {
                const double angle = (k == 0 ? 1.0 : -1.0) * i * play_;
                if (std::abs(angle) >= r[static_cast<std::size_t>(k)]) continue;
                // Only a turn that gets there can use a hit: where the part turned (not pulled) is invalid, the
                // turn stops short of it, so no angle past it is reached (tested every few spacings).
                if (i % kScanTurnStride == 0 && !m_.turnedValidAt(ctx_, turnView_, target_, angle * a)) {
                    r[static_cast<std::size_t>(k)] = std::abs(angle);
                    continue;
                }
                for (const Pull& pull : cached.pulls) tryPull(c, a, cached, angle, pull);
            }
    }

    /// The start turned by `angle` about a and moved just past `pull`'s contact is valid.
    bool posed(const Eigen::VectorXd& a, double angle, const Pull& pull) {
        m_.core_.si->copyState(target_, m_.core_.tree.root()->state);
        turnView_.set(target_, angle * a);
        m_.core_.probeView.set(target_, m_.core_.probeView.get(m_.core_.tree.root()->state) + pull.depth * pull.dir);
        return ctx_.isValid(target_, &ctx_.stats().turnScanPulls);
    }

    /// The window of valid angles around a hit (steps of a quarter spacing; the round pass, whose step may be a
    /// coarser provisional play, bisects each edge within its last step): its middle is where the turn goes.
    double windowMiddle(const Eigen::VectorXd& a, double angle, const Pull& pull) {
        double lo = angle, hi = angle;
        const double w = 0.25 * play_;
        for (int j = 0; j < kScanWindowSteps && posed(a, hi + w, pull); ++j) hi += w;
        for (int j = 0; j < kScanWindowSteps && posed(a, lo - w, pull); ++j) lo -= w;
        for (int e = 0; round_ && e < 2; ++e) {
            double& edge = e == 0 ? hi : lo;
            const double sgn = e == 0 ? 1.0 : -1.0;
            for (int j = 1; j <= kRoundEdgeBisections; ++j) {
                const double step = sgn * std::ldexp(w, -j);
                if (posed(a, edge + step, pull)) edge += step;
            }
        }
        OMPL_DEBUG("%s: turn scan: pull window [%g, %g] deg", m_.core_.name.c_str(), lo * kDegrees, hi * kDegrees);
        return 0.5 * (lo + hi);
    }

    /// The part posed at `angle`, just past `pull`'s contact, is valid: centre on that window, turn there, pull.
    void tryPull(Eigen::Index c, const Eigen::VectorXd& a, ScanPulls& cached, double angle, const Pull& pull) {
        if (solved_ || cached.attempts >= kScanAttempts || !posed(a, angle, pull)) return;
        const double mid = windowMiddle(a, angle, pull);
        m_.core_.si->copyState(target_, m_.core_.tree.root()->state);
        turnView_.set(target_, mid * a);
        double& turnEnd = m_.turns_->reach[static_cast<std::size_t>(c)][static_cast<std::size_t>(mid > 0.0 ? 0 : 1)];
        if (!(std::abs(mid) < turnEnd)) return;
        std::pair<ob::State*, double> last{reached_, 0.0};
        if (!ctx_.checkMotion(m_.core_.tree.root()->state, target_, last)) {  // the turn stops short: no angle past it
            turnEnd = std::min(turnEnd, last.second * std::abs(mid));
            return;
        }
        Motion* turned = m_.core_.tree.add(target_, m_.core_.tree.root(), kTagAxisProbe);
        ++ctx_.stats().turnProbes;
        if (m_.core_.tree.checkGoal(turned)) {
            solved_ = true;
            return;
        }
        double travel = 0.0;
        ++ctx_.stats().axisProbes;
        Motion* end = m_.probes_->slideProbe(probes_, turned, pull.dir, kTagAxisProbe, m_.core_.p.probeSlides, m_.core_.probeBackoff(),
                                    0.0, &travel);
        if (!m_.core_.tree.solved() && travel >= m_.core_.p.axisProbeMinFraction * m_.core_.sceneScaleOrExtent())
            m_.probes_->probeFrom(ctx_, end, m_.core_.p.connectEndProbes, Probes::kEndProbeDepth);
        solved_ = m_.core_.tree.solved();
        ++cached.attempts;  // a thread has hits at every angle: a helix, not a keyway
    }

    TurnScan& m_;
    const Context ctx_;
    const Context probes_;  // the pulls: translation only
    bool round_;
    double play_;
    DisplacementView turnView_;
    ob::State* target_;
    ob::State* reached_;
    bool solved_{false};
    std::vector<Eigen::Vector3d> walkAxes_;  // the free turns' axes, for screw walks if the scans fail
    double axialPlay_{std::numeric_limits<double>::infinity()};
};

bool TurnScan::scanPulls(const Context& ctx, const std::vector<Eigen::Index>& axes, ScanPass pass, int from, int to) {
    const bool round = pass == ScanPass::Round;
    if (axes.empty() || (round ? !(p_.scanRoundAngle > 0.0) : from > to)) return false;
    ScanPullRun run(*this, ctx, round);
    bool solved = false;
    for (std::size_t ai = 0; ai < axes.size() && !solved && !ctx.stop(); ++ai) solved = run.scan(axes[ai], from, to);
    return run.walks() || solved;
}

bool TurnScan::scanWalks(const Context& ctx) {
    if (walkAxes_.empty() || core_.tree.solved() || ctx.stop()) return core_.tree.solved();
    const auto t0 = Clock::now();
    const std::size_t checks0 = ctx.counters().motionChecks;
    const std::vector<Eigen::Vector3d> axes = std::move(walkAxes_);
    walkAxes_.clear();
    walks_->walk(ctx, axes, walkSpacing_);
    ctx.stats().axisProbeSeconds += since(t0);
    ctx.stats().axisProbeChecks += ctx.counters().motionChecks - checks0;
    return core_.tree.solved();
}

const char* TurnScanPhase::name() const {
    switch (part_) {
        case Part::StartTurns: return "turn scan";
        case Part::Tilts: return "tilt scan";
        case Part::Walks: return "scan walks";
    }
    return "turn scan";
}

bool TurnScanPhase::run(const Context& ctx) {
    switch (part_) {
        case Part::StartTurns: return scan_->startTurns(ctx);
        case Part::Tilts: return scan_->tilts(ctx);
        case Part::Walks: return scan_->scanWalks(ctx);
    }
    return false;
}

}  // namespace unbolt::planners::mabrrt
