#pragma once
// Planner parameters set by name (`plan --param NAME=VALUE`, Python's params={...}): through the planner's OMPL
// ParamSet, so any registered planner takes them, and strictly: an unknown name or a value the planner cannot
// take is an InputError, never a silent default.
#include <ompl/base/Planner.h>

#include <map>
#include <string>
#include <vector>

namespace unbolt {

/// Parameter name -> value as text, e.g. {"delta": "2"}.
using PlannerParams = std::map<std::string, std::string>;

/// Parses NAME=VALUE items; InputError("--param ITEM") for an item without a name or "=", or a name given twice.
PlannerParams parsePlannerParams(const std::vector<std::string>& items);

/// Sets each of `params` on `planner` (registered as `plannerName`, for the messages). InputError("--param NAME")
/// when the planner declares no such parameter (listing the ones it declares), or when it refuses the value or
/// would read it as another one (2.5 for a whole number, -1 for an unsigned one, "1x"), naming the declared range.
void setPlannerParams(ompl::base::Planner& planner, const std::string& plannerName, const PlannerParams& params);

/// The parameter names `planner` declares, sorted, comma-separated.
std::string parameterNames(const ompl::base::Planner& planner);

}  // namespace unbolt
