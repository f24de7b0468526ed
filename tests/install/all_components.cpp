// Links every installed unbolt library: loads a built-in scenario (assets), builds its problem with the Bullet
// collision checker (core), creates each registered planner (baselines, sim). Both include forms are used.
#include <ompl/base/ScopedState.h>

#include <cstdio>
#include <string>

#include <baselines/PlannerRegistry.h>  // the pre-namespace form, kept working
#include <unbolt/assets/Scenarios.h>
#include <unbolt/core/Problem.h>
#include <unbolt/sim/SimWorld.h>

int main() {
    const auto scenario = unbolt::assets::makeScenario("socket");
    const unbolt::ExtractionProblem problem = unbolt::makeProblem(scenario.scene);
    ompl::base::ScopedState<> start(problem.si);
    start = problem.pdef->getStartState(0);
    const bool startValid = problem.si->isValid(start.get());
    unbolt::PlannerContext context{problem.si, problem.scale, &problem};
    std::size_t created = 0;
    for (const std::string& name : unbolt::plannerRegistry().names())
        if (unbolt::plannerRegistry().create(name, context)) ++created;
    std::printf("socket: start %s, %zu of %zu planners created\n", startValid ? "valid" : "INVALID", created,
                unbolt::plannerRegistry().names().size());
    return startValid && created == unbolt::plannerRegistry().names().size() && created > 1 ? 0 : 1;
}
