#pragma once

#include <string>
#include <vector>

#include "planners/ScaleSearch.h"
#include "planners/mabrrt/ParamTable.h"

namespace ompl::base {
class ParamSet;
}

namespace unbolt::planners {

namespace mabrrt {
// One parameter struct per part, generated from its block of planners/mabrrt/ParamTable.h (field, default).
#define UNBOLT_MABRRT_FIELD(type, name, accessor, field, value, paperValue, range, group, doc) type field{value};
/// The paper's core: Alg. 1 (scale search), Alg. 2 (cylinders), Alg. 3 (bandit, rewards, the RRT).
struct CoreParams {
    UNBOLT_MABRRT_CORE_PARAMS(UNBOLT_MABRRT_FIELD)
};
/// The connect arms (ext/ConnectArm.h).
struct ConnectParams {
    UNBOLT_MABRRT_CONNECT_PARAMS(UNBOLT_MABRRT_FIELD)
};
/// Re-anchoring (ext/Reanchoring.h).
struct ReanchorParams {
    UNBOLT_MABRRT_REANCHOR_PARAMS(UNBOLT_MABRRT_FIELD)
};
/// The axis probes and their slides along contacts (ext/Probes.h).
struct ProbeParams {
    UNBOLT_MABRRT_PROBE_PARAMS(UNBOLT_MABRRT_FIELD)
};
/// Rotation (a space with SO(3)): the angular and joint scale searches, the turn radius, the rotation arm
/// (ext/RotationArm.h).
struct RotationParams {
    UNBOLT_MABRRT_ROTATION_PARAMS(UNBOLT_MABRRT_FIELD)
};
/// The axis probes' turn probes and pivot slides (SE(3), ext/Probes.h).
struct TurnProbeParams {
    UNBOLT_MABRRT_TURN_PROBE_PARAMS(UNBOLT_MABRRT_FIELD)
};
/// The screw probe and the screw walks (SE(3), ext/ScrewWalks.h).
struct ScrewParams {
    UNBOLT_MABRRT_SCREW_PARAMS(UNBOLT_MABRRT_FIELD)
};
/// The turn scan (SE(3), ext/TurnScan.h).
struct TurnScanParams {
    UNBOLT_MABRRT_TURN_SCAN_PARAMS(UNBOLT_MABRRT_FIELD)
};
/// The phase budget: the phases before the RRT loop in a share of the run (mabrrt/PhaseBudget.h).
struct BudgetParams {
    UNBOLT_MABRRT_BUDGET_PARAMS(UNBOLT_MABRRT_FIELD)
};
/// Local scale and direction along the tree (mabrrt/ext/LocalScale.h).
struct LocalScaleParams {
    UNBOLT_MABRRT_LOCAL_PARAMS(UNBOLT_MABRRT_FIELD)
};
#undef UNBOLT_MABRRT_FIELD
}  // namespace mabrrt

/// Every MabRrt parameter: the core's and each extension's struct (one field per row of
/// planners/mabrrt/ParamTable.h: name, default, range, doc; the reference is docs/parameters.md). The
/// default-constructed value is `mabrrt`; paper() is `mabrrt-paper`. An extension reads its own struct (a
/// reference to the planner's, so a setter's value is what it sees).
struct MabRrtParams : mabrrt::CoreParams,
                      mabrrt::ConnectParams,
                      mabrrt::ReanchorParams,
                      mabrrt::ProbeParams,
                      mabrrt::RotationParams,
                      mabrrt::TurnProbeParams,
                      mabrrt::ScrewParams,
                      mabrrt::TurnScanParams,
                      mabrrt::BudgetParams,
                      mabrrt::LocalScaleParams {
    static constexpr unsigned int kFrameWorld = 0;
    static constexpr unsigned int kFrameRandom = 1;
    static constexpr unsigned int kFramePca = 2;
    static constexpr unsigned int kFrameGiven = 3;

    /// The paper's algorithm as published: every row's paper value (Alg. 1 without extra burn-in batches, no
    /// isotropy fallback, three arms, no extension).
    static MabRrtParams paper();
    /// Alg. 1's parameters; its absolute radii r0 / rmin / rmax are the caller's (fractions x L).
    ScaleSearchParams search() const;
};

/// One row of the table, as text (for docs/parameters.md and error messages).
struct MabRrtParamInfo {
    std::string name, type, group, doc, defaultValue, paperValue;
    ParamRange range;
};
std::vector<MabRrtParamInfo> mabRrtParamTable();

/// Declares every parameter in `set` (OMPL's name, setter, getter and range suggestion) on the fields of `p`.
void declareMabRrtParams(ompl::base::ParamSet& set, MabRrtParams& p);
/// Throws std::invalid_argument naming the first parameter outside its range (with the range), or the first
/// pair that contradicts itself (alpha_min > alpha_max, rmin_fraction > rmax_fraction, angular_rmin >
/// angular_rmax).
void validateMabRrtParams(const MabRrtParams& p);
/// The parameter reference (Markdown): docs/parameters.md is this text.
std::string mabRrtParameterReference();

}  // namespace unbolt::planners
