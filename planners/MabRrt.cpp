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
    : ob::Planner(si, name), p_(params), view_(si->getStateSpace().get(), DisplacementView::Mode::Translation),
      probeView_(si->getStateSpace().get(), DisplacementView::Mode::Translation),
      bandit_(3, params.window) {
    specs_.approximateSolutions = false;
    specs_.directed = true;

    declareMabRrtParams(params_, p_);  // every row of planners/mabrrt/ParamTable.h

    addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_); });
    addPlannerProgressProperty("motion checks INTEGER", [this] { return std::to_string(counters_.motionChecks); });
    addPlannerProgressProperty("r star REAL", [this] { return ompl::toString(rStar_); });
    addPlannerProgressProperty("goal tests INTEGER", [this] { return std::to_string(counters_.stats.goalTests); });
    addPlannerProgressProperty("reanchors INTEGER", [this] { return std::to_string(counters_.stats.reanchors); });
    addPlannerProgressProperty("scale search time REAL", [this] { return ompl::toString(counters_.stats.scaleSearchSeconds); });
    addPlannerProgressProperty("motion check time REAL", [this] { return ompl::toString(counters_.stats.motionSeconds); });
    addPlannerProgressProperty("goal test time REAL", [this] { return ompl::toString(counters_.stats.goalSeconds); });
}

MabRrt::~MabRrt() { freeMemory(); }

void MabRrt::freeMemory() {
    for (Motion* m : motions_) {
        if (m->state != nullptr) si_->freeState(m->state);
        delete m;
    }
    motions_.clear();
    if (slideTest_ != nullptr) si_->freeState(slideTest_);
    slideTest_ = nullptr;
    root_ = nullptr;
    goalMotion_ = nullptr;
    anchor_ = nullptr;
    head_.fill(nullptr);
    headDead_.fill(false);
}

void MabRrt::clear() {
    Planner::clear();
    sampler_.reset();
    freeMemory();
    if (nn_) nn_->clear();
    pca_.reset();
    bandit_.reset();
    scaleResult_ = ScaleSearchResult{};
    angularResult_ = ScaleSearchResult{};
    jointPoints_.clear();
    jointRadius_ = 0.0;
    trace_.clear();
    startTranslation_.resize(0);
    rStar_ = 0.0;
    initialised_ = false;
    probed_ = false;
    scanWalkAxes_.clear();
    scanReach_.clear();
    scanPullCache_.clear();
    scanTilts_.clear();
    scanPlay_ = 0.0;
    screwProbed_ = false;
    frame_.resize(0, 0);
    cylinderMisses_ = 0;
    iterations_ = 0;
    counters_ = mabrrt::Counters{};
    armPulls_.fill(0);
    armValid_.fill(0);
    search_.reset();
    anchorTranslation_.resize(0);
}

void MabRrt::setup() {
    Planner::setup();
    ompl::tools::SelfConfig sc(si_, getName());
    sc.configurePlannerRange(p_.range);
    if (!nn_) nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion*>(this));
    nn_->setDistanceFunction([this](const Motion* a, const Motion* b) { return si_->distance(a->state, b->state); });
    const ob::StateSpace* space = si_->getStateSpace().get();
    const bool turn = p_.rotation && DisplacementView::hasRotation(space) && TranslationView::isSupported(space);
    view_ = DisplacementView(space, turn ? DisplacementView::Mode::Full : DisplacementView::Mode::Translation);
    probeView_ = DisplacementView(space, DisplacementView::Mode::Translation);
    rotationPossible_ = turn;
    if (!view_.supported())
        OMPL_WARN("%s: state space '%s' has no R^N translation subspace; only the uniform arm is used (plain RRT)",
                  getName().c_str(), si_->getStateSpace()->getName().c_str());
    try {
        validateMabRrtParams(p_);  // each value in its range, as the table says
    } catch (const std::invalid_argument& e) {
        throw ompl::Exception(getName() + ": " + e.what());
    }
    armCount_ = p_.connectArms ? (turn && p_.rotationArm ? kArms : 5) : 3;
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
    const auto t0 = Clock::now();
    ++counters_.stats.goalTests;
    const bool ok = pdef_->getGoal()->isSatisfied(motion->state);
    counters_.stats.goalSeconds += since(t0);
    if (!ok) return false;
    if (goalMotion_ == nullptr) goalMotion_ = motion;
    return true;
}

