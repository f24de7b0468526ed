// MabRrt's extensions as an explicit, ordered list (planners/mabrrt/Extension.h): which phases and arms
// setup() plugs into the paper's core, and in what order. mabrrt-paper's parameters switch every one off, so
// its list is empty: the core alone (Alg. 1-3).
#include "planners/MabRrt.h"

#include <functional>
#include <utility>

namespace unbolt::planners {

using mabrrt::Phase;

/// A phase whose work is a MabRrt member (the axis probes, the turn scan, the screw probe and walks).
class MabRrt::MemberPhase : public Phase {
public:
    MemberPhase(const char* name, When when, std::function<bool(const Context&)> run)
        : name_(name), when_(when), run_(std::move(run)) {}
    const char* name() const override { return name_; }
    When when() const override { return when_; }
    bool run(const Context& ctx) override { return run_(ctx); }

private:
    const char* name_;
    When when_;
    std::function<bool(const Context&)> run_;
};

void MabRrt::buildExtensions() {
    phases_.clear();
    arms_.clear();
    connect_.fill(nullptr);
    using When = Phase::When;
    const auto add = [this](const char* name, When when, std::function<bool(const Context&)> run) {
        phases_.push_back(std::make_unique<MemberPhase>(name, when, std::move(run)));
    };
    if (p_.axisProbes && p_.probeFrame != MabRrtParams::kFramePca) {
        // Before Alg. 1, until one reaches the goal: the turn scan (SE(3), given directions), the axis probes
        // (with slides, turn probes, pivot slides), the rest of the scan about the tilts it left for later, then
        // the screw walks the scan found due (turn_scan_walks_last; off: the scan walks at once).
        add("turn scan", When::BeforeScaleSearch, [this](const Context& c) { return scanStartTurns(c); });
        add("axis probes", When::BeforeScaleSearch, [this](const Context& c) { return probeAxes(c); });
        add("tilt scan", When::BeforeScaleSearch, [this](const Context& c) { return scanTilts(c); });
        add("scan walks", When::BeforeScaleSearch, [this](const Context& c) {
            runScanWalks(c);
            return goalMotion_ != nullptr;
        });
    }
    if (p_.axisProbes && p_.probeFrame == MabRrtParams::kFramePca)  // the principal axes need Alg. 1 first
        add("axis probes", When::AfterScaleSearch, [this](const Context& c) { return probeAxes(c); });
    if (p_.axisProbes)  // SE(3): the screw axis's turn from the start, then the screw walks
        add("screw probe and walks", When::AfterScaleSearch, [this](const Context& c) {
            if (rotationInUse()) screwProbes(c);
            return goalMotion_ != nullptr;
        });
    if (p_.connectArms) {
        arms_.push_back(makeConnectArm(1));  // MabRrtConnect.cpp
        arms_.push_back(makeConnectArm(-1));
        if (rotationPossible_ && p_.rotationArm) arms_.push_back(makeRotationArm());  // MabRrtRotation.cpp
    }
    local_.reset();
    if (p_.localStall > 0 && view_.supported()) addLocalArms();  // planners/mabrrt/LocalScale.cpp
    armCount_ = 3 + arms_.size();
}

std::vector<std::string> MabRrt::extensionNames() const {
    std::vector<std::string> names;
    for (const auto& phase : phases_) names.emplace_back(phase->name());
    for (const auto& arm : arms_) names.emplace_back(std::string("arm: ") + arm->name());
    return names;
}

bool MabRrt::runPhases(const Context& ctx, Phase::When when, mabrrt::PhaseBudget& budget, std::size_t& slotsLeft) {
    bool& ran = when == Phase::When::BeforeScaleSearch ? core_.ranBefore : core_.ranAfter;
    bool any = false;
    for (const auto& phase : phases_) any = any || phase->when() == when;
    if (!any || ran || goalMotion_ != nullptr) return false;
    ran = true;  // once after clear(), even if interrupted
    for (const auto& phase : phases_) {
        if (phase->when() != when) continue;
        budget.beginSlot(slotsLeft > 0 ? slotsLeft-- : 1);  // each phase in its share (planners/mabrrt/PhaseBudget.h)
        const bool solved = phase->run(ctx.withBudget(budget));
        budget.endSlot();
        if (solved) return true;
    }
    return false;
}

}  // namespace unbolt::planners
