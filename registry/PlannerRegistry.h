#pragma once
// One registry of planners by name (name -> factory), used by the CLI, the benchmark, Python and the tests.
// Adding a planner means adding one entry in PlannerRegistry.cpp. Its `mabrrt` is make_shared<MabRrt>(si) plus
// configurePlanner (registry/ConfigurePlanner.h).
#include <ompl/base/Planner.h>

#include <functional>
#include <string>
#include <vector>

namespace unbolt {

struct ExtractionProblem;

/// What a factory may use. `problem` is null for plain OMPL problems (2-D maps, analytic tests);
/// scene-aware planners (MateVec-TRRT, physics planners) then refuse with an InputError.
struct PlannerContext {
    ompl::base::SpaceInformationPtr si;
    double sceneScale = 1.0;  ///< L: every default length of a planner is a fraction of it
    const ExtractionProblem* problem = nullptr;
    double timeLimit = 0.0;  ///< the run's time limit (s), 0 = not known; mabrrt's phase budget is a share of it
};

using PlannerFactory = std::function<ompl::base::PlannerPtr(const PlannerContext&)>;

struct PlannerEntry {
    std::string name;
    std::string description;
    PlannerFactory make;
    bool needsScene = false;
};

class PlannerRegistry {
public:
    void add(PlannerEntry entry);
    const PlannerEntry* find(const std::string& name) const;
    /// Creates a planner; throws InputError naming the known planners for an unknown name.
    ompl::base::PlannerPtr create(const std::string& name, const PlannerContext& context) const;
    std::vector<std::string> names() const;
    const std::vector<PlannerEntry>& entries() const { return entries_; }

private:
    std::vector<PlannerEntry> entries_;
};

/// Every planner unbolt ships: mabrrt and the baselines.
const PlannerRegistry& plannerRegistry();

}  // namespace unbolt
