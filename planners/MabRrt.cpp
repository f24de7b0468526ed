#include "planners/MabRrt.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <string>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Exception.h>

namespace unbolt::planners {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

MabRrt::MabRrt(const ob::SpaceInformationPtr& si, const MabRrtParams& params, const std::string& name)
    : ob::Planner(si, name), p_(params), core_(si, p_, counters_), bandit_(3, params.window) {
    specs_.approximateSolutions = false;
    specs_.directed = true;

    declareMabRrtParams(params_, p_);  // every row of planners/mabrrt/ParamTable.h

    addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(core_.iterations); });
    addPlannerProgressProperty("motion checks INTEGER", [this] { return std::to_string(counters_.motionChecks); });
    addPlannerProgressProperty("r star REAL", [this] { return ompl::toString(core_.rStar); });
    addPlannerProgressProperty("goal tests INTEGER", [this] { return std::to_string(counters_.stats.goalTests); });
    addPlannerProgressProperty("reanchors INTEGER", [this] { return std::to_string(counters_.stats.reanchors); });
    addPlannerProgressProperty("scale search time REAL", [this] { return ompl::toString(counters_.stats.scaleSearchSeconds); });
    addPlannerProgressProperty("motion check time REAL", [this] { return ompl::toString(counters_.stats.motionSeconds); });
    addPlannerProgressProperty("goal test time REAL", [this] { return ompl::toString(counters_.stats.goalSeconds); });
}

MabRrt::~MabRrt() = default;

void MabRrt::clear() {
    Planner::clear();
    sampler_.reset();
    core_.tree.clear();
    bandit_.reset();
    core_.resetSearch();
    for (const auto& phase : phases_) phase->clear();
    for (const auto& arm : arms_) arm->clear();
    counters_ = mabrrt::Counters{};
    budgetStats_ = mabrrt::PhaseBudgetStats{};
}

void MabRrt::setup() {
    Planner::setup();
    ompl::tools::SelfConfig sc(si_, getName());
    sc.configurePlannerRange(p_.range);
    core_.tree.setup(this);
    core_.name = getName();
    const ob::StateSpace* space = si_->getStateSpace().get();
    const bool turn = p_.rotation && DisplacementView::hasRotation(space) && TranslationView::isSupported(space);
    core_.view = DisplacementView(space, turn ? DisplacementView::Mode::Full : DisplacementView::Mode::Translation);
    core_.probeView = DisplacementView(space, DisplacementView::Mode::Translation);
    core_.rotationPossible = turn;
    if (!core_.view.supported())
        OMPL_WARN("%s: state space '%s' has no R^N translation subspace; only the uniform arm is used (plain RRT)",
                  getName().c_str(), si_->getStateSpace()->getName().c_str());
    try {
        validateMabRrtParams(p_);  // each value in its range, as the table says
    } catch (const std::invalid_argument& e) {
        throw ompl::Exception(getName() + ": " + e.what());
    }
    buildExtensions();  // the ordered list of phases and arms (MabRrtExtensions.cpp)
}

Eigen::VectorXd MabRrt::axis() const { return core_.pca ? core_.pca->axis() : Eigen::VectorXd(); }

