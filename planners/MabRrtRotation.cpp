// MabRrt in SE(3): the angular and joint scale searches (rotation), the rotation arm, the screw probe.
#include "planners/MabRrt.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace unbolt::planners {

namespace ob = ompl::base;

bool MabRrt::searchRotation(const Context& ctx) {
    // The angular radius: Alg. 1 on rotation-only motions (rotation vectors about the start), same band.
    DisplacementView turns(si_->getStateSpace().get(), DisplacementView::Mode::Rotation);
    turns.setReference(root_->state);
    ScaleSearchParams ap = p_.search();
    ap.r0 = p_.angularR0;
    ap.rmin = p_.angularRmin;
    ap.rmax = p_.angularRmax;
    ap.minValidSamples = 0;
    ScaleSearch angular(si_, ap, turns);
    const ompl::base::PlannerTerminationCondition angularStop = ctx.searchStop();
    ScaleSearchResult a = angular.run(root_->state, &angularStop);
    counters_.motionChecks += a.motionChecks;
    counters_.stats.scaleSearchChecks += a.motionChecks;
    if (a.interrupted && ctx.runStopped()) return false;  // (cut by its share: kept)
    core_.angularResult = std::move(a);
    // rho: r* of translation over w* of rotation, so a displacement of norm r* is on the band either way.
    view_.setRotationScale(core_.scaleResult.radius / core_.angularResult.radius);
    // Alg. 1 once more on joint displacements (translation, rho x rotation vector), from r*: the radius where
    // about half of them are valid again; its valid samples are what the screw axis is fitted to.
    ScaleSearchParams jp = p_.search();
    jp.r0 = core_.scaleResult.radius;
    jp.rmin = rmin_;
    jp.rmax = rmax_;
    jp.minValidSamples = std::max<unsigned int>(p_.burnInMinSamples, 2 * view_.dimension());
    core_.search = std::make_unique<ScaleSearch>(si_, jp, view_);
    const ompl::base::PlannerTerminationCondition jointStop = ctx.searchStop();
    ScaleSearchResult joint = core_.search->run(root_->state, &jointStop);
    counters_.motionChecks += joint.motionChecks;
    counters_.stats.scaleSearchChecks += joint.motionChecks;
    if (joint.interrupted && ctx.runStopped()) return false;
    core_.jointRadius = joint.radius;
    core_.jointPoints = std::move(joint.validPoints);
    OMPL_DEBUG("%s: angular search w* = %g rad (%s), rho = %g, joint r* %g, %zu joint samples valid",
               getName().c_str(), core_.angularResult.radius, core_.angularResult.converged ? "converged" : "not converged",
               view_.rotationScale(), core_.jointRadius, core_.jointPoints.size());
    return true;
}

/// Rotation arm (SE(3)): turns a random tree node by a rotation vector uniform in the ball of radius w*
/// (translation kept); a valid turn also teaches the screw axis.
class MabRrt::RotationArm : public mabrrt::Arm {
public:
    explicit RotationArm(MabRrt& planner) : m_(planner) {}
    const char* name() const override { return "rotation"; }
    double pull(const Context& ctx, ob::State* sample, ob::State*, bool* valid) override {
        *valid = false;
        ompl::RNG& rng = m_.rng_;
        Motion* from = m_.motions_[rng.uniformInt(0, static_cast<int>(m_.motions_.size()) - 1)];
        DisplacementView turns(m_.si_->getStateSpace().get(), DisplacementView::Mode::Rotation);
        turns.setReference(from->state);
        Eigen::VectorXd v(3);
        for (int i = 0; i < 3; ++i) v[i] = rng.gaussian01();
        v *= m_.core_.angularResult.radius * std::cbrt(rng.uniform01()) / std::max(v.norm(), 1e-12);
        m_.si_->copyState(sample, from->state);
        turns.set(sample, v);
        if (!m_.si_->satisfiesBounds(sample) || !ctx.checkMotion(from->state, sample)) return 0.0;
        *valid = true;
        Motion* m = m_.addMotion(sample, from, kTagRotate);
        const Eigen::VectorXd offset = m_.view_.get(m->state) - m_.core_.anchorTranslation;
        m_.core_.pca->addSample(offset);  // the screw axis learns from turns that worked
        m_.core_.pca->recompute();
        m_.checkGoal(m);
        return m_.p_.rewardPca / (std::max(offset.norm(), m_.rmin_) / m_.sceneScaleUsed_);
    }

private:
    MabRrt& m_;
};

std::unique_ptr<mabrrt::Arm> MabRrt::makeRotationArm() { return std::make_unique<RotationArm>(*this); }

void MabRrt::screwProbes(const Context& ctx) {
    // The rotation part of the screw axis, as a turn from the start that slides along its limits (the
    // principal axis rests on a few dozen samples), then probes on from where it stopped: turn, then pull.
    const Eigen::VectorXd& axis = core_.pca->axis();
    const Eigen::Vector3d w = axis.tail(3);
    if (!(w.norm() >= p_.screwProbeMinShare)) {
        screwWalks(ctx);
        return;
    }
    DisplacementView turnView(si_->getStateSpace().get(), DisplacementView::Mode::Rotation);
    turnView.setReference(root_->state);
    for (const double sgn : {1.0, -1.0}) {
        if (ctx.stop() || goalMotion_ != nullptr) return;  // (solved: no walks either)
        double angle = 0.0;
        ++counters_.stats.turnProbes;
        Motion* end = slideProbe(ctx.withView(turnView), root_, sgn * Eigen::VectorXd(w.normalized()), kTagAxisProbe,
                                 p_.probeSlides, probeBackoff() / turnRadius(), 0.0, &angle);
        OMPL_DEBUG("%s: screw probe %c: turned %g rad", getName().c_str(), sgn > 0 ? '+' : '-', angle);
        if (angle >= p_.turnProbeMin && goalMotion_ == nullptr) probeFrom(ctx, end, p_.connectEndProbes, kEndProbeDepth);
    }
    screwWalks(ctx);  // a helix: turn and rise together (a nut)
}

}  // namespace unbolt::planners
