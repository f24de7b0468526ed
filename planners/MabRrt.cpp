#include "planners/MabRrt.h"

#include <algorithm>
#include <limits>
#include <string>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Exception.h>

namespace unbolt::planners {

namespace ob = ompl::base;
namespace og = ompl::geometric;

MabRrt::MabRrt(const ob::SpaceInformationPtr& si)
    : ob::Planner(si, "MabRrt"), view_(si->getStateSpace().get()), bandit_(kArms, SlidingWindowUcb::kDefaultWindow) {
    specs_.approximateSolutions = false;
    specs_.directed = true;

    declareParam<double>("fibo_jitter", this, &MabRrt::setFiboJitter, &MabRrt::getFiboJitter, "0.:0.01:3.15");
    declareParam<double>("r0_fraction", this, &MabRrt::setR0Fraction, &MabRrt::getR0Fraction, "0.:0.01:10.");
    declareParam<double>("rmin_fraction", this, &MabRrt::setRminFraction, &MabRrt::getRminFraction);
    declareParam<double>("rmax_fraction", this, &MabRrt::setRmaxFraction, &MabRrt::getRmaxFraction, "0.:0.1:100.");
    declareParam<unsigned int>("batch_size", this, &MabRrt::setBatchSize, &MabRrt::getBatchSize, "1:1:4096");
    declareParam<double>("growth", this, &MabRrt::setGrowth, &MabRrt::getGrowth, "1.:0.01:10.");
    declareParam<double>("shrink", this, &MabRrt::setShrink, &MabRrt::getShrink, "1.:0.01:10.");
    declareParam<unsigned int>("max_steps", this, &MabRrt::setMaxSteps, &MabRrt::getMaxSteps, "1:1:1000");
    declareParam<double>("alpha_min", this, &MabRrt::setAlphaMin, &MabRrt::getAlphaMin, "0.:0.01:1.");
    declareParam<double>("alpha_max", this, &MabRrt::setAlphaMax, &MabRrt::getAlphaMax, "0.:0.01:1.");
    declareParam<unsigned int>("window", this, &MabRrt::setWindow, &MabRrt::getWindow, "1:1:100000");
    declareParam<double>("beta", this, &MabRrt::setBeta, &MabRrt::getBeta, "0.:0.1:10.");
    declareParam<double>("reward_uniform", this, &MabRrt::setRewardUniform, &MabRrt::getRewardUniform);
    declareParam<double>("reward_pca", this, &MabRrt::setRewardPca, &MabRrt::getRewardPca);
    declareParam<double>("delta", this, &MabRrt::setDelta, &MabRrt::getDelta, "0.:0.1:10.");
    declareParam<double>("range", this, &MabRrt::setRange, &MabRrt::getRange, "0.:1.:10000.");
    declareParam<double>("goal_bias", this, &MabRrt::setGoalBias, &MabRrt::getGoalBias, "0.:.05:1.");
    declareParam<double>("scene_scale", this, &MabRrt::setSceneScale, &MabRrt::getSceneScale);
    declareParam<double>("cylinder_radius_quantile", this, &MabRrt::setCylinderRadiusQuantile,
                         &MabRrt::getCylinderRadiusQuantile, "0.:0.05:1.");
    declareParam<double>("cylinder_radius_floor", this, &MabRrt::setCylinderRadiusFloor,
                         &MabRrt::getCylinderRadiusFloor, "0.:0.01:1.");
    declareParam<unsigned int>("burn_in_min_samples", this, &MabRrt::setBurnInMinSamples,
                               &MabRrt::getBurnInMinSamples, "0:1:4096");
    declareParam<double>("pca_isotropy_ratio", this, &MabRrt::setPcaIsotropyRatio, &MabRrt::getPcaIsotropyRatio,
                         "1.:0.1:10.");
    declareParam<bool>("trace", this, &MabRrt::setTrace, &MabRrt::getTrace, "0,1");

    addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_); });
    addPlannerProgressProperty("motion checks INTEGER", [this] { return std::to_string(motionChecks_); });
    addPlannerProgressProperty("r star REAL", [this] { return ompl::toString(rStar_); });
}

MabRrt::~MabRrt() { freeMemory(); }

void MabRrt::freeMemory() {
    for (Motion* m : motions_) {
        if (m->state != nullptr) si_->freeState(m->state);
        delete m;
    }
    motions_.clear();
    root_ = nullptr;
    goalMotion_ = nullptr;
}

void MabRrt::clear() {
    Planner::clear();
    sampler_.reset();
    freeMemory();
    if (nn_) nn_->clear();
    pca_.reset();
    bandit_.reset();
    scaleResult_ = ScaleSearchResult{};
    trace_.clear();
    startTranslation_.resize(0);
    rStar_ = 0.0;
    initialised_ = false;
    iterations_ = 0;
    motionChecks_ = 0;
    armPulls_.fill(0);
    armValid_.fill(0);
}

