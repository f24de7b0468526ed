#include "AnalyticProblems.h"

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <utility>
#include <memory>
#include <type_traits>
#include <vector>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace unbolt::planners::test {

namespace ob = ompl::base;

void seed(std::uint_fast32_t value) {
    const auto level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(value);
    ompl::msg::setLogLevel(level);
}

namespace {

// Translation coordinates of an R^N state or of an SE(3) state.
template <bool kSe3 = false>
const double* translation(const ob::State* s) {
    if constexpr (kSe3)
        return s->as<ob::SE3StateSpace::StateType>()->as<ob::RealVectorStateSpace::StateType>(0)->values;
    else
        return s->as<ob::RealVectorStateSpace::StateType>()->values;
}

// Goal region on one coordinate: satisfied when the coordinate passes a threshold.
class ThresholdGoal : public ob::GoalRegion {
public:
    ThresholdGoal(const ob::SpaceInformationPtr& si, unsigned int coord, double threshold, bool absolute)
        : ob::GoalRegion(si),
          coord_(coord),
          threshold_(threshold),
          absolute_(absolute),
          se3_(dynamic_cast<const ob::SE3StateSpace*>(si->getStateSpace().get()) != nullptr) {
        setThreshold(1e-12);  // GoalRegion::isSatisfied tests distance < threshold (strict)
    }
    double distanceGoal(const ob::State* st) const override {
        const double v = (se3_ ? translation<true>(st) : translation<false>(st))[coord_];
        return std::max(0.0, threshold_ - (absolute_ ? std::abs(v) : v));
    }

private:
    unsigned int coord_;
    double threshold_;
    bool absolute_;
    bool se3_;
};

}  // namespace

void finish(const ob::SpaceInformationPtr& si, double resolution) {
    si->setStateValidityCheckingResolution(resolution);
    si->setMotionValidator(std::make_shared<ob::DiscreteMotionValidator>(si));
    si->setup();
}

bool tunnelFree(const TunnelSpec& spec, double x, double y) {
    const double ay = std::abs(y);
    const bool inBar = std::abs(x) <= spec.barLength / 2 && ay >= spec.width / 2 && ay <= spec.width / 2 + spec.barThickness;
    return !inBar;
}

AnalyticProblem makeTunnel(const TunnelSpec& spec) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(-spec.bound, spec.bound);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([spec](const ob::State* s) {
        const double* v = translation(s);
        return tunnelFree(spec, v[0], v[1]);
    });
    // Longest unchecked step 0.1 (bars are 2 thick).
    finish(si, 0.1 / space->getMaximumExtent());
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(space);
    start[0] = 0.0;
    start[1] = 0.0;
    pdef->addStartState(start);
    pdef->setGoal(std::make_shared<ThresholdGoal>(si, 0, spec.barLength / 2 + 2.0, true));
    return {"tunnel_" + std::to_string(static_cast<int>(spec.width)), si, pdef};
}

AnalyticProblem makeTunnel(double width) {
    TunnelSpec spec;
    spec.width = width;
    return makeTunnel(spec);
}

bool boreFree(const BoreSpec& spec, double x, double y, double z) {
    if (z >= spec.depth) return true;
    if (z < 0.0) return false;
    return x * x + y * y <= spec.clearance * spec.clearance;
}

namespace {
template <class Space>
AnalyticProblem boreProblem(const BoreSpec& spec, std::shared_ptr<Space> space, const std::string& name) {
    auto si = std::make_shared<ob::SpaceInformation>(space);
    constexpr bool kSe3 = std::is_same_v<Space, ob::SE3StateSpace>;
    si->setStateValidityChecker([spec](const ob::State* s) {
        const double* v = translation<kSe3>(s);
        return boreFree(spec, v[0], v[1], v[2]);
    });
    // OMPL applies the fraction to each subspace's own extent: use the translation box diagonal.
    const double diagonal = std::sqrt(8.0 * spec.lateralBound * spec.lateralBound +
                                      (spec.zHigh - spec.zLow) * (spec.zHigh - spec.zLow));
    finish(si, spec.stepFraction * spec.clearance / diagonal);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(space);
    start = std::vector<double>(space->getDimension(), 0.0);
    if constexpr (kSe3) start->template as<ob::SE3StateSpace::StateType>()->rotation().setIdentity();
    pdef->addStartState(start);
    pdef->setGoal(std::make_shared<ThresholdGoal>(si, 2, spec.depth, false));
    return {name, si, pdef};
}

ob::RealVectorBounds boreBounds(const BoreSpec& spec) {
    ob::RealVectorBounds b(3);
    b.setLow(0, -spec.lateralBound);
    b.setHigh(0, spec.lateralBound);
    b.setLow(1, -spec.lateralBound);
    b.setHigh(1, spec.lateralBound);
    b.setLow(2, spec.zLow);
    b.setHigh(2, spec.zHigh);
    return b;
}
}  // namespace

