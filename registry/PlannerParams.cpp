#include "registry/PlannerParams.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/Errors.h"

namespace unbolt {

namespace {

/// `text` as a number (the whole text, finite), or as true/false; false when it is neither.
bool readNumber(const std::string& text, double* value) {
    if (text == "true" || text == "false") {
        *value = text == "true" ? 1.0 : 0.0;
        return true;
    }
    char* end = nullptr;
    *value = std::strtod(text.c_str(), &end);
    return !text.empty() && *end == '\0' && std::isfinite(*value);
}

/// "; its range is LO to HI (step S)", "; its values are A, B" or nothing, from OMPL's range suggestion.
std::string rangeText(const std::string& suggestion) {
    if (suggestion.empty()) return {};
    const auto first = suggestion.find(':'), last = suggestion.rfind(':');
    if (first != std::string::npos && first != last)
        return "; its range is " + suggestion.substr(0, first) + " to " + suggestion.substr(last + 1) + " (step " +
               suggestion.substr(first + 1, last - first - 1) + ")";
    return "; its values are " + suggestion;
}

/// True when `readBack` (the parameter's value after setting it) is what `given` asked for. OMPL prints a
/// floating-point parameter with six decimals, so only whole-number and boolean ones (no '.') are compared.
bool readsBackAsGiven(double given, const std::string& readBack) {
    if (readBack.find_first_of(".eEn") != std::string::npos) return true;
    double got = 0.0;
    return readNumber(readBack, &got) && got == given;
}

}  // namespace

PlannerParams parsePlannerParams(const std::vector<std::string>& items) {
    PlannerParams params;
    for (const auto& item : items) {
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError("--param " + item, "expects NAME=VALUE", "e.g. --param delta=2");
        const std::string name = item.substr(0, eq);
        if (params.count(name)) throw InputError("--param " + name, "given twice");
        params[name] = item.substr(eq + 1);
    }
    return params;
}

std::string parameterNames(const ompl::base::Planner& planner) {
    std::vector<std::string> names;
    planner.params().getParamNames(names);
    std::sort(names.begin(), names.end());
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out.empty() ? "none" : out;
}

void setPlannerParams(ompl::base::Planner& planner, const std::string& plannerName, const PlannerParams& params) {
    for (const auto& [name, value] : params) {
        if (!planner.params().hasParam(name))
            throw InputError("--param " + name, "planner " + plannerName + " has no parameter \"" + name + "\"",
                             "its parameters: " + parameterNames(planner));
        const auto& param = planner.params().getParam(name);
        const std::string refused = "planner " + plannerName + " cannot take \"" + value + "\" for " + name;
        double given = 0.0;
        bool taken = readNumber(value, &given);
        try {
            taken = taken && param->setValue(value) && readsBackAsGiven(given, param->getValue());
        } catch (const std::exception&) {  // OMPL's conversions throw std::out_of_range past the type's range
            taken = false;
        }
        if (!taken)
            throw InputError("--param " + name + "=" + value, refused + rangeText(param->getRangeSuggestion()),
                             "give a value of the parameter's type");
    }
}

}  // namespace unbolt