void MabRrt::setup() {
    Planner::setup();
    ompl::tools::SelfConfig sc(si_, getName());
    sc.configurePlannerRange(range_);
    if (!nn_) nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion*>(this));
    nn_->setDistanceFunction([this](const Motion* a, const Motion* b) { return si_->distance(a->state, b->state); });
    view_ = TranslationView(si_->getStateSpace().get());
    if (!view_.supported())
        OMPL_WARN("%s: state space '%s' has no R^N translation subspace; only the uniform arm is used (plain RRT)",
                  getName().c_str(), si_->getStateSpace()->getName().c_str());
    if (!(goalBias_ >= 0.0 && goalBias_ <= 1.0)) throw ompl::Exception(getName() + ": goal_bias must be in [0, 1]");
    if (!(delta_ >= 0.0)) throw ompl::Exception(getName() + ": delta must be >= 0");
}

Eigen::VectorXd MabRrt::axis() const { return pca_ ? pca_->axis() : Eigen::VectorXd(); }

MabRrt::Motion* MabRrt::addMotion(const ob::State* state, Motion* parent, int tag) {
    auto* m = new Motion;
    m->state = si_->allocState();
    si_->copyState(m->state, state);
    m->parent = parent;
    m->tag = tag;
    nn_->add(m);
    motions_.push_back(m);
    return m;
}

bool MabRrt::checkGoal(Motion* motion) {
    double distance = 0.0;
    if (!pdef_->getGoal()->isSatisfied(motion->state, &distance)) return false;
    if (goalMotion_ == nullptr) goalMotion_ = motion;
    return true;
}

bool MabRrt::initialise(const ob::PlannerTerminationCondition& ptc) {
    double scale = sceneScale_ > 0.0 ? sceneScale_ : view_.largestExtent();
    if (!(scale > 0.0) || !std::isfinite(scale)) scale = si_->getMaximumExtent();
    sceneScaleUsed_ = scale;
    rmin_ = rminFraction_ * scale;
    rmax_ = rmaxFraction_ * scale;

    ScaleSearchParams p;
    p.r0 = r0Fraction_ * scale;
    p.rmin = rmin_;
    p.rmax = rmax_;
    p.batchSize = batchSize_;
    p.growth = growth_;
    p.shrink = shrink_;
    p.maxSteps = maxSteps_;
    p.alphaMin = alphaMin_;
    p.alphaMax = alphaMax_;
    p.fiboJitter = fiboJitter_;
    p.minValidSamples = burnInMinSamples_;
    ScaleSearch search(si_, p);
    ScaleSearchResult result = search.run(root_->state, &ptc);
    motionChecks_ += result.motionChecks;
    if (result.interrupted) return false;  // discarded; the next solve() searches again

    scaleResult_ = std::move(result);
    rStar_ = scaleResult_.radius;
    startTranslation_ = view_.get(root_->state);
    pca_ = std::make_unique<PcaCylinderSampler>(view_.dimension());
    pca_->setRadiusQuantile(radiusQuantile_);
    pca_->setIsotropyRatio(isotropyRatio_);
    pca_->setRadiusFloor(radiusFloor_ * rStar_);  // floor relative to the scale-search r*
    ob::State* tmp = si_->allocState();
    for (const auto& point : scaleResult_.validPoints) {
        si_->copyState(tmp, root_->state);
        view_.set(tmp, point);
        Motion* m = addMotion(tmp, root_, kTagBurnIn);  // Alg. 3 line 2: children of the start
        pca_->addSample(point - startTranslation_);
        checkGoal(m);
    }
    si_->freeState(tmp);
    pca_->recompute();
    bandit_.configure(kArms, window_, beta_);
    initialised_ = true;
    OMPL_DEBUG("%s: scale search r* = %g (L = %g, %s, %zu valid samples, %zu steps)", getName().c_str(), rStar_, scale,
               scaleResult_.converged ? "converged" : "not converged", scaleResult_.validPoints.size(),
               scaleResult_.history.size());
    return true;
}