AnalyticProblem makeBore(const BoreSpec& spec) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    space->setBounds(boreBounds(spec));
    return boreProblem(spec, space, "bore_r3");
}

AnalyticProblem makeBoreSE3(const BoreSpec& spec) {
    auto space = std::make_shared<ob::SE3StateSpace>();
    space->setBounds(boreBounds(spec));
    return boreProblem(spec, space, "bore_se3");
}

namespace {
class FunctionGoal : public ob::GoalRegion {
public:
    FunctionGoal(const ob::SpaceInformationPtr& si, std::function<double(const double*)> distance)
        : ob::GoalRegion(si), distance_(std::move(distance)) {
        setThreshold(1e-12);
    }
    double distanceGoal(const ob::State* st) const override { return distance_(translation(st)); }

private:
    std::function<double(const double*)> distance_;
};

AnalyticProblem pointProblem(const std::string& name, const ob::RealVectorBounds& bounds,
                             std::function<bool(const double*)> free, std::function<double(const double*)> goal,
                             double step) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([free](const ob::State* s) { return free(translation(s)); });
    finish(si, step / space->getMaximumExtent());
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(space);
    start = std::vector<double>(3, 0.0);
    pdef->addStartState(start);
    pdef->setGoal(std::make_shared<FunctionGoal>(si, std::move(goal)));
    return {name, si, pdef};
}
}  // namespace

AnalyticProblem makeLPassage(double c, double length, double height) {
    ob::RealVectorBounds b(3);
    b.setLow(-40.0);
    b.setHigh(40.0);
    b.setHigh(2, 60.0);
    auto free = [=](const double* v) {
        if (v[2] >= height) return true;
        const bool slot = v[0] >= 0.0 && v[0] <= length + c && std::abs(v[1]) <= c && std::abs(v[2]) <= c;
        const bool shaft = std::abs(v[0] - length) <= c && std::abs(v[1]) <= c && v[2] >= -c;
        return slot || shaft;
    };
    return pointProblem("l_passage", b, free, [=](const double* v) { return std::max(0.0, height - v[2]); }, 0.2 * c);
}

AnalyticProblem makeRotatedLPassage(const std::array<double, 9>& r, double c, double length, double height) {
    ob::RealVectorBounds b(3);
    b.setLow(-60.0);
    b.setHigh(60.0);
    auto local = [r](const double* v, double* out) {  // R^T v
        for (int i = 0; i < 3; ++i) out[i] = r[0 * 3 + i] * v[0] + r[1 * 3 + i] * v[1] + r[2 * 3 + i] * v[2];
    };
    auto free = [=](const double* v) {
        double l[3];
        local(v, l);
        if (l[2] >= height) return true;
        const bool slot = l[0] >= 0.0 && l[0] <= length + c && std::abs(l[1]) <= c && std::abs(l[2]) <= c;
        const bool shaft = std::abs(l[0] - length) <= c && std::abs(l[1]) <= c && l[2] >= -c;
        return slot || shaft;
    };
    auto goal = [=](const double* v) {
        double l[3];
        local(v, l);
        return std::max(0.0, height - l[2]);
    };
    return pointProblem("rotated_l_passage", b, free, goal, 0.2 * c);
}

void rotationVector(const ob::State* state, double* rv) {
    const auto* r = &state->as<ob::SE3StateSpace::StateType>()->rotation();
    double w = r->w, x = r->x, y = r->y, z = r->z;
    if (w < 0) {
        w = -w;
        x = -x;
        y = -y;
        z = -z;
    }
    const double s = std::sqrt(x * x + y * y + z * z);
    const double angle = 2.0 * std::atan2(s, w);
    const double k = s > 1e-15 ? angle / s : 2.0;
    rv[0] = k * x;
    rv[1] = k * y;
    rv[2] = k * z;
}

double turnAboutZ(const ob::State* state) {
    double rv[3];
    rotationVector(state, rv);
    return rv[2];
}

