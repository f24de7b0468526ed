#include "baselines/PhysicsPlanner.h"

namespace unbolt::baselines {

PhysicsPlanner::PhysicsPlanner(const ompl::base::SpaceInformationPtr& si, const std::string& name,
                               const ExtractionProblem& problem)
    : ompl::base::Planner(si, name), problem_(problem) {
    declareParam<double>("push_fraction", this, &PhysicsPlanner::setPushFraction, &PhysicsPlanner::getPushFraction);
    declareParam<int>("frame_skip", this, &PhysicsPlanner::setFrameSkip, &PhysicsPlanner::getFrameSkip, "1:1:1000");
    declareParam<double>("dt", this, &PhysicsPlanner::setDt, &PhysicsPlanner::getDt);
    declareParam<double>("blowup_speed", this, &PhysicsPlanner::setBlowupSpeed, &PhysicsPlanner::getBlowupSpeed);
}

void PhysicsPlanner::setPushFraction(double v) {
    simOptions_.pushFraction = v;
    world_.reset();
}
void PhysicsPlanner::setFrameSkip(int v) {
    simOptions_.frameSkip = v;
    world_.reset();
}
void PhysicsPlanner::setDt(double v) {
    simOptions_.dt = v;
    world_.reset();
}
void PhysicsPlanner::setBlowupSpeed(double v) {
    simOptions_.blowupSpeed = v;
    world_.reset();
}

}  // namespace unbolt::baselines