bool MabRrt::initialise(const Context& ctx) {
    const auto t0 = Clock::now();
    const double scale = core_.sceneScaleOrExtent();
    core_.sceneScaleUsed = scale;
    core_.rmin = p_.rminFraction * scale;
    core_.rmax = p_.rmaxFraction * scale;

    ScaleSearchParams sp = p_.search();
    sp.r0 = p_.r0Fraction * scale;
    sp.rmin = core_.rmin;
    sp.rmax = core_.rmax;
    core_.search = std::make_unique<ScaleSearch>(si_, sp);
    const ompl::base::PlannerTerminationCondition stop = ctx.searchStop();
    ScaleSearchResult result = core_.search->run(core_.tree.root()->state, &stop);
    counters_.motionChecks += result.motionChecks;
    counters_.stats.scaleSearchChecks += result.motionChecks;
    if (result.interrupted && ctx.runStopped()) {  // discarded; the next solve() searches again (cut by its share of
                                                   // the phase budget: kept, as after max_steps)
        counters_.stats.scaleSearchSeconds += since(t0);
        return false;
    }

    core_.scaleResult = std::move(result);
    core_.rStar = core_.scaleResult.radius;
    std::vector<Eigen::VectorXd> burnIn = core_.scaleResult.validPoints;
    if (core_.rotationInUse()) {
        core_.view.setReference(core_.tree.root()->state);
        if (!searchRotation(ctx)) {
            counters_.stats.scaleSearchSeconds += since(t0);
            return false;
        }
        core_.rStar = core_.jointRadius;  // the cylinders' heights count in the joint displacement
        const auto n = static_cast<Eigen::Index>(core_.view.translationView().dimension());
        for (auto& point : burnIn) {  // translation samples: no turn
            Eigen::VectorXd full = Eigen::VectorXd::Zero(n + 3);
            full.head(n) = point;
            point = full;
        }
        burnIn.insert(burnIn.end(), core_.jointPoints.begin(), core_.jointPoints.end());
    }
    core_.startTranslation = core_.view.get(core_.tree.root()->state);
    core_.moveAnchor(core_.tree.root(), core_.startTranslation);  // the connect arms start there
    addBurnIn(burnIn, core_.rotationInUse() ? core_.scaleResult.validPoints.size() : 0);
    bandit_.configure(armCount_, p_.window, p_.beta);
    core_.initialised = true;
    counters_.stats.scaleSearchSeconds += since(t0);
    OMPL_DEBUG("%s: scale search r* = %g (L = %g, %s, %zu valid samples, %zu steps)", getName().c_str(), core_.rStar, scale,
               core_.scaleResult.converged ? "converged" : "not converged", core_.scaleResult.validPoints.size(),
               core_.scaleResult.history.size());
    return true;
}

void MabRrt::addBurnIn(const std::vector<Eigen::VectorXd>& burnIn, std::size_t translationOnly) {
    core_.pca = std::make_unique<PcaCylinderSampler>(core_.view.dimension());
    core_.pca->setRadiusQuantile(p_.radiusQuantile);
    core_.pca->setIsotropyRatio(p_.isotropyRatio);
    core_.pca->setRadiusFloor(p_.radiusFloor * core_.rStar);  // floor relative to the scale-search r*
    ob::State* tmp = si_->allocState();
    for (std::size_t i = 0; i < burnIn.size(); ++i) {
        si_->copyState(tmp, core_.tree.root()->state);
        core_.view.set(tmp, burnIn[i]);
        Motion* m = core_.tree.add(tmp, core_.tree.root(), kTagBurnIn);  // Alg. 3 line 2: children of the start
        if (i >= translationOnly) core_.pca->addSample(burnIn[i] - core_.startTranslation);  // SE(3): the joint samples
        core_.tree.checkGoal(m);
    }
    si_->freeState(tmp);
    core_.pca->recompute();
    {
        const Eigen::VectorXd& ax = core_.pca->axis();
        std::string text;
        for (Eigen::Index i = 0; i < ax.size(); ++i) text += " " + std::to_string(ax[i]);
        OMPL_DEBUG("%s: escape axis (%s ) from %zu samples", getName().c_str(), text.c_str(), core_.pca->sampleCount());
    }
}

void MabRrt::setProbeDirections(const std::vector<Eigen::VectorXd>& directions) {
    std::vector<Eigen::VectorXd> kept;
    for (const auto& d : directions)
        if (d.size() > 0 && d.norm() > 0.0 && d.allFinite() && (kept.empty() || d.size() == kept.front().size()))
            kept.push_back(d.normalized());
    Eigen::MatrixXd& given = core_.givenDirections;
    given.resize(kept.empty() ? 0 : kept.front().size(), static_cast<Eigen::Index>(kept.size()));
    for (std::size_t i = 0; i < kept.size(); ++i) given.col(static_cast<Eigen::Index>(i)) = kept[i];
    core_.probeFrame.resize(0, 0);
}

ob::PlannerStatus MabRrt::solve(const ob::PlannerTerminationCondition& ptc) {
    checkValidity();

    core_.tree.setGoal(pdef_->getGoal().get());
    while (const ob::State* st = pis_.nextStart()) core_.tree.checkGoal(core_.tree.add(st, nullptr, kTagStart));
    if (core_.tree.root() == nullptr) {
        OMPL_ERROR("%s: there are no valid initial states!", getName().c_str());
        return ob::PlannerStatus::INVALID_START;
    }
    if (!sampler_) sampler_ = si_->allocStateSampler();

    const Context ctx(*si_, counters_, core_.view, ptc);
    const bool useArms = core_.view.supported();
    if (useArms && !runPhasesInBudget(ctx)) {  // the phases and Alg. 1, in their share (planners/mabrrt/PhaseBudget.h)
        OMPL_INFORM("%s: stopped during the scale search", getName().c_str());
        return ob::PlannerStatus::TIMEOUT;
    }
    OMPL_INFORM("%s: starting planning with %zu states already in the tree", getName().c_str(), core_.tree.size());
    grow(ctx, useArms);
    logStats();
    if (!core_.tree.solved()) return ob::PlannerStatus::TIMEOUT;

    std::vector<const Motion*> chain;
    for (const Motion* m = core_.tree.solution(); m != nullptr; m = m->parent) chain.push_back(m);
    auto path = std::make_shared<og::PathGeometric>(si_);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) path->append((*it)->state);
    pdef_->addSolutionPath(path, false, 0.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
}

