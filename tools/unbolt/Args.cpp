#include "tools/unbolt/Args.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/Errors.h"

namespace unbolt::cli {

std::string shortNumber(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
}

std::string readableSeconds(double seconds) {
    char buf[48];
    if (seconds >= 0.1)
        std::snprintf(buf, sizeof buf, "%.3f s", seconds);
    else if (seconds >= 1e-3)
        std::snprintf(buf, sizeof buf, "%.3g ms", seconds * 1e3);
    else
        std::snprintf(buf, sizeof buf, "%.3g us", seconds * 1e6);
    return buf;
}

Args::Args(const std::vector<std::string>& argv, const std::set<std::string>& valued,
           const std::set<std::string>& flags, const std::set<std::string>& repeated) {
    for (std::size_t i = 0; i < argv.size(); ++i) {
        const std::string& a = argv[i];
        if (a == "--help" || a == "-h") {
            help_ = true;
            continue;
        }
        if (a.rfind("--", 0) != 0) throw InputError(a, "unexpected argument", "options start with --; see --help");
        std::string name = a.substr(2), value;
        const auto eq = name.find('=');
        const bool inlineValue = eq != std::string::npos;
        if (inlineValue) {
            value = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        if (flags.count(name)) {
            if (inlineValue) throw InputError("--" + name, "takes no value");
            flagsSet_.insert(name);
        } else if (valued.count(name) || repeated.count(name)) {
            if (!inlineValue) {
                if (i + 1 >= argv.size() || argv[i + 1].rfind("--", 0) == 0)
                    throw InputError("--" + name, "needs a value", "see --help");
                value = argv[++i];
            }
            if (repeated.count(name)) {
                repeated_[name].push_back(value);
                continue;
            }
            if (values_.count(name)) throw InputError("--" + name, "given twice");
            values_[name] = value;
        } else {
            throw InputError("--" + name, "unknown option", "see --help for the options of this command");
        }
    }
}

std::optional<std::string> Args::get(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    return it->second;
}

std::string Args::get(const std::string& name, const std::string& fallback) const {
    return get(name).value_or(fallback);
}

std::vector<std::string> Args::all(const std::string& name) const {
    auto it = repeated_.find(name);
    return it == repeated_.end() ? std::vector<std::string>{} : it->second;
}

double Args::number(const std::string& name, double fallback, double lo, double hi) const {
    auto v = get(name);
    if (!v) return fallback;
    char* end = nullptr;
    const double x = std::strtod(v->c_str(), &end);
    if (v->empty() || *end != '\0' || !std::isfinite(x))
        throw InputError("--" + name, "expects a number, got \"" + *v + "\"");
    if (x < lo || x > hi)
        throw InputError("--" + name, "must be in [" + shortNumber(lo) + ", " + shortNumber(hi) + "], got " + *v);
    return x;
}

long Args::integer(const std::string& name, long fallback, long lo, long hi) const {
    auto v = get(name);
    if (!v) return fallback;
    char* end = nullptr;
    const long x = std::strtol(v->c_str(), &end, 10);
    if (v->empty() || *end != '\0') throw InputError("--" + name, "expects a whole number, got \"" + *v + "\"");
    if (x < lo || x > hi)
        throw InputError("--" + name, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + *v);
    return x;
}

}  // namespace unbolt::cli
