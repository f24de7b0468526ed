#pragma once
// A small, strict command-line parser: --flag, --key value, --key=value; unknown or malformed arguments are
// errors (InputError naming the argument), so the CLI exits 2 with a message that says what was wrong.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace unbolt::cli {

/// A number as a user writes it (%g): 0.001, 1e+07, 100, 2.5.
std::string shortNumber(double x);
/// A duration as a user reads it: "1.234 s" from 0.1 s on, else "45 ms", "1.5 ms", "45 us".
std::string readableSeconds(double seconds);

class Args {
public:
    /// `valued`: options that take a value; `flags`: options that do not; `repeated`: valued options that may be
    /// given more than once (all(name) lists their values in order).
    Args(const std::vector<std::string>& argv, const std::set<std::string>& valued, const std::set<std::string>& flags,
         const std::set<std::string>& repeated = {});

    bool has(const std::string& name) const {
        return values_.count(name) || flagsSet_.count(name) || repeated_.count(name);
    }
    bool flag(const std::string& name) const { return flagsSet_.count(name) > 0; }
    std::optional<std::string> get(const std::string& name) const;
    std::string get(const std::string& name, const std::string& fallback) const;
    /// Every value of a repeated option, in the order given.
    std::vector<std::string> all(const std::string& name) const;
    /// Parses a number; throws InputError("--name", ...) when it is not one or is outside [lo, hi].
    double number(const std::string& name, double fallback, double lo, double hi) const;
    long integer(const std::string& name, long fallback, long lo, long hi) const;
    bool help() const { return help_; }

private:
    std::map<std::string, std::string> values_;
    std::map<std::string, std::vector<std::string>> repeated_;
    std::set<std::string> flagsSet_;
    bool help_ = false;
};

}  // namespace unbolt::cli
