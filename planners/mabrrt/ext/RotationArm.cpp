#include "planners/mabrrt/ext/RotationArm.h"

#include <algorithm>
#include <cmath>

namespace unbolt::planners::mabrrt {

double RotationArm::pull(const Context& ctx, ompl::base::State* sample, ompl::base::State*, bool* valid) {
    *valid = false;
    ompl::RNG& rng = core_.rng;
    const auto& motions = core_.tree.motions();
    Motion* from = motions[rng.uniformInt(0, static_cast<int>(motions.size()) - 1)];
    DisplacementView turns(core_.si->getStateSpace().get(), DisplacementView::Mode::Rotation);
    turns.setReference(from->state);
    Eigen::VectorXd v(3);
    for (int i = 0; i < 3; ++i) v[i] = rng.gaussian01();
    v *= core_.angularResult.radius * std::cbrt(rng.uniform01()) / std::max(v.norm(), 1e-12);
    core_.si->copyState(sample, from->state);
    turns.set(sample, v);
    if (!core_.si->satisfiesBounds(sample) || !ctx.checkMotion(from->state, sample)) return 0.0;
    *valid = true;
    Motion* m = core_.tree.add(sample, from, kTagRotate);
    const Eigen::VectorXd offset = core_.view.get(m->state) - core_.anchorTranslation;
    core_.pca->addSample(offset);  // the screw axis learns from turns that worked
    core_.pca->recompute();
    core_.tree.checkGoal(m);
    return core_.p.rewardPca / (std::max(offset.norm(), core_.rmin) / core_.sceneScaleUsed);
}

}  // namespace unbolt::planners::mabrrt
