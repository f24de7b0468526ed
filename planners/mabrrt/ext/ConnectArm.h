#pragma once
// The connect arms (connect_arms; arms 3 and 4 of MabRrt's bandit; ConnectArm.cpp).
//
// Invariant: a pull is one straight probe (sliding along contacts with connect_slides, translation only) along
// +axis / -axis from the arm's head, kept up to the validator's last valid state when blocked (RRT-Connect's
// CONNECT on the escape axis); its end joins the tree as a child of the head. An arm blocked at once (shorter
// than connect_min_progress x r*) is not pulled until the axis rests on twice the samples, or re-anchors where
// its head had moved (reanchor); both arms restart at the anchor whenever it moves.
#include <cstddef>
#include <memory>

#include "planners/mabrrt/Arm.h"
#include "planners/mabrrt/Core.h"
#include "planners/mabrrt/ext/Probes.h"
#include "planners/mabrrt/ext/Reanchoring.h"

namespace unbolt::planners::mabrrt {

class ConnectArm : public Arm {
public:
    /// `direction` +1 / -1: along +axis / -axis. `reanchoring` null: no re-anchoring.
    ConnectArm(std::shared_ptr<Probes> probes, std::shared_ptr<Reanchoring> reanchoring, int direction);
    const char* name() const override { return direction_ > 0 ? "connect +axis" : "connect -axis"; }
    bool pullFirst() const override { return p_.connectFirst; }
    void clear() override;
    /// A dead probe would repeat the same blocked motion; it comes back (at the anchor) once the axis rests on
    /// twice the data.
    bool available() override;
    double pull(const Context& ctx, ompl::base::State* target, ompl::base::State* reached, bool* valid) override;
    /// Probes start at `node` again (the anchor moved there).
    void restartAt(Motion* node);

private:
    std::shared_ptr<Probes> probes_;
    std::shared_ptr<Reanchoring> reanchoring_;
    Core& core_;
    const ConnectParams& p_;
    int direction_;
    Motion* head_{nullptr};  // where the next probe starts
    bool dead_{false};       // blocked: no probe until re-anchored or the axis is re-estimated
    std::size_t deadAt_{0};  // PCA sample count when the arm died
};

}  // namespace unbolt::planners::mabrrt