int MabRrt::selectArm() {
    int arm = static_cast<int>(bandit_.select());
    const auto available = [this](int a) { return a < kFirstExtensionArm || arms_[extensionIndex(a)]->available(); };
    if (!available(arm)) {
        // An arm that is not available (a dead connect arm) is not pulled: the best of the others (lowest index
        // on ties).
        const std::vector<double> scores = bandit_.scores();
        arm = kUniform;
        for (int b = 1; b < static_cast<int>(armCount_); ++b)
            if (available(b) && scores[static_cast<std::size_t>(b)] > scores[static_cast<std::size_t>(arm)]) arm = b;
    }
    for (std::size_t e = 0; e < arms_.size(); ++e)  // an arm that must be pulled now (a new local anchor's)
        if (arms_[e]->pullNow()) return static_cast<int>(e) + kFirstExtensionArm;
    // First pulls: while the arms that want one have fewer pulls than there are of them, the first of them not
    // pulled yet, in the list's order.
    std::size_t first = 0, pulled = 0;
    for (std::size_t e = 0; e < arms_.size(); ++e)
        if (arms_[e]->pullFirst()) {
            ++first;
            pulled += core_.armPulls[e + kFirstExtensionArm];
        }
    for (std::size_t e = 0; e < arms_.size() && pulled < first; ++e)
        if (arms_[e]->pullFirst() && core_.armPulls[e + kFirstExtensionArm] == 0)
            return static_cast<int>(e) + kFirstExtensionArm;
    return arm;
}

double MabRrt::pullCoreArm(const Context& ctx, int arm, Motion* rmotion, ob::State* xstate, bool useArms,
                           bool* valid) {
    ob::State* rstate = rmotion->state;
    double rSample = 0.0;
    // Sample(s, h_ext)
    if (arm == kUniform) {
        if (goalSampler_ != nullptr && p_.goalBias > 0.0 && core_.rng.uniform01() < p_.goalBias && goalSampler_->canSample())
            goalSampler_->sampleGoal(rstate);
        else
            sampler_->sampleUniform(rstate);
    } else {
        const double hExt = p_.delta * core_.rStar;
        const Eigen::VectorXd offset = core_.pca->sample(arm == kPcPositive ? 1 : -1, core_.rStar, core_.rStar + hExt, &rSample);
        si_->copyState(rstate, core_.anchor->state);  // translation only; rotation etc. of the anchor
        core_.view.set(rstate, core_.anchorTranslation + offset);
    }
    // Nearest, Steer
    Motion* near = core_.tree.nearest(rmotion);
    ob::State* dstate = rstate;
    const double d = si_->distance(near->state, rstate);
    if (d > p_.range) {
        si_->getStateSpace()->interpolate(near->state, rstate, p_.range / d, xstate);
        dstate = xstate;
    }
    // CollisionFree
    *valid = d > 0.0 && si_->satisfiesBounds(dstate) && ctx.checkMotion(near->state, dstate);
    if (arm != kUniform) {
        core_.cylinderMisses = *valid ? 0 : core_.cylinderMisses + 1;
        if (p_.rStarShrinkAfter > 0 && core_.cylinderMisses >= p_.rStarShrinkAfter) {
            core_.rStar = std::max(core_.baseRadius(), core_.rStar / p_.shrink);
            core_.cylinderMisses = 0;
        }
    }
    if (!*valid) return 0.0;
    Motion* m = core_.tree.add(dstate, near, arm);
    double reward = 0.0;
    const double scale = core_.sceneScaleUsed > 0.0 ? core_.sceneScaleUsed : 1.0;
    if (useArms && arm == kUniform) {
        reward = p_.rewardUniform * (core_.view.get(m->state) - core_.startTranslation).norm() / scale;
    } else if (useArms) {
        const Eigen::VectorXd offset = core_.view.get(m->state) - core_.anchorTranslation;
        reward = p_.rewardPca / (std::max(offset.norm(), core_.rmin) / scale);
        core_.pca->addSample(offset);
        core_.pca->recompute();  // sign kept consistent inside
        const double reached = p_.rStarFromTree ? std::abs(offset.dot(core_.pca->axis())) : rSample;
        core_.rStar = std::min(std::max(core_.rStar, reached), core_.rmax);
    }
    core_.tree.checkGoal(m);
    return reward;
}

