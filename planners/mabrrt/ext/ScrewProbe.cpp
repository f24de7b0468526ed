// The screw probe (ScrewWalks.h): after Alg. 1 in SE(3), the rotation part of the screw axis as a turn from the
// start that slides along its limits (the principal axis rests on a few dozen samples), probes on from where it
// stopped (turn, then pull), then the screw walks (a helix: turn and rise together, a nut).
#include "planners/mabrrt/ext/ScrewWalks.h"

namespace unbolt::planners::mabrrt {

bool ScrewProbePhase::run(const Context& ctx) {
    Core& core = probes_->core();
    if (!core.rotationInUse()) return core.tree.solved();
    const Eigen::VectorXd& axis = core.pca->axis();
    const Eigen::Vector3d w = axis.tail(3);
    if (!(w.norm() >= core.p.screwProbeMinShare)) {
        walks_->walk(ctx);
        return core.tree.solved();
    }
    DisplacementView turnView(core.si->getStateSpace().get(), DisplacementView::Mode::Rotation);
    turnView.setReference(core.tree.root()->state);
    for (const double sgn : {1.0, -1.0}) {
        if (ctx.stop() || core.tree.solved()) return core.tree.solved();  // (solved: no walks either)
        double angle = 0.0;
        ++ctx.stats().turnProbes;
        Motion* end = probes_->slideProbe(ctx.withView(turnView), core.tree.root(), sgn * Eigen::VectorXd(w.normalized()),
                                          kTagAxisProbe, core.p.probeSlides, core.probeBackoff() / core.turnRadius(),
                                          0.0, &angle);
        OMPL_DEBUG("%s: screw probe %c: turned %g deg", core.name.c_str(), sgn > 0 ? '+' : '-', angle * kDegrees);
        if (angle >= core.p.turnProbeMin && !core.tree.solved())
            probes_->probeFrom(ctx, end, core.p.connectEndProbes, Probes::kEndProbeDepth);
    }
    walks_->walk(ctx);
    return core.tree.solved();
}

}  // namespace unbolt::planners::mabrrt
