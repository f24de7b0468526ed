#pragma once
// Screw walks and the screw probe (SE(3); an extension of MabRrt; ScrewWalks.cpp, ScrewProbe.cpp).
//
// Invariant: a walk's every step (a turn of at most screw_walk_step about its axis with the axial offset found
// free) is a motion checked from the step before; a walk stops at screw_walk_max_turn, at a full turn without
// rise, where no offset is free, or at the termination condition. A free step costs one motion check.
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "planners/mabrrt/Context.h"
#include "planners/mabrrt/Core.h"
#include "planners/mabrrt/Phase.h"
#include "planners/mabrrt/ext/Probes.h"

namespace unbolt::planners::mabrrt {

class ScrewWalks {
public:
    explicit ScrewWalks(std::shared_ptr<Probes> probes);
    /// Helices from the start about the candidate axes (screw_walk), interleaved; probes on from the end of the
    /// longest ones if none reached the goal. `axes` empty: the probe frame's and the screw axis's turn, offsets
    /// spaced by screw_walk_resolution x r*; else those axes, offsets spaced by `spacing`.
    void walk(const Context& ctx, const std::vector<Eigen::Vector3d>& axes = {}, double spacing = 0.0);

private:
    class Walker;  // one walk() call's walks
    std::shared_ptr<Probes> probes_;
    Core& core_;
    const ScrewParams& p_;
};

/// After Alg. 1 in SE(3): turns from the start about the rotation part of the screw axis (sliding), probes on
/// from each end, then the screw walks.
class ScrewProbePhase : public Phase {
public:
    ScrewProbePhase(std::shared_ptr<Probes> probes, std::shared_ptr<ScrewWalks> walks)
        : probes_(std::move(probes)), walks_(std::move(walks)) {}
    const char* name() const override { return "screw probe and walks"; }
    When when() const override { return When::AfterScaleSearch; }
    bool run(const Context& ctx) override;

private:
    std::shared_ptr<Probes> probes_;
    std::shared_ptr<ScrewWalks> walks_;
};

}  // namespace unbolt::planners::mabrrt
