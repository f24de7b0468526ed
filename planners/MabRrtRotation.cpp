// MabRrt in SE(3): the angular and joint scale searches after Alg. 1 (rotation).
#include "planners/MabRrt.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace unbolt::planners {

namespace ob = ompl::base;

bool MabRrt::searchRotation(const Context& ctx) {
    // The angular radius: Alg. 1 on rotation-only motions (rotation vectors about the start), same band.
    DisplacementView turns(si_->getStateSpace().get(), DisplacementView::Mode::Rotation);
    turns.setReference(core_.tree.root()->state);
    ScaleSearchParams ap = p_.search();
    ap.r0 = p_.angularR0;
    ap.rmin = p_.angularRmin;
    ap.rmax = p_.angularRmax;
    ap.minValidSamples = 0;
    ScaleSearch angular(si_, ap, turns);
    const ompl::base::PlannerTerminationCondition angularStop = ctx.searchStop();
    ScaleSearchResult a = angular.run(core_.tree.root()->state, &angularStop);
    counters_.motionChecks += a.motionChecks;
    counters_.stats.scaleSearchChecks += a.motionChecks;
    if (a.interrupted && ctx.runStopped()) return false;  // (cut by its share: kept)
    core_.angularResult = std::move(a);
    // rho: r* of translation over w* of rotation, so a displacement of norm r* is on the band either way.
    core_.view.setRotationScale(core_.scaleResult.radius / core_.angularResult.radius);
    // Alg. 1 once more on joint displacements (translation, rho x rotation vector), from r*: the radius where
    // about half of them are valid again; its valid samples are what the screw axis is fitted to.
    ScaleSearchParams jp = p_.search();
    jp.r0 = core_.scaleResult.radius;
    jp.rmin = core_.rmin;
    jp.rmax = core_.rmax;
    jp.minValidSamples = std::max<unsigned int>(p_.burnInMinSamples, 2 * core_.view.dimension());
    core_.search = std::make_unique<ScaleSearch>(si_, jp, core_.view);
    const ompl::base::PlannerTerminationCondition jointStop = ctx.searchStop();
    ScaleSearchResult joint = core_.search->run(core_.tree.root()->state, &jointStop);
    counters_.motionChecks += joint.motionChecks;
    counters_.stats.scaleSearchChecks += joint.motionChecks;
    if (joint.interrupted && ctx.runStopped()) return false;
    core_.jointRadius = joint.radius;
    core_.jointPoints = std::move(joint.validPoints);
    OMPL_DEBUG("%s: angular search w* = %g deg (%s), rho = %g per deg, joint r* %g, %zu joint samples valid",
               getName().c_str(), core_.angularResult.radius * mabrrt::kDegrees, core_.angularResult.converged ? "converged" : "not converged",
               core_.view.rotationScale() / mabrrt::kDegrees, core_.jointRadius, core_.jointPoints.size());
    return true;
}

}  // namespace unbolt::planners
