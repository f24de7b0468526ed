#include "registry/PlannerRegistry.h"

#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "baselines/BkRrt.h"
#include "baselines/DisassemblyBfs.h"
#include "baselines/FclReference.h"
#include "baselines/MateVecTrrt.h"
#include "baselines/SamplerRrt.h"
#include "core/Errors.h"
#include "core/PoseGoal.h"
#include "core/Problem.h"
#include "planners/MabRrt.h"
#include "registry/ConfigurePlanner.h"

namespace unbolt {

void PlannerRegistry::add(PlannerEntry entry) { entries_.push_back(std::move(entry)); }

const PlannerEntry* PlannerRegistry::find(const std::string& name) const {
    for (const auto& e : entries_)
        if (e.name == name) return &e;
    return nullptr;
}

std::vector<std::string> PlannerRegistry::names() const {
    std::vector<std::string> out;
    for (const auto& e : entries_) out.push_back(e.name);
    return out;
}

ompl::base::PlannerPtr PlannerRegistry::create(const std::string& name, const PlannerContext& context) const {
    const PlannerEntry* entry = find(name);
    if (!entry) {
        std::string known;
        for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
        throw InputError("--planner " + name, "unknown planner", "known planners: " + known);
    }
    if (entry->needsScene && !context.problem)
        throw InputError("--planner " + name, "needs a 3-D assembly (it uses the scene's geometry)",
                         "plan on --scenario or --assembly");
    ompl::base::PlannerPtr planner = entry->make(context);
    if (context.problem) takeGoalPose(*planner, *context.problem);  // goal_bias for a goal pose
    return planner;
}

namespace {
PlannerRegistry makeRegistry() {
    PlannerRegistry r;
    r.add({"mabrrt", "scale-invariant MAB-RRT with probes along the escape axis and re-anchoring (fastest)",
           [](const PlannerContext& c) {
               auto p = std::make_shared<planners::MabRrt>(c.si);
               if (c.problem)
                   configurePlanner(*p, *c.problem);
               else
                   p->setSceneScale(c.sceneScale);
               if (c.timeLimit > 0.0) p->setTimeLimit(c.timeLimit);  // the phases' share is of it (phase_share)
               return ompl::base::PlannerPtr(p);
           }});
    r.add({"mabrrt-paper", "scale-invariant MAB-RRT exactly as published (Alg. 1-3, the paper's parameters)",
           [](const PlannerContext& c) {
               auto p = std::make_shared<planners::MabRrt>(c.si, planners::MabRrtParams::paper(), "MabRrtPaper");
               p->setSceneScale(c.sceneScale);
               return ompl::base::PlannerPtr(p);
           }});
    r.add({"rrt", "OMPL RRT, uniform sampling", [](const PlannerContext& c) {
               return ompl::base::PlannerPtr(std::make_shared<ompl::geometric::RRT>(c.si));
           }});
    r.add({"rrtconnect", "OMPL RRT-Connect", [](const PlannerContext& c) {
               return ompl::base::PlannerPtr(std::make_shared<ompl::geometric::RRTConnect>(c.si));
           }});
    r.add({"kpiece", "OMPL KPIECE1", [](const PlannerContext& c) {
               return ompl::base::PlannerPtr(std::make_shared<ompl::geometric::KPIECE1>(c.si));
           }});
    r.add({"bitrrt", "OMPL BiTRRT", [](const PlannerContext& c) {
               return ompl::base::PlannerPtr(std::make_shared<ompl::geometric::BiTRRT>(c.si));
           }});
    // Geometric baselines of issue 5 (Assemble-Them-All's definitions).
    for (auto [name, kind] : {std::pair{"rrt-bridge", baselines::ValidSamplerKind::Bridge},
                              std::pair{"rrt-gaussian", baselines::ValidSamplerKind::Gaussian},
                              std::pair{"rrt-obstacle", baselines::ValidSamplerKind::ObstacleBased}}) {
        r.add({name, std::string("OMPL RRT fed by OMPL's ") + baselines::toString(kind) + " valid-state sampler",
               [kind = kind](const PlannerContext& c) {
                   return ompl::base::PlannerPtr(std::make_shared<baselines::SamplerRrt>(c.si, kind));
               }});
    }
    r.add({"matevec-trrt", "mating-vector probes, then a targetless RRT (Assemble-Them-All)",
           [](const PlannerContext& c) {
               return ompl::base::PlannerPtr(std::make_shared<baselines::MateVecTrrt>(c.si, c.problem->scene));
           },
           /*needsScene=*/true});
    // Physics baselines of issue 6 (Bullet simulation, Assemble-Them-All's definitions).
    r.add({"bk-rrt", "BK-RRT: RRT whose extension is a simulated push (Bullet)",
           [](const PlannerContext& c) {
               return ompl::base::PlannerPtr(std::make_shared<baselines::BkRrt>(c.si, *c.problem));
           },
           /*needsScene=*/true});
    r.add({"bfs", "disassembly BFS over simulated axis pushes (Assemble-Them-All)",
           [](const PlannerContext& c) {
               return ompl::base::PlannerPtr(std::make_shared<baselines::DisassemblyBfs>(c.si, *c.problem));
           },
           /*needsScene=*/true});
    // The reference users pick instead: OMPL.app's setup (FCL discrete mesh-mesh check of the original triangles).
    for (auto [name, kind, what] : {std::tuple{"bkpiece-fcl", baselines::FclPlannerKind::Bkpiece, "BKPIECE1"},
                                    std::tuple{"rrtconnect-fcl", baselines::FclPlannerKind::RrtConnect, "RRT-Connect"}}) {
        r.add({name,
               std::string("OMPL ") + what + " on FCL's discrete mesh-mesh check of the triangles at OMPL's default "
                                            "resolution (OMPL.app's setup)",
               [kind = kind](const PlannerContext& c) {
                   return ompl::base::PlannerPtr(std::make_shared<baselines::FclReferencePlanner>(c.si, *c.problem, kind));
               },
               /*needsScene=*/true});
    }
    return r;
}
}  // namespace

const PlannerRegistry& plannerRegistry() {
    static const PlannerRegistry registry = makeRegistry();
    return registry;
}

}  // namespace unbolt