bool MabRrt::initialise(const Context& ctx) {
    const auto t0 = Clock::now();
    const double scale = sceneScaleOrExtent();
    sceneScaleUsed_ = scale;
    rmin_ = p_.rminFraction * scale;
    rmax_ = p_.rmaxFraction * scale;

    ScaleSearchParams sp = p_.search();
    sp.r0 = p_.r0Fraction * scale;
    sp.rmin = rmin_;
    sp.rmax = rmax_;
    search_ = std::make_unique<ScaleSearch>(si_, sp);
    ScaleSearchResult result = search_->run(root_->state, &ctx.ptc());
    counters_.motionChecks += result.motionChecks;
    counters_.stats.scaleSearchChecks += result.motionChecks;
    if (result.interrupted) {  // discarded; the next solve() searches again
        counters_.stats.scaleSearchSeconds += since(t0);
        return false;
    }

    scaleResult_ = std::move(result);
    rStar_ = scaleResult_.radius;
    std::vector<Eigen::VectorXd> burnIn = scaleResult_.validPoints;
    if (rotationInUse()) {
        view_.setReference(root_->state);
        if (!searchRotation(ctx)) {
            counters_.stats.scaleSearchSeconds += since(t0);
            return false;
        }
        rStar_ = jointRadius_;  // the cylinders' heights count in the joint displacement
        const auto n = static_cast<Eigen::Index>(view_.translationView().dimension());
        for (auto& point : burnIn) {  // translation samples: no turn
            Eigen::VectorXd full = Eigen::VectorXd::Zero(n + 3);
            full.head(n) = point;
            point = full;
        }
        burnIn.insert(burnIn.end(), jointPoints_.begin(), jointPoints_.end());
    }
    startTranslation_ = view_.get(root_->state);
    anchor_ = root_;
    anchorTranslation_ = startTranslation_;
    head_.fill(root_);
    headDead_.fill(false);
    pca_ = std::make_unique<PcaCylinderSampler>(view_.dimension());
    pca_->setRadiusQuantile(p_.radiusQuantile);
    pca_->setIsotropyRatio(p_.isotropyRatio);
    pca_->setRadiusFloor(p_.radiusFloor * rStar_);  // floor relative to the scale-search r*
    ob::State* tmp = si_->allocState();
    const std::size_t translationOnly = rotationInUse() ? scaleResult_.validPoints.size() : 0;
    for (std::size_t i = 0; i < burnIn.size(); ++i) {
        si_->copyState(tmp, root_->state);
        view_.set(tmp, burnIn[i]);
        Motion* m = addMotion(tmp, root_, kTagBurnIn);  // Alg. 3 line 2: children of the start
        if (i >= translationOnly) pca_->addSample(burnIn[i] - startTranslation_);  // SE(3): the joint samples
        checkGoal(m);
    }
    si_->freeState(tmp);
    pca_->recompute();
    {
        const Eigen::VectorXd& ax = pca_->axis();
        std::string text;
        for (Eigen::Index i = 0; i < ax.size(); ++i) text += " " + std::to_string(ax[i]);
        OMPL_DEBUG("%s: escape axis (%s ) from %zu samples", getName().c_str(), text.c_str(), pca_->sampleCount());
    }
    bandit_.configure(armCount_, p_.window, p_.beta);
    initialised_ = true;
    counters_.stats.scaleSearchSeconds += since(t0);
    OMPL_DEBUG("%s: scale search r* = %g (L = %g, %s, %zu valid samples, %zu steps)", getName().c_str(), rStar_, scale,
               scaleResult_.converged ? "converged" : "not converged", scaleResult_.validPoints.size(),
               scaleResult_.history.size());
    return true;
}

bool MabRrt::reanchorAt(const Context& ctx, Motion* node, const Eigen::VectorXd& incoming) {
    const auto t0 = Clock::now();
    const Eigen::VectorXd centre = view_.get(node->state);
    const std::size_t wanted = 4 * view_.dimension();  // enough for a principal axis of a forward cap
    std::vector<Eigen::VectorXd> valid, ahead;
    std::size_t checks = 0;
    for (unsigned int b = 0; b < p_.reanchorBatches && ahead.size() < wanted; ++b) {
        valid.clear();
        search_->validityRate(node->state, baseRadius(), &valid, &checks);
        for (const auto& q : valid) {
            const Eigen::VectorXd o = q - centre;
            const double n = o.norm();
            if (n > 0.0 && o.dot(incoming) >= p_.backwardCos * n * incoming.norm()) ahead.push_back(q);
        }
    }
    ctx.counters().motionChecks += checks;
    counters_.stats.growthChecks += checks;
    counters_.stats.reanchorChecks += checks;
    bool moved = false;
    if (!ahead.empty()) {
        auto pca = std::make_unique<PcaCylinderSampler>(view_.dimension());
        pca->setRadiusQuantile(p_.radiusQuantile);
        pca->setIsotropyRatio(p_.isotropyRatio);
        pca->setRadiusFloor(p_.radiusFloor * baseRadius());
        ob::State* tmp = si_->allocState();
        for (const auto& q : ahead) {
            si_->copyState(tmp, node->state);
            view_.set(tmp, q);
            Motion* m = addMotion(tmp, node, kTagReanchor);  // valid motions: tree edges, as the burn-in's
            pca->addSample(q - centre);
            checkGoal(m);
        }
        si_->freeState(tmp);
        pca->recompute();
        pca_ = std::move(pca);
        anchor_ = node;
        anchorTranslation_ = centre;
        head_.fill(node);
        headDead_.fill(false);
        rStar_ = baseRadius();  // heights count from the new anchor
        ++counters_.stats.reanchors;
        moved = true;
    }
    counters_.stats.reanchorSeconds += since(t0);
    return moved;
}

