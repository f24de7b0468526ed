#include "core/PathQuality.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/geometric/PathSimplifier.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/DisassembledGoal.h"
#include "core/Errors.h"
#include "core/MotionValidator.h"

namespace unbolt {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

/// Share of DisassembledGoal::displacementToGoal the goal cut skips at once: below 1 so the hull
/// distance's numerical error (GJK/EPA) cannot make it jump over the goal's first pose.
constexpr double kGoalSkipShare = 0.9;

/// Cuts the path at its first state satisfying the goal (the states are sampled along each segment at
/// the space's validity resolution; with a DisassembledGoal, stretches the hull penetration depth proves
/// outside the goal are skipped, kGoalSkipShare of it at a time). Returns true when something was cut.
bool truncateAtGoal(const ob::SpaceInformationPtr& si, const ob::Goal& goal, og::PathGeometric& path) {
    auto& states = path.getStates();
    if (states.size() < 2) return false;
    const auto* disassembled = dynamic_cast<const DisassembledGoal*>(&goal);
    // One goal evaluation per pose: its verdict and, for a DisassembledGoal, the travel it rules out.
    auto test = [&](const ob::State* st, double& away) {
        bool satisfied = false;
        away = disassembled ? disassembled->displacementToGoal(st, &satisfied) : 0.0;
        return disassembled ? satisfied : goal.isSatisfied(st);
    };
    double away = 0.0;
    if (test(states.front(), away)) return false;
    const auto& space = si->getStateSpace();
    ob::State* probe = si->allocState();
    bool cut = false;
    for (std::size_t i = 0; i + 1 < states.size(); ++i) {
        const unsigned int n = std::max(1u, space->validSegmentCount(states[i], states[i + 1]));
        const double sweep = disassembled ? disassembled->sweep(states[i], states[i + 1]) : 0.0;
        double u = 0.0;
        bool inside = false;
        while (true) {
            // Penetrating hulls: the next kGoalSkipShare x `away` of travel cannot reach the goal.
            u += std::max(1.0 / n, sweep > 0 ? kGoalSkipShare * away / sweep : 0.0);
            if (u >= 1.0) break;
            space->interpolate(states[i], states[i + 1], u, probe);
            if ((inside = test(probe, away))) break;
        }
        if (!inside && !test(states[i + 1], away)) continue;
        if (inside) si->copyState(states[i + 1], probe);  // the first goal pose inside the segment
        cut = inside || i + 2 < states.size();
        for (std::size_t j = i + 2; j < states.size(); ++j) si->freeState(states[j]);
        states.resize(i + 2);
        break;
    }
    si->freeState(probe);
    return cut;
}

/// Delegates to the problem's motion validator until `over()` says the budget is spent, then refuses.
class BudgetedMotionValidator : public ob::MotionValidator {
public:
    BudgetedMotionValidator(const ob::SpaceInformationPtr& si, ob::MotionValidatorPtr inner, std::function<bool()> over)
        : ob::MotionValidator(si), inner_(std::move(inner)), over_(std::move(over)) {}
    bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
        const bool ok = !over_() && inner_->checkMotion(s1, s2);
        (ok ? valid_ : invalid_)++;
        return ok;
    }
    bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& lastValid) const override {
        if (over_()) {
            invalid_++;
            lastValid.second = 0.0;
            if (lastValid.first) si_->copyState(lastValid.first, s1);
            return false;
        }
        const bool ok = inner_->checkMotion(s1, s2, lastValid);
        (ok ? valid_ : invalid_)++;
        return ok;
    }

private:
    ob::MotionValidatorPtr inner_;
    std::function<bool()> over_;
};

}  // namespace

SimplifyStats simplifyPath(const ob::SpaceInformationPtr& si, const ob::GoalPtr& goal, og::PathGeometric& path,
                           const SimplifyOptions& options) {
    SimplifyStats stats;
    const auto t0 = std::chrono::steady_clock::now();
    const auto deadline = t0 + std::chrono::duration<double>(std::max(0.0, options.timeLimit));
    auto over = [&]() -> bool {
        if (!stats.stoppedBy.empty()) return true;
        if (std::chrono::steady_clock::now() >= deadline)
            stats.stoppedBy = "time";
        else if (options.stop && options.stop())
            stats.stoppedBy = "budget";
        return !stats.stoppedBy.empty();
    };
    if (goal) stats.truncated = truncateAtGoal(si, *goal, path);
    if (path.getStateCount() < 3) {  // nothing a simplifier could remove: do not build one
        stats.stoppedBy = "converged";
        stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return stats;
    }
    // The simplifier works on a copy of si whose motion validator refuses every motion once the budget is
    // over: one OMPL pass can try as many shortcuts as the path has states, and refusing one never makes
    // the path invalid.
    auto budgeted = std::make_shared<ob::SpaceInformation>(si->getStateSpace());
    budgeted->setStateValidityChecker(si->getStateValidityChecker());
    const ob::MotionValidatorPtr inner = options.validator ? options.validator : si->getMotionValidator();
    budgeted->setMotionValidator(std::make_shared<BudgetedMotionValidator>(budgeted, inner, over));
    budgeted->setup();
    og::PathSimplifier simplifier(budgeted);
    // A single long motion (a shortcut across a helix on a big mesh) is cut short too, when the budget ends.
    struct StopWhileSimplifying {
        SceneMotionValidator* v;
        ~StopWhileSimplifying() {
            if (v) v->setStop({});
        }
    } stopping{dynamic_cast<SceneMotionValidator*>(inner.get())};
    if (stopping.v) stopping.v->setStop(over);
    // OMPL's passes check motions with the path's own space information, not the simplifier's: the path is
    // simplified as a copy on `budgeted`, then copied back.
    og::PathGeometric work(budgeted);
    for (const ob::State* state : path.getStates()) work.append(state);
    bool done = work.getStateCount() < 3;
    while (!done && stats.rounds < kSimplifyMaxRounds && !over()) {
        ++stats.rounds;
        bool changed = simplifier.reduceVertices(work);
        changed = simplifier.shortcutPath(work) || changed;
        changed = simplifier.collapseCloseVertices(work) || changed;
        done = !changed || work.getStateCount() < 3;
    }
    if (options.smooth && work.getStateCount() >= 3 && !over())
        simplifier.smoothBSpline(work, 3, work.length() / 100.0);
    const ob::SpaceInformationPtr owner = path.getSpaceInformation();
    path = og::PathGeometric(owner);
    for (const ob::State* state : work.getStates()) path.append(state);
    if (stats.stoppedBy.empty()) stats.stoppedBy = "converged";
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return stats;
}