AnalyticProblem makeKeyInLock(double turn, double c, double cAngle, double depth, double push, double axisOffset,
                              double overturn, double underturn) {
    auto space = std::make_shared<ob::SE3StateSpace>();
    ob::RealVectorBounds b(3);
    b.setLow(-20.0);
    b.setHigh(20.0);
    space->setBounds(b);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([=](const ob::State* s) {  // captures the space, not si (no ownership cycle)
        const auto* st = s->as<ob::SE3StateSpace::StateType>();
        // The axis point a = (axisOffset, 0, 0) at R a + t - a: R's first column, minus e_x, times the offset.
        const auto& q = st->rotation();
        const double x = st->getX() + axisOffset * (-2.0 * (q.y * q.y + q.z * q.z)),
                     y = st->getY() + axisOffset * 2.0 * (q.x * q.y + q.w * q.z),
                     z = st->getZ() + axisOffset * 2.0 * (q.x * q.z - q.w * q.y);
        if (!space->satisfiesBounds(s)) return false;
        if (z >= depth) return true;
        double rv[3];
        rotationVector(s, rv);
        if (std::abs(x) > c || std::abs(y) > c || std::hypot(rv[0], rv[1]) > cAngle) return false;
        const bool channel = z >= -push - c && z <= c && std::abs(rv[2]) <= cAngle;
        const bool turning = std::abs(z + push) <= c && rv[2] >= -underturn - cAngle &&
                             rv[2] <= turn + overturn + cAngle;
        const bool pulling = z >= -push - c && std::abs(rv[2] - turn) <= cAngle;
        return channel || turning || pulling;
    });
    // Resolution: a fifth of the clearance, in translation and in radians (SE(3) distance adds both).
    finish(si, 0.2 * std::min(c, cAngle) / space->getMaximumExtent());
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<ob::SE3StateSpace> start(space);
    start->setXYZ(0, 0, 0);
    start->rotation().setIdentity();
    pdef->addStartState(start);
    class PulledOut : public ob::GoalRegion {
    public:
        PulledOut(const ob::SpaceInformationPtr& si, double depth) : ob::GoalRegion(si), depth_(depth) {
            setThreshold(1e-12);
        }
        double distanceGoal(const ob::State* s) const override {
            return std::max(0.0, depth_ - s->as<ob::SE3StateSpace::StateType>()->getZ());
        }

    private:
        double depth_;
    };
    pdef->setGoal(std::make_shared<PulledOut>(si, depth));
    return {push > 0.0 ? "bayonet" : "key_in_lock", si, pdef};
}

std::array<double, 9> identityRotation() { return {1, 0, 0, 0, 1, 0, 0, 0, 1}; }

std::array<double, 9> randomRotation(std::uint_fast32_t seed) {
    // Uniform unit quaternion (Shoemake) from a seeded generator.
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double u1 = u(gen), u2 = 2 * M_PI * u(gen), u3 = 2 * M_PI * u(gen);
    const double w = std::sqrt(1 - u1) * std::sin(u2), x = std::sqrt(1 - u1) * std::cos(u2);
    const double y = std::sqrt(u1) * std::sin(u3), z = std::sqrt(u1) * std::cos(u3);
    return {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
            2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
            2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
}

AnalyticProblem makeTiltedBore(double angle, const BoreSpec& spec) {
    ob::RealVectorBounds b(3);
    b.setLow(-40.0);
    b.setHigh(40.0);
    const double ca = std::cos(angle), sa = std::sin(angle);
    // Bore frame: z' along (0, -sin a, cos a), y' along (0, cos a, sin a).
    auto local = [=](const double* v, double* out) {
        out[0] = v[0];
        out[1] = ca * v[1] + sa * v[2];
        out[2] = -sa * v[1] + ca * v[2];
    };
    auto free = [=](const double* v) {
        double l[3];
        local(v, l);
        return boreFree(spec, l[0], l[1], l[2]);
    };
    auto goal = [=](const double* v) {
        double l[3];
        local(v, l);
        return std::max(0.0, spec.depth - l[2]);
    };
    return pointProblem("tilted_bore", b, free, goal, spec.stepFraction * spec.clearance);
}

AnalyticProblem makeFreeBox(unsigned int dimension) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(dimension);
    space->setBounds(-10.0, 10.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State*) { return true; });
    finish(si, 0.01);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(space);
    start = std::vector<double>(dimension, 0.0);
    pdef->addStartState(start);
    pdef->setGoal(std::make_shared<ThresholdGoal>(si, 0, 9.0, false));
    return {"free_" + std::to_string(dimension), si, pdef};
}

}  // namespace unbolt::planners::test
