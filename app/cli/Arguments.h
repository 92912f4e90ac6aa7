#pragma once
// Parsing of `--name value`, `--name=value`, repeated `--set k=v` and flags, with errors
// (core::InputError) that name the option and the offending text.

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace spinscape::app {

struct OptionSpec {
    std::string name;          ///< without the leading "--"
    bool takes_value = true;
    bool repeatable = false;
};

class Arguments {
public:
    /// Parses args against specs; unknown options and missing values throw InputError.
    /// Words that are not options are collected as positionals.
    Arguments(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs,
              const std::string& command);

    bool has(const std::string& name) const;
    std::optional<std::string> value(const std::string& name) const;
    std::string required(const std::string& name) const;
    std::vector<std::string> values(const std::string& name) const;
    const std::vector<std::string>& positionals() const { return positionals_; }

    /// A finite number; `what` names the option in the error.
    double number(const std::string& name, double fallback) const;
    std::optional<double> optionalNumber(const std::string& name) const;
    int integer(const std::string& name, int fallback) const;

private:
    std::string command_;
    std::map<std::string, std::vector<std::string>> values_;
    std::vector<std::string> positionals_;
};

/// A finite double from text, or InputError "<what>: '<text>' is not a number".
double parseNumber(const std::string& text, const std::string& what);
/// "800x600" -> (800, 600); both in [1, 16384].
std::pair<int, int> parseSize(const std::string& text, const std::string& what);
/// "name=value" -> (name, value) with value a number.
std::pair<std::string, double> parseAssignment(const std::string& text, const std::string& what);
/// "lo:hi" -> (lo, hi) with lo < hi.
std::pair<double, double> parseRange(const std::string& text, const std::string& what);

}  // namespace spinscape::app
