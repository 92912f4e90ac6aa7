#pragma once
// Parsing of `--name value`, `--name=value`, repeated `--set k=v` and flags, with errors
// (core::InputError) that name the option and the offending text. Every value is checked
// when it is parsed (OptionValues.h: one grammar per option name, shared by all commands),
// so a bad value is refused even when the command would not have read it.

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
    /// Parses args against specs; unknown options, missing or malformed values throw
    /// InputError. Words that are not options are collected as positionals.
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

/// `--allow-large`: lifts the work limits (core/WorkLimit.h) for the commands that have them.
inline const OptionSpec kAllowLargeSpec{"allow-large", false};

/// A finite double in the one number grammar (core/io/NumberText.h), or InputError
/// "<what>: '<text>' is not a number ...".
double parseNumber(const std::string& text, const std::string& what);
/// A whole number in [lo, hi].
long long parseWhole(const std::string& text, const std::string& what, long long lo, long long hi);
/// "800x600" -> (800, 600); both whole numbers in [1, 16384].
std::pair<int, int> parseSize(const std::string& text, const std::string& what);
/// "name=value" -> (name, value) with value a number.
std::pair<std::string, double> parseAssignment(const std::string& text, const std::string& what);
/// "lo:hi" -> (lo, hi) with lo < hi.
std::pair<double, double> parseRange(const std::string& text, const std::string& what);
/// The user's text for an error message, quoted and cut to a readable length.
std::string quoted(const std::string& text);

}  // namespace spinscape::app