std::shared_ptr<SceneMotionValidator> shortcutValidator(const ExtractionProblem& problem, double depthShare) {
    auto checker = std::make_shared<CollisionChecker>(*problem.checker, depthShare * problem.tolerance);
    return std::make_shared<SceneMotionValidator>(problem.si, std::move(checker), problem.rotation, problem.motionStep,
                                                  problem.scene->movingRadius());
}

ClearanceResult minimumClearance(const ExtractionProblem& problem, const std::vector<Pose>& path, double step,
                                 double searchRadius) {
    ClearanceResult result;
    if (!(step > 0)) step = std::min(problem.tolerance, problem.motionStep);
    if (!(searchRadius > 0)) searchRadius = 0.1 * problem.scale;
    result.minimum = searchRadius;
    result.bounded = true;
    if (!path.empty()) result.pose = path.front();
    forEachPoseAlong(path, step, problem.scene->movingRadius(), [&](const Pose& pose, std::size_t segment, double t) {
        ++result.posesSampled;
        // Only pairs closer than the best so far can lower it: the query need not look further.
        const double d = problem.checker->signedDistance(pose, std::max(result.minimum, 0.0));
        if (d < result.minimum) {
            result.minimum = d;
            result.segment = segment;
            result.t = t;
            result.pose = pose;
            result.bounded = false;
        }
    });
    return result;
}

std::string trajectoryCsv(const std::vector<Pose>& path, bool rotation, double radius, double speed, double step) {
    if (!(speed > 0) || !std::isfinite(speed))
        throw InputError("--speed", "must be a positive number of scene units per second", "e.g. --speed 10");
    if (!(step > 0) || !std::isfinite(step))
        throw InputError("--trajectory-step", "must be a positive length in scene units", "e.g. --trajectory-step 0.5");
    std::ostringstream out;
    out << (rotation ? "t,x,y,z,qx,qy,qz,qw,vx,vy,vz,wx,wy,wz\n" : "t,x,y,z,vx,vy,vz\n");
    char buf[512];
    auto row = [&](double t, const Pose& p, const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
        const auto& x = p.translation;
        if (rotation)
            std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                          t, x.x(), x.y(), x.z(), p.rotation.x(), p.rotation.y(), p.rotation.z(), p.rotation.w(),
                          v.x(), v.y(), v.z(), w.x(), w.y(), w.z());
        else
            std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", t, x.x(), x.y(), x.z(), v.x(),
                          v.y(), v.z());
        out << buf;
    };
    // Per segment: start time, duration, linear and (world-frame) angular velocity.
    const std::size_t segments = path.empty() ? 0 : path.size() - 1;
    std::vector<double> start(segments + 1, 0.0), duration(segments, 0.0);
    std::vector<Eigen::Vector3d> v(segments + 1, Eigen::Vector3d::Zero()), w(segments + 1, Eigen::Vector3d::Zero());
    for (std::size_t i = 0; i < segments; ++i) {
        const Pose& a = path[i];
        const Pose& b = path[i + 1];
        duration[i] = pointTravel(a, b, radius) / speed;
        start[i + 1] = start[i] + duration[i];
        if (!(duration[i] > 0)) continue;
        v[i] = (b.translation - a.translation) / duration[i];
        // The slerp from a to b turns about the axis of b a^-1 (the short way) at angle / duration.
        const Eigen::AngleAxisd delta(b.rotation * a.rotation.conjugate());
        const double angle = delta.angle() > M_PI ? delta.angle() - 2 * M_PI : delta.angle();
        w[i] = delta.axis() * (angle / duration[i]);
    }
    // A row at the end of a segment starts the next one (the last row: at rest).
    forEachPoseAlong(path, step, radius, [&](const Pose& p, std::size_t i, double t) {
        if (t >= 1.0) row(start[i + 1], p, v[i + 1], w[i + 1]);
        else row(start[i] + t * duration[i], p, v[i], w[i]);
    });
    return out.str();
}

double translationLength(const std::vector<Pose>& path) {
    double l = 0;
    for (std::size_t i = 1; i < path.size(); ++i) l += (path[i].translation - path[i - 1].translation).norm();
    return l;
}

}  // namespace unbolt
