// A point escaping a narrow slot in 3-D, planned with unbolt's MAB-RRT in a plain OMPL SimpleSetup.
//
// The world is the box [-2, 2]^3; a solid cube |x|, |y|, |z| < 1 sits in it, cut by a slot 0.02 wide
// (|y| < 0.01, |z| < 0.5, x > -0.5) that opens on the cube's +x face. The point starts inside the slot and
// must end outside the cube. Exit 0 only when MAB-RRT solved it and the path re-validates.
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include <unbolt/Version.h>
#include <unbolt/planners/MabRrt.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

constexpr double kHalfCube = 1.0;
constexpr double kSlotHalfWidth = 0.01;

const double* xyz(const ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }

// Valid outside the cube, or inside the slot.
class SlotChecker : public ob::StateValidityChecker {
public:
    using ob::StateValidityChecker::StateValidityChecker;
    bool isValid(const ob::State* s) const override {
        const double* p = xyz(s);
        const bool inCube = std::abs(p[0]) < kHalfCube && std::abs(p[1]) < kHalfCube && std::abs(p[2]) < kHalfCube;
        const bool inSlot = std::abs(p[1]) < kSlotHalfWidth && std::abs(p[2]) < 0.5 && p[0] > -0.5;
        return !inCube || inSlot;
    }
};

// Escaped: at least 0.1 outside the cube along some axis.
class Escaped : public ob::GoalRegion {
public:
    explicit Escaped(const ob::SpaceInformationPtr& si) : ob::GoalRegion(si) { setThreshold(1e-12); }
    double distanceGoal(const ob::State* s) const override {
        const double* p = xyz(s);
        const double outside = std::max({std::abs(p[0]), std::abs(p[1]), std::abs(p[2])}) - kHalfCube;
        return std::max(0.0, 0.1 - outside);
    }
};

}  // namespace

int main() {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);

    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    space->setBounds(-2.0, 2.0);
    og::SimpleSetup ss(space);
    const ob::SpaceInformationPtr si = ss.getSpaceInformation();
    ss.setStateValidityChecker(std::make_shared<SlotChecker>(si));
    si->setStateValidityCheckingResolution(0.001);  // fraction of the extent: steps of ~0.007 < the slot's 0.02

    ob::ScopedState<> start(space);
    start[0] = 0.0;
    start[1] = 0.0;
    start[2] = 0.0;
    ss.setStartState(start);
    ss.setGoal(std::make_shared<Escaped>(si));

    auto planner = std::make_shared<unbolt::planners::MabRrt>(si);
    // Every MAB-RRT option is an OMPL parameter: here the cylinder extension h_ext = delta r*.
    if (!planner->params().setParam("delta", "1")) {
        std::fprintf(stderr, "slot_escape: MabRrt has no parameter \"delta\"\n");
        return 2;
    }
    ss.setPlanner(planner);

    const ob::PlannerStatus status = ss.solve(10.0);
    const bool solved = status == ob::PlannerStatus::EXACT_SOLUTION && ss.haveExactSolutionPath();
    const bool valid = solved && ss.getSolutionPath().check();
    std::printf("unbolt %s MabRrt: %s, delta %s, scale search r* %.4g, %zu tree vertices, path %s (%zu states)\n",
                UNBOLT_VERSION, status.asString().c_str(), planner->params().getParam("delta")->getValue().c_str(),
                planner->rStar(), planner->treeSize(), valid ? "valid" : "NOT valid",
                solved ? ss.getSolutionPath().getStateCount() : std::size_t{0});
    return valid ? 0 : 1;
}