ob::PlannerStatus MabRrt::solve(const ob::PlannerTerminationCondition& ptc) {
    checkValidity();
    ob::Goal* goal = pdef_->getGoal().get();
    auto* goalSampler = dynamic_cast<ob::GoalSampleableRegion*>(goal);

    while (const ob::State* st = pis_.nextStart()) {
        Motion* m = addMotion(st, nullptr, kTagStart);
        if (root_ == nullptr) root_ = m;
        checkGoal(m);
    }
    if (root_ == nullptr) {
        OMPL_ERROR("%s: there are no valid initial states!", getName().c_str());
        return ob::PlannerStatus::INVALID_START;
    }
    if (!sampler_) sampler_ = si_->allocStateSampler();

    const bool useArms = view_.supported();
    if (useArms && !initialised_ && goalMotion_ == nullptr && !initialise(ptc)) {
        OMPL_INFORM("%s: stopped during the scale search", getName().c_str());
        return ob::PlannerStatus::TIMEOUT;
    }
    OMPL_INFORM("%s: starting planning with %zu states already in the tree", getName().c_str(), motions_.size());

    auto* rmotion = new Motion;
    rmotion->state = si_->allocState();
    ob::State* rstate = rmotion->state;
    ob::State* xstate = si_->allocState();
    const double scale = sceneScaleUsed_ > 0.0 ? sceneScaleUsed_ : 1.0;

    while (goalMotion_ == nullptr && !ptc()) {
        ++iterations_;
        MabRrtTraceRow row;
        if (traceEnabled_ && useArms) row.scores = bandit_.scores();
        const int arm = useArms ? static_cast<int>(bandit_.select()) : kUniform;
        double rSample = 0.0;

        // Sample(s, h_ext)
        if (arm == kUniform) {
            if (goalSampler != nullptr && goalBias_ > 0.0 && rng_.uniform01() < goalBias_ && goalSampler->canSample())
                goalSampler->sampleGoal(rstate);
            else
                sampler_->sampleUniform(rstate);
        } else {
            const double hExt = delta_ * rStar_;
            const Eigen::VectorXd offset = pca_->sample(arm == kPcPositive ? 1 : -1, rStar_, rStar_ + hExt, &rSample);
            si_->copyState(rstate, root_->state);  // translation only; rotation etc. of the start
            view_.set(rstate, startTranslation_ + offset);
        }

        // Nearest, Steer
        Motion* near = nn_->nearest(rmotion);
        ob::State* dstate = rstate;
        const double d = si_->distance(near->state, rstate);
        if (d > range_) {
            si_->getStateSpace()->interpolate(near->state, rstate, range_ / d, xstate);
            dstate = xstate;
        }

        // CollisionFree
        bool valid = false;
        if (d > 0.0 && si_->satisfiesBounds(dstate)) {
            ++motionChecks_;
            valid = si_->checkMotion(near->state, dstate);
        }

        double reward = 0.0;
        if (valid) {
            Motion* m = addMotion(dstate, near, arm);
            if (useArms) {
                const Eigen::VectorXd offset = view_.get(m->state) - startTranslation_;
                const double dist = offset.norm();
                if (arm == kUniform) {
                    reward = rewardUniform_ * dist / scale;
                } else {
                    reward = rewardPca_ / (std::max(dist, rmin_) / scale);
                    pca_->addSample(offset);
                    pca_->recompute();  // sign kept consistent inside
                    rStar_ = std::min(std::max(rStar_, rSample), rmax_);
                }
            }
            checkGoal(m);
        }
        if (useArms) {
            bandit_.update(static_cast<std::size_t>(arm), reward);
            ++armPulls_[static_cast<std::size_t>(arm)];
            if (valid) ++armValid_[static_cast<std::size_t>(arm)];
        }
        if (traceEnabled_) {
            row.iteration = iterations_;
            row.arm = arm;
            row.valid = valid;
            row.reward = reward;
            row.rStar = rStar_;
            if (pca_) row.axis.assign(pca_->axis().data(), pca_->axis().data() + pca_->axis().size());
            trace_.add(std::move(row));
        }
    }

    si_->freeState(xstate);
    si_->freeState(rmotion->state);
    delete rmotion;

    OMPL_INFORM("%s: created %zu states in %zu iterations", getName().c_str(), motions_.size(), iterations_);
    if (goalMotion_ == nullptr) return ob::PlannerStatus::TIMEOUT;

    std::vector<const Motion*> chain;
    for (const Motion* m = goalMotion_; m != nullptr; m = m->parent) chain.push_back(m);
    auto path = std::make_shared<og::PathGeometric>(si_);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) path->append((*it)->state);
    pdef_->addSolutionPath(path, false, 0.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
}

void MabRrt::getPlannerData(ob::PlannerData& data) const {
    Planner::getPlannerData(data);
    if (goalMotion_ != nullptr) data.addGoalVertex(ob::PlannerDataVertex(goalMotion_->state, goalMotion_->tag));
    for (const Motion* m : motions_) {
        if (m->parent == nullptr)
            data.addStartVertex(ob::PlannerDataVertex(m->state, m->tag));
        else
            data.addEdge(ob::PlannerDataVertex(m->parent->state, m->parent->tag), ob::PlannerDataVertex(m->state, m->tag));
    }
}

}  // namespace unbolt::planners
