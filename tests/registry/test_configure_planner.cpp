// configurePlanner (registry/ConfigurePlanner.h): a MabRrt of one's own, configured for a problem, is the
// registry's `mabrrt`, the planner `unbolt plan` and `unbolt bench` run: the same parameters and, from the same
// seed, the same tree.
#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/RandomNumbers.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "assets/Scenarios.h"
#include "core/Problem.h"
#include "planners/MabRrt.h"
#include "registry/ConfigurePlanner.h"
#include "registry/PlannerRegistry.h"

namespace unbolt {
namespace {

std::map<std::string, std::string> paramsOf(const ompl::base::Planner& planner) {
    std::map<std::string, std::string> params;
    planner.params().getParams(params);
    return params;
}

/// A built-in scenario's problem as `plan` builds it (SE(3) where the scenario allows rotation).
ExtractionProblem problemOf(const std::string& scenario) {
    const auto s = assets::makeScenario(scenario);
    ProblemOptions options;
    options.rotation = s.scene->rotationAllowed;
    return makeProblem(s.scene, options);
}

/// The tree a planner grows on a fresh problem from OMPL seed 5 (set before the problem is built, as `plan`
/// does): every vertex's state, in order. `make` builds the planner for the problem.
template <typename Make>
std::vector<std::vector<double>> treeOf(const std::string& scenario, Make make) {
    ompl::RNG::setSeed(5);
    const ExtractionProblem problem = problemOf(scenario);
    const ompl::base::PlannerPtr planner = make(problem);
    planner->setProblemDefinition(problem.pdef);
    planner->setup();
    EXPECT_EQ(planner->solve(ompl::base::timedPlannerTerminationCondition(60.0)),
              ompl::base::PlannerStatus::EXACT_SOLUTION)
        << scenario;
    ompl::base::PlannerData data(problem.si);
    planner->getPlannerData(data);
    std::vector<std::vector<double>> states(data.numVertices());
    for (unsigned int v = 0; v < data.numVertices(); ++v)
        problem.si->getStateSpace()->copyToReals(states[v], data.getVertex(v).getState());
    return states;
}

class ConfigurePlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(ConfigurePlanner, MakeSharedPlusConfigurePlannerIsTheRegistrysMabrrt) {
    const ExtractionProblem problem = problemOf(GetParam());
    EXPECT_EQ(problem.rotation, GetParam() == "key-lock");
    const auto registered = plannerRegistry().create("mabrrt", PlannerContext{problem.si, problem.scale, &problem});
    auto own = std::make_shared<planners::MabRrt>(problem.si);
    configurePlanner(*own, problem);
    EXPECT_EQ(paramsOf(*own), paramsOf(*registered));
    EXPECT_EQ(own->getSceneScale(), problem.scale);
    EXPECT_EQ(own->getContactLength(), problem.tolerance);
    EXPECT_EQ(own->getTurnRadius(), problem.scene->movingRadius());
    // Without it, a MabRrt is not the benchmarked planner.
    EXPECT_NE(paramsOf(*std::make_shared<planners::MabRrt>(problem.si)), paramsOf(*registered));

    // The probe directions (the scene's face normals) are no parameter: the trees show them.
    const auto byRegistry = treeOf(GetParam(), [](const ExtractionProblem& p) {
        return plannerRegistry().create("mabrrt", PlannerContext{p.si, p.scale, &p});
    });
    const auto byHand = treeOf(GetParam(), [](const ExtractionProblem& p) {
        auto planner = std::make_shared<planners::MabRrt>(p.si);
        configurePlanner(*planner, p);
        return ompl::base::PlannerPtr(planner);
    });
    EXPECT_GE(byRegistry.size(), 2u);
    EXPECT_EQ(byHand, byRegistry);
}

// A straight pull (R^3) and a part that must turn (SE(3): the turn radius matters).
INSTANTIATE_TEST_SUITE_P(Builtins, ConfigurePlanner, ::testing::Values("t-bolt", "key-lock"),
                         [](const auto& info) { return info.param == "t-bolt" ? "t_bolt" : "key_lock"; });

TEST(FaceNormalAxes, OneAxisPerDirectionLargestAreaFirst) {
    const auto scenario = assets::makeScenario("t-bolt");
    const auto axes = faceNormalAxes(*scenario.scene);
    ASSERT_GE(axes.size(), 3u);
    for (std::size_t i = 0; i < axes.size(); ++i) {
        EXPECT_NEAR(axes[i].norm(), 1.0, 1e-12);
        for (std::size_t j = 0; j < i; ++j) EXPECT_LE(std::abs(axes[i].dot(axes[j])), 0.95) << i << " " << j;
    }
}

}  // namespace
}  // namespace unbolt
