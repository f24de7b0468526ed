// Everything generated from the parameter table (planners/mabrrt/ParamTable.h): paper(), the declareParam
// calls, the range checks and the Markdown reference.
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <ompl/base/GenericParam.h>

#include "planners/MabRrtParams.h"

namespace unbolt::planners {

namespace {
std::string text(bool v) { return v ? "1" : "0"; }
std::string text(unsigned int v) { return std::to_string(v); }
std::string text(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.10g", v);
    return buffer;
}
const char* typeName(bool) { return "bool"; }
const char* typeName(unsigned int) { return "unsigned int"; }
const char* typeName(double) { return "double"; }

std::string rangeText(const ParamRange& r, const std::string& type) {
    if (type == "bool") return "0 or 1";
    const std::string lo = text(r.lo);
    if (r.hi == HUGE_VAL) return (r.lowerOpen ? "> " : ">= ") + lo;
    return std::string(r.lowerOpen ? "(" : "[") + lo + ", " + text(r.hi) + "]";
}

/// OMPL's range suggestion ("lo:step:hi", "0,1"), for tools that offer a parameter's values.
std::string suggestion(const ParamRange& r, const std::string& type) {
    if (type == "bool") return "0,1";
    if (r.hi == HUGE_VAL) return "";
    const double step = type == "unsigned int" ? 1.0 : (r.hi - r.lo) / 100.0;
    return text(r.lo) + ":" + text(step) + ":" + text(r.hi);
}

void check(const std::string& name, double value, const ParamRange& range, const std::string& type) {
    if (!range.contains(value))
        throw std::invalid_argument("parameter " + name + " = " + text(value) + " is outside its range " +
                                    rangeText(range, type));
}
}  // namespace

MabRrtParams MabRrtParams::paper() {
    MabRrtParams p;
#define UNBOLT_MABRRT_PAPER(type, name, accessor, field, value, paperValue, range, group, doc) p.field = paperValue;
    UNBOLT_MABRRT_PARAMS(UNBOLT_MABRRT_PAPER)
#undef UNBOLT_MABRRT_PAPER
    return p;
}

ScaleSearchParams MabRrtParams::search() const {
    ScaleSearchParams s;
    s.batchSize = batchSize;
    s.growth = growth;
    s.shrink = shrink;
    s.maxSteps = maxSteps;
    s.alphaMin = alphaMin;
    s.alphaMax = alphaMax;
    s.fiboJitter = fiboJitter;
    s.minValidSamples = burnInMinSamples;
    return s;
}

std::vector<MabRrtParamInfo> mabRrtParamTable() {
    std::vector<MabRrtParamInfo> rows;
    const MabRrtParams best, paper = MabRrtParams::paper();
#define UNBOLT_MABRRT_INFO(type, name, accessor, field, value, paperValue, range, group, doc) \
    rows.push_back({name, typeName(best.field), group, doc, text(best.field), text(paper.field), range});
    UNBOLT_MABRRT_PARAMS(UNBOLT_MABRRT_INFO)
#undef UNBOLT_MABRRT_INFO
    return rows;
}

void declareMabRrtParams(ompl::base::ParamSet& set, MabRrtParams& p) {
#define UNBOLT_MABRRT_DECLARE(type, name, accessor, field, value, paperValue, range, group, doc)           \
    set.declareParam<type>(name, [&p](type v) { p.field = v; }, [&p] { return p.field; });                 \
    if (!suggestion(range, typeName(p.field)).empty())                                                      \
        set.getParam(name)->setRangeSuggestion(suggestion(range, typeName(p.field)));
    UNBOLT_MABRRT_PARAMS(UNBOLT_MABRRT_DECLARE)
#undef UNBOLT_MABRRT_DECLARE
}

void validateMabRrtParams(const MabRrtParams& p) {
#define UNBOLT_MABRRT_CHECK(type, name, accessor, field, value, paperValue, range, group, doc) \
    check(name, static_cast<double>(p.field), range, typeName(p.field));
    UNBOLT_MABRRT_PARAMS(UNBOLT_MABRRT_CHECK)
#undef UNBOLT_MABRRT_CHECK
    if (p.alphaMin > p.alphaMax)
        throw std::invalid_argument("parameters alpha_min = " + text(p.alphaMin) + " and alpha_max = " +
                                    text(p.alphaMax) + ": need alpha_min <= alpha_max");
    if (p.rminFraction > p.rmaxFraction)
        throw std::invalid_argument("parameters rmin_fraction = " + text(p.rminFraction) + " and rmax_fraction = " +
                                    text(p.rmaxFraction) + ": need rmin_fraction <= rmax_fraction");
    if (p.angularRmin > p.angularRmax)
        throw std::invalid_argument("parameters angular_rmin = " + text(p.angularRmin) + " and angular_rmax = " +
                                    text(p.angularRmax) + ": need angular_rmin <= angular_rmax");
}

std::string mabRrtParameterReference() {
    std::ostringstream md;
    md << "# MabRrt parameters\n\n"
          "Generated from planners/mabrrt/ParamTable.h (`unbolt_parameter_reference > docs/parameters.md`; a test\n"
          "fails when this file differs from the table). Each is an OMPL parameter of the planner\n"
          "(`planner->params().setParam(name, value)`), logged by OMPL's Benchmark. \"x L\": a fraction of the\n"
          "scene scale L. `mabrrt` uses the default column, `mabrrt-paper` the paper column. A value outside its\n"
          "range makes `setup()` throw, naming the parameter and the range.\n";
    std::string group;
    for (const MabRrtParamInfo& row : mabRrtParamTable()) {
        if (row.group != group) {
            group = row.group;
            md << "\n## " << group << "\n\n| name | type | default | paper | range | meaning |\n"
               << "| --- | --- | --- | --- | --- | --- |\n";
        }
        md << "| `" << row.name << "` | " << row.type << " | " << row.defaultValue << " | " << row.paperValue << " | "
           << rangeText(row.range, row.type) << " | " << row.doc << " |\n";
    }
    return md.str();
}

}  // namespace unbolt::planners
