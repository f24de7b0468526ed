#pragma once

#include <string>
#include <vector>

#include "planners/ScaleSearch.h"
#include "planners/mabrrt/ParamTable.h"

namespace ompl::base {
class ParamSet;
}

namespace unbolt::planners {

/// Every MabRrt parameter, one field per row of planners/mabrrt/ParamTable.h (name, default, range, doc; the
/// reference is docs/parameters.md). The default-constructed value is `mabrrt`; paper() is `mabrrt-paper`.
struct MabRrtParams {
#define UNBOLT_MABRRT_FIELD(type, name, accessor, field, value, paperValue, range, group, doc) type field{value};
    UNBOLT_MABRRT_PARAMS(UNBOLT_MABRRT_FIELD)
#undef UNBOLT_MABRRT_FIELD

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
