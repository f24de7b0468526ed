// MabRrt's extensions as an explicit, ordered list (planners/mabrrt/Phase.h, Arm.h): which phases and arms
// setup() plugs into the paper's core, and in what order. Each extension is a class of its own in
// planners/mabrrt/ext/, working on the core (mabrrt::Core) it is given. mabrrt-paper's parameters switch every one
// off, so its list is empty: the core alone (Alg. 1-3).
#include "planners/MabRrt.h"

#include <memory>

#include "planners/mabrrt/ext/LocalScale.h"
#include "planners/mabrrt/ext/ConnectArm.h"
#include "planners/mabrrt/ext/Probes.h"
#include "planners/mabrrt/ext/Reanchoring.h"
#include "planners/mabrrt/ext/RotationArm.h"
#include "planners/mabrrt/ext/ScrewWalks.h"
#include "planners/mabrrt/ext/StartTurns.h"
#include "planners/mabrrt/ext/TurnScan.h"

namespace unbolt::planners {

using mabrrt::Phase;

void MabRrt::buildExtensions() {
    phases_.clear();
    arms_.clear();
    core_.anchorListeners.clear();
    using When = Phase::When;
    // The probe toolkit the phases and arms share, and what the turn scan tells the axis probes.
    auto turns = std::make_shared<mabrrt::StartTurns>();
    auto probes = std::make_shared<mabrrt::Probes>(core_, turns);
    auto walks = std::make_shared<mabrrt::ScrewWalks>(probes);
    if (p_.axisProbes && p_.probeFrame != MabRrtParams::kFramePca) {
        // Before Alg. 1, until one reaches the goal: the turn scan (SE(3), given directions), the axis probes
        // (with slides, turn probes, pivot slides), the rest of the scan about the tilts it left for later, then
        // the screw walks the scan found due (turn_scan_walks_last; off: the scan walks at once).
        using Part = mabrrt::TurnScanPhase::Part;
        auto scan = std::make_shared<mabrrt::TurnScan>(probes, walks, turns);
        phases_.push_back(std::make_unique<mabrrt::TurnScanPhase>(scan, Part::StartTurns));
        phases_.push_back(std::make_unique<mabrrt::AxisProbesPhase>(probes, When::BeforeScaleSearch));
        phases_.push_back(std::make_unique<mabrrt::TurnScanPhase>(scan, Part::Tilts));
        phases_.push_back(std::make_unique<mabrrt::TurnScanPhase>(scan, Part::Walks));
    }
    if (p_.axisProbes && p_.probeFrame == MabRrtParams::kFramePca)  // the principal axes need Alg. 1 first
        phases_.push_back(std::make_unique<mabrrt::AxisProbesPhase>(probes, When::AfterScaleSearch));
    if (p_.axisProbes)  // SE(3): the screw axis's turn from the start, then the screw walks
        phases_.push_back(std::make_unique<mabrrt::ScrewProbePhase>(probes, walks));
    if (p_.connectArms) {
        auto reanchoring = p_.reanchor ? std::make_shared<mabrrt::Reanchoring>(core_) : nullptr;
        arms_.push_back(std::make_unique<mabrrt::ConnectArm>(probes, reanchoring, 1));
        arms_.push_back(std::make_unique<mabrrt::ConnectArm>(probes, reanchoring, -1));
        if (core_.rotationPossible && p_.rotationArm) arms_.push_back(std::make_unique<mabrrt::RotationArm>(core_));
    }
    local_.reset();
    if (p_.localStall > 0 && core_.view.supported()) {  // planners/mabrrt/ext/LocalScale.h
        local_ = std::make_shared<mabrrt::LocalScale>(core_);
        arms_.push_back(std::make_unique<mabrrt::LocalAxisArm>(local_, 1));
        arms_.push_back(std::make_unique<mabrrt::LocalAxisArm>(local_, -1));
    }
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
    if (!any || ran || core_.tree.solved()) return false;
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
