#pragma once
// Typed errors of unbolt. A user-facing error names where (file, argument), what is wrong, and what to do.
#include <stdexcept>
#include <string>

namespace unbolt {

/// Bad input: a file, folder, argument or setting that cannot be used. The CLI maps it to exit code 2.
class InputError : public std::runtime_error {
public:
    /// `where`: file, folder or argument; `what`: what is wrong; `todo`: what the user can do about it.
    InputError(const std::string& where, const std::string& what, const std::string& todo = {})
        : std::runtime_error(where + ": " + what + (todo.empty() ? std::string() : "; " + todo)),
          where_(where) {}
    const std::string& where() const { return where_; }

private:
    std::string where_;
};

}  // namespace unbolt
