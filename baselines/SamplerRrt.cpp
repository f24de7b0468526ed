#include "baselines/SamplerRrt.h"

#include <limits>
#include <vector>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/samplers/BridgeTestValidStateSampler.h>
#include <ompl/base/samplers/GaussianValidStateSampler.h>
#include <ompl/base/samplers/ObstacleBasedValidStateSampler.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/MagicConstants.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Exception.h>

namespace unbolt::baselines {

namespace ob = ompl::base;
namespace og = ompl::geometric;

const char* toString(ValidSamplerKind kind) {
    switch (kind) {
        case ValidSamplerKind::Bridge:
            return "bridge";
        case ValidSamplerKind::Gaussian:
            return "gaussian";
        case ValidSamplerKind::ObstacleBased:
            return "obstacle-based";
    }
    return "unknown";
}

ob::ValidStateSamplerPtr allocValidSampler(const ob::SpaceInformation* si, ValidSamplerKind kind) {
    switch (kind) {
        case ValidSamplerKind::Bridge:
            return std::make_shared<ob::BridgeTestValidStateSampler>(si);
        case ValidSamplerKind::Gaussian:
            return std::make_shared<ob::GaussianValidStateSampler>(si);
        case ValidSamplerKind::ObstacleBased:
            return std::make_shared<ob::ObstacleBasedValidStateSampler>(si);
    }
    throw ompl::Exception("allocValidSampler: unknown sampler kind");
}

namespace {
std::string plannerName(ValidSamplerKind kind) {
    switch (kind) {
        case ValidSamplerKind::Bridge:
            return "RRTBridge";
        case ValidSamplerKind::Gaussian:
            return "RRTGaussian";
        case ValidSamplerKind::ObstacleBased:
            return "RRTObstacleBased";
    }
    return "RRTSampler";
}
}  // namespace

SamplerRrt::SamplerRrt(const ob::SpaceInformationPtr& si, ValidSamplerKind kind)
    : ob::Planner(si, plannerName(kind)), kind_(kind) {
    specs_.approximateSolutions = true;
    specs_.directed = true;
    // OMPL's defaults, resolved now so that benchmark logs record the values actually used.
    stddev_ = si->getMaximumExtent() * ompl::magic::STD_DEV_AS_SPACE_EXTENT_FRACTION;
    attempts_ = ompl::magic::MAX_VALID_SAMPLE_ATTEMPTS;

    declareParam<double>("range", this, &SamplerRrt::setRange, &SamplerRrt::getRange, "0.:1.:10000.");
    declareParam<double>("goal_bias", this, &SamplerRrt::setGoalBias, &SamplerRrt::getGoalBias, "0.:.05:1.");
    declareParam<unsigned int>("nr_attempts", this, &SamplerRrt::setNrAttempts, &SamplerRrt::getNrAttempts,
                               "1:1:100000");
    if (kind_ != ValidSamplerKind::ObstacleBased)
        declareParam<double>("stddev", this, &SamplerRrt::setStdDev, &SamplerRrt::getStdDev);

    addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_); });
    addPlannerProgressProperty("sampler failures INTEGER", [this] { return std::to_string(samplerFailures_); });
}

SamplerRrt::~SamplerRrt() { freeMemory(); }

void SamplerRrt::setStdDev(double v) {
    stddev_ = v;
    configureSampler();
}

void SamplerRrt::setNrAttempts(unsigned int v) {
    attempts_ = v;
    configureSampler();
}

void SamplerRrt::configureSampler() {
    if (!sampler_) return;
    sampler_->setNrAttempts(attempts_);
    if (auto* b = dynamic_cast<ob::BridgeTestValidStateSampler*>(sampler_.get())) b->setStdDev(stddev_);
    if (auto* g = dynamic_cast<ob::GaussianValidStateSampler*>(sampler_.get())) g->setStdDev(stddev_);
}

void SamplerRrt::freeMemory() {
    if (!nn_) return;
    std::vector<Motion*> motions;
    nn_->list(motions);
    for (Motion* m : motions) {
        if (m->state != nullptr) si_->freeState(m->state);
        delete m;
    }
}

void SamplerRrt::clear() {
    Planner::clear();
    sampler_.reset();
    freeMemory();
    if (nn_) nn_->clear();
    lastGoalMotion_ = nullptr;
    iterations_ = 0;
    samplerCalls_ = 0;
    samplerFailures_ = 0;
}