double MabRrt::sceneScaleOrExtent() const {
    if (p_.sceneScale > 0.0) return p_.sceneScale;
    const double e = view_.largestExtent();
    return e > 0.0 && std::isfinite(e) ? e : si_->getMaximumExtent();
}

bool MabRrt::connectAvailable(std::size_t h) {
    if (!headDead_[h]) return true;
    // A dead probe would repeat the same blocked motion; it comes back once the axis rests on twice the data.
    const std::size_t n = pca_->sampleCount();
    if (n < 2 * deadAtSamples_[h] || n < deadAtSamples_[h] + 8) return false;
    headDead_[h] = false;
    head_[h] = anchor_;
    return true;
}

double MabRrt::connect(const Context& ctx, int direction, ob::State* target, ob::State* reached, bool* valid) {
    *valid = false;
    const std::size_t h = direction > 0 ? 0 : 1;
    if (!connectAvailable(h)) return 0.0;
    Motion* from = head_[h];
    const Eigen::VectorXd a = (direction > 0 ? 1.0 : -1.0) * pca_->axis();
    const double minProgress = p_.minProgressFraction * rStar_;
    Motion* end = nullptr;
    double travel = 0.0;
    if (p_.connectSlides && p_.probeSlides > 0 && !rotationInUse())  // slides: translation only
        end = slideProbe(ctx, from, a, direction > 0 ? kConnectPositive : kConnectNegative, p_.probeSlides,
                         probeBackoff(), 0.0, &travel);
    else if (rotationInUse()) {
        DisplacementView local = view_;  // rotation vectors about the head's own orientation (more than pi in all)
        local.setReference(from->state);
        travel = probe(ctx.withView(local), from, a, target, reached);
    } else
        travel = probe(ctx, from, a, target, reached);
    if (travel < minProgress) {
        // Blocked at once. Where the head has moved away from the anchor, the passage may bend here.
        if (p_.reanchor && from != anchor_ && reanchorAt(ctx, from, a)) return 0.0;
        headDead_[h] = true;  // from the anchor it would retrace the same line: wait for a better axis
        deadAtSamples_[h] = pca_->sampleCount();
        return 0.0;
    }
    *valid = true;
    if (end == nullptr) {
        end = addMotion(reached, from, direction > 0 ? kConnectPositive : kConnectNegative);
        checkGoal(end);
    }
    head_[h] = end;
    if (rotationInUse() && p_.connectEndProbes > 0 && goalMotion_ == nullptr) {
        ++counters_.stats.endProbes;  // turned (or moved) along the screw: the pull may start here
        probeFrom(ctx, end, p_.connectEndProbes, 2);
    }
    return p_.rewardConnect * travel / sceneScaleUsed_;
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

    const Context ctx(*si_, counters_, view_, ptc);
    const bool useArms = view_.supported();
    const bool probesFirst = p_.probeFrame != MabRrtParams::kFramePca;  // the principal axes need Alg. 1 first
    if (useArms && probesFirst && p_.axisProbes && !probed_ && goalMotion_ == nullptr) {
        probed_ = true;
        if (!scanStartTurns(ctx) && !probeAxes(ctx) && !scanTilts(ctx)) runScanWalks(ctx);  // MabRrtRotation.cpp
    }
    if (useArms && !initialised_ && goalMotion_ == nullptr && !initialise(ctx)) {
        OMPL_INFORM("%s: stopped during the scale search", getName().c_str());
        return ob::PlannerStatus::TIMEOUT;
    }
    if (useArms && !probesFirst && p_.axisProbes && !probed_ && goalMotion_ == nullptr) {
        probed_ = true;
        probeAxes(ctx);
    }
    if (useArms && initialised_ && rotationInUse() && p_.axisProbes && !screwProbed_ && goalMotion_ == nullptr) {
        screwProbed_ = true;
        screwProbes(ctx);
    }
    OMPL_INFORM("%s: starting planning with %zu states already in the tree", getName().c_str(), motions_.size());

    const auto tLoop = Clock::now();
    auto* rmotion = new Motion;
    rmotion->state = si_->allocState();
    ob::State* rstate = rmotion->state;
    ob::State* xstate = si_->allocState();
    const double scale = sceneScaleUsed_ > 0.0 ? sceneScaleUsed_ : 1.0;
    const double range = p_.range;

    while (goalMotion_ == nullptr && !ptc()) {
        ++iterations_;
        MabRrtTraceRow row;
        if (p_.trace && useArms) row.scores = bandit_.scores();
        int arm = useArms ? static_cast<int>(bandit_.select()) : kUniform;
        const auto isConnect = [](int a) { return a == kConnectPositive || a == kConnectNegative; };
        if (isConnect(arm) && !connectAvailable(static_cast<std::size_t>(arm - kConnectPositive))) {
            // A dead connect arm is not pulled: the best of the others (lowest index on ties).
            const std::vector<double> scores = bandit_.scores();
            arm = kUniform;
            for (int b = 1; b < static_cast<int>(armCount_); ++b)
                if ((!isConnect(b) || connectAvailable(static_cast<std::size_t>(b - kConnectPositive))) &&
                    scores[static_cast<std::size_t>(b)] > scores[static_cast<std::size_t>(arm)])
                    arm = b;
        }
        if (useArms && armCount_ > 3 && p_.connectFirst && armPulls_[kConnectPositive] + armPulls_[kConnectNegative] < 2)
            arm = armPulls_[kConnectPositive] == 0 ? kConnectPositive : kConnectNegative;
        double rSample = 0.0;
        bool valid = false;
        double reward = 0.0;

        if (arm == kConnectPositive || arm == kConnectNegative) {
            reward = connect(ctx, arm == kConnectPositive ? 1 : -1, rstate, xstate, &valid);
        } else if (arm == kRotate) {
            reward = rotate(ctx, rstate, &valid);
        } else {
            // Sample(s, h_ext)
            if (arm == kUniform) {
                if (goalSampler != nullptr && p_.goalBias > 0.0 && rng_.uniform01() < p_.goalBias &&
                    goalSampler->canSample())
                    goalSampler->sampleGoal(rstate);
                else
                    sampler_->sampleUniform(rstate);
            } else {
                const double hExt = p_.delta * rStar_;
                const Eigen::VectorXd offset =
                    pca_->sample(arm == kPcPositive ? 1 : -1, rStar_, rStar_ + hExt, &rSample);
                si_->copyState(rstate, anchor_->state);  // translation only; rotation etc. of the anchor
                view_.set(rstate, anchorTranslation_ + offset);
            }

            // Nearest, Steer
            Motion* near = nn_->nearest(rmotion);
            ob::State* dstate = rstate;
            const double d = si_->distance(near->state, rstate);
            if (d > range) {
                si_->getStateSpace()->interpolate(near->state, rstate, range / d, xstate);
                dstate = xstate;
            }

            // CollisionFree
            if (d > 0.0 && si_->satisfiesBounds(dstate)) valid = ctx.checkMotion(near->state, dstate);
            if (arm != kUniform) {
                cylinderMisses_ = valid ? 0 : cylinderMisses_ + 1;
                if (p_.rStarShrinkAfter > 0 && cylinderMisses_ >= p_.rStarShrinkAfter) {
                    rStar_ = std::max(baseRadius(), rStar_ / p_.shrink);
                    cylinderMisses_ = 0;
                }
            }

            if (valid) {
                Motion* m = addMotion(dstate, near, arm);
                if (useArms) {
                    if (arm == kUniform) {
                        reward = p_.rewardUniform * (view_.get(m->state) - startTranslation_).norm() / scale;
                    } else {
                        const Eigen::VectorXd offset = view_.get(m->state) - anchorTranslation_;
                        reward = p_.rewardPca / (std::max(offset.norm(), rmin_) / scale);
                        pca_->addSample(offset);
                        pca_->recompute();  // sign kept consistent inside
                        const double reached = p_.rStarFromTree ? std::abs(offset.dot(pca_->axis())) : rSample;
                        rStar_ = std::min(std::max(rStar_, reached), rmax_);
                    }
                }
                checkGoal(m);
            }
        }
        if (useArms) {
            bandit_.update(static_cast<std::size_t>(arm), reward);
            ++armPulls_[static_cast<std::size_t>(arm)];
            if (valid) ++armValid_[static_cast<std::size_t>(arm)];
        }
        if (p_.trace) {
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
    counters_.stats.growthSeconds += since(tLoop);

    OMPL_INFORM("%s: created %zu states in %zu iterations", getName().c_str(), motions_.size(), iterations_);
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
