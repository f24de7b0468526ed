#pragma once

#include <string>

#include <ompl/base/PlannerData.h>
#include <ompl/base/StateSpace.h>

namespace unbolt::planners {

/// 64-bit FNV-1a over a planner's tree: every vertex's state (in order) and every vertex's sorted edges, as 16
/// hex digits. Two runs with equal fingerprints grew the same tree (result.json's tree.fingerprint; the
/// determinism and record tests compare them).
std::string treeFingerprint(const ompl::base::PlannerData& data, const ompl::base::StateSpacePtr& space);

}  // namespace unbolt::planners