void SamplerRrt::setup() {
    Planner::setup();
    ompl::tools::SelfConfig sc(si_, getName());
    sc.configurePlannerRange(range_);
    if (!nn_) nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion*>(this));
    nn_->setDistanceFunction([this](const Motion* a, const Motion* b) { return si_->distance(a->state, b->state); });
    if (!(goalBias_ >= 0.0 && goalBias_ <= 1.0)) throw ompl::Exception(getName() + ": goal_bias must be in [0, 1]");
    if (!(stddev_ > 0.0)) throw ompl::Exception(getName() + ": stddev must be > 0");
}

ob::PlannerStatus SamplerRrt::solve(const ob::PlannerTerminationCondition& ptc) {
    checkValidity();
    ob::Goal* goal = pdef_->getGoal().get();
    auto* goalSampler = dynamic_cast<ob::GoalSampleableRegion*>(goal);

    while (const ob::State* st = pis_.nextStart()) {
        auto* motion = new Motion;
        motion->state = si_->allocState();
        si_->copyState(motion->state, st);
        nn_->add(motion);
    }
    if (nn_->size() == 0) {
        OMPL_ERROR("%s: there are no valid initial states!", getName().c_str());
        return ob::PlannerStatus::INVALID_START;
    }
    if (!sampler_) {
        sampler_ = allocValidSampler(si_.get(), kind_);
        configureSampler();
    }
    OMPL_INFORM("%s: starting planning with %u states already in the tree (%s sampler)", getName().c_str(),
                nn_->size(), toString(kind_));

    Motion* solution = nullptr;
    Motion* approxsol = nullptr;
    double approxdif = std::numeric_limits<double>::infinity();
    auto* rmotion = new Motion;
    rmotion->state = si_->allocState();
    ob::State* rstate = rmotion->state;
    ob::State* xstate = si_->allocState();

    while (!ptc()) {
        ++iterations_;
        if (goalSampler != nullptr && rng_.uniform01() < goalBias_ && goalSampler->canSample()) {
            goalSampler->sampleGoal(rstate);
        } else {
            ++samplerCalls_;
            if (!sampler_->sample(rstate)) {  // the sampler gave up: skip this iteration
                ++samplerFailures_;
                continue;
            }
        }

        Motion* nmotion = nn_->nearest(rmotion);
        ob::State* dstate = rstate;
        const double d = si_->distance(nmotion->state, rstate);
        if (d > range_) {
            si_->getStateSpace()->interpolate(nmotion->state, rstate, range_ / d, xstate);
            dstate = xstate;
        }

        if (si_->checkMotion(nmotion->state, dstate)) {
            auto* motion = new Motion;
            motion->state = si_->allocState();
            si_->copyState(motion->state, dstate);
            motion->parent = nmotion;
            nn_->add(motion);

            double dist = 0.0;
            if (goal->isSatisfied(motion->state, &dist)) {
                approxdif = dist;
                solution = motion;
                break;
            }
            if (dist < approxdif) {
                approxdif = dist;
                approxsol = motion;
            }
        }
    }

    bool solved = false;
    bool approximate = false;
    if (solution == nullptr) {
        solution = approxsol;
        approximate = true;
    }
    if (solution != nullptr) {
        lastGoalMotion_ = solution;
        std::vector<Motion*> chain;
        for (Motion* m = solution; m != nullptr; m = m->parent) chain.push_back(m);
        auto path = std::make_shared<og::PathGeometric>(si_);
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) path->append((*it)->state);
        pdef_->addSolutionPath(path, approximate, approxdif, getName());
        solved = true;
    }

    si_->freeState(xstate);
    si_->freeState(rmotion->state);
    delete rmotion;
    OMPL_INFORM("%s: created %u states in %zu iterations (%zu of %zu sampler calls failed)", getName().c_str(),
                nn_->size(), iterations_, samplerFailures_, samplerCalls_);
    return {solved, approximate};
}

void SamplerRrt::getPlannerData(ob::PlannerData& data) const {
    Planner::getPlannerData(data);
    std::vector<Motion*> motions;
    if (nn_) nn_->list(motions);
    if (lastGoalMotion_ != nullptr) data.addGoalVertex(ob::PlannerDataVertex(lastGoalMotion_->state));
    for (const Motion* m : motions) {
        if (m->parent == nullptr)
            data.addStartVertex(ob::PlannerDataVertex(m->state));
        else
            data.addEdge(ob::PlannerDataVertex(m->parent->state), ob::PlannerDataVertex(m->state));
    }
}

}  // namespace unbolt::baselines