void MabRrt::grow(const Context& ctx, bool useArms) {
    const auto tLoop = Clock::now();
    auto* rmotion = new Motion;
    rmotion->state = si_->allocState();
    ob::State* xstate = si_->allocState();
    goalSampler_ = dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get());
    while (!core_.tree.solved() && !ctx.stop()) {
        ++core_.iterations;
        MabRrtTraceRow row;
        if (p_.trace && useArms) row.scores = bandit_.scores();
        const int arm = useArms ? selectArm() : kUniform;
        bool valid = false;
        const double reward = arm >= kFirstExtensionArm
                                  ? arms_[extensionIndex(arm)]->pull(ctx, rmotion->state, xstate, &valid)
                                  : pullCoreArm(ctx, arm, rmotion, xstate, useArms, &valid);
        if (useArms) {
            bandit_.update(static_cast<std::size_t>(arm), reward);
            ++core_.armPulls[static_cast<std::size_t>(arm)];
            if (valid) ++core_.armValid[static_cast<std::size_t>(arm)];
            for (const auto& a : arms_) a->afterIteration(ctx);  // the local arms watch the frontier
        }
        if (p_.trace) {
            row.iteration = core_.iterations;
            row.arm = arm;
            row.valid = valid;
            row.reward = reward;
            row.rStar = core_.rStar;
            if (core_.pca) row.axis.assign(core_.pca->axis().data(), core_.pca->axis().data() + core_.pca->axis().size());
            core_.trace.add(std::move(row));
        }
    }
    si_->freeState(xstate);
    si_->freeState(rmotion->state);
    delete rmotion;
    counters_.stats.growthSeconds += since(tLoop);
}

void MabRrt::logStats() const {
    OMPL_INFORM("%s: created %zu states in %zu iterations", getName().c_str(), core_.tree.size(), core_.iterations);
    OMPL_INFORM("%s: axis probes: %zu in %.4f s (%zu motion checks; %zu slides found by %zu test motions)",
                getName().c_str(), counters_.stats.axisProbes, counters_.stats.axisProbeSeconds, counters_.stats.axisProbeChecks, counters_.stats.slides,
                counters_.stats.slideChecks);
    OMPL_INFORM("%s: probe motion checks: slide tests %zu in %.4f s, creep to contact %zu in %.4f s; %zu probes "
                "blocked at once slid later", getName().c_str(), counters_.stats.slideChecks, counters_.stats.slideSeconds,
                counters_.stats.refineChecks, counters_.stats.refineSeconds, counters_.stats.deferredProbes);
    OMPL_INFORM("%s: phases: scale search %.4f s (%zu motion checks), growth %.4f s (%zu motion checks, %zu of them "
                "probes, %zu re-anchoring; %.4f s in checkMotion), %zu goal tests %.4f s, %zu re-anchors %.4f s",
                getName().c_str(), counters_.stats.scaleSearchSeconds, counters_.stats.scaleSearchChecks, counters_.stats.growthSeconds,
                counters_.stats.growthChecks, counters_.stats.connectChecks, counters_.stats.reanchorChecks, counters_.stats.motionSeconds,
                counters_.stats.goalTests, counters_.stats.goalSeconds, counters_.stats.reanchors, counters_.stats.reanchorSeconds);
}

void MabRrt::getPlannerData(ob::PlannerData& data) const {
    Planner::getPlannerData(data);
    if (const Motion* goal = core_.tree.solution()) data.addGoalVertex(ob::PlannerDataVertex(goal->state, goal->tag));
    for (const Motion* m : core_.tree.motions()) {
        if (m->parent == nullptr)
            data.addStartVertex(ob::PlannerDataVertex(m->state, m->tag));
        else
            data.addEdge(ob::PlannerDataVertex(m->parent->state, m->parent->tag), ob::PlannerDataVertex(m->state, m->tag));
    }
}

}  // namespace unbolt::planners
