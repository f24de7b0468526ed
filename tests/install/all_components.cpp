// Links every installed unbolt library: loads a built-in scenario (assets), builds its problem with the Bullet
// collision checker (core), creates each registered planner (registry, baselines, sim) and configures a MabRrt of
// its own for the problem (registry), and takes a built-in bolted stack apart (sequence). Both include forms are
// used.
#include <ompl/base/ScopedState.h>

#include <cstdio>
#include <memory>
#include <string>

#include <registry/PlannerRegistry.h>  // the pre-namespace form, kept working
#include <unbolt/assets/Assemblies.h>
#include <unbolt/assets/Scenarios.h>
#include <unbolt/core/Problem.h>
#include <unbolt/planners/MabRrt.h>
#include <unbolt/registry/ConfigurePlanner.h>
#include <unbolt/sequence/SequencePlanner.h>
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
    auto own = std::make_shared<unbolt::planners::MabRrt>(problem.si);
    unbolt::configurePlanner(*own, problem);
    const bool configured = own->getSceneScale() == problem.scale && own->getContactLength() == problem.tolerance;
    std::printf("socket: start %s, %zu of %zu planners created, own MabRrt %s\n", startValid ? "valid" : "INVALID",
                created, unbolt::plannerRegistry().names().size(), configured ? "configured" : "NOT configured");
    const auto stack = unbolt::assets::makeAssembly("stack-3");
    const unbolt::sequence::SequenceResult taken =
        unbolt::sequence::planSequence(unbolt::sequence::prepareAssembly(stack.scene), {});
    std::printf("stack-3: %s, %zu steps\n", taken.success ? "disassembled" : "NOT disassembled", taken.steps.size());
    return startValid && configured && created == unbolt::plannerRegistry().names().size() && created > 1 &&
                   taken.success && taken.steps.size() == 2
               ? 0
               : 1;
}
