#include "cli/Arguments.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "spinscape/core/Error.h"

namespace spinscape::app {

using core::InputError;

Arguments::Arguments(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs,
                     const std::string& command)
    : command_(command) {
    auto findSpec = [&](const std::string& name) -> const OptionSpec* {
        for (const auto& s : specs)
            if (s.name == name) return &s;
        return nullptr;
    };
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& word = args[i];
        if (word.rfind("--", 0) != 0 || word.size() == 2) {
            positionals_.push_back(word);
            continue;
        }
        std::string name = word.substr(2);
        std::optional<std::string> inline_value;
        if (auto eq = name.find('='); eq != std::string::npos) {
            inline_value = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        const OptionSpec* spec = findSpec(name);
        if (!spec) throw InputError("unknown option --" + name + " (see --help)");
        std::string v;
        if (spec->takes_value) {
            if (inline_value) {
                v = *inline_value;
            } else if (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0) {
                v = args[++i];  // a value may start with '-' (negative numbers), not "--"
            } else {
                throw InputError("option --" + name + " needs a value");
            }
        } else if (inline_value) {
            throw InputError("option --" + name + " takes no value");
        }
        auto& slot = values_[name];
        if (!slot.empty() && !spec->repeatable)
            throw InputError("option --" + name + " given more than once");
        slot.push_back(v);
    }
}

bool Arguments::has(const std::string& name) const { return values_.count(name) > 0; }

std::optional<std::string> Arguments::value(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    return it->second.back();
}

std::string Arguments::required(const std::string& name) const {
    if (auto v = value(name)) return *v;
    throw InputError("option --" + name + " is required");
}

std::vector<std::string> Arguments::values(const std::string& name) const {
    auto it = values_.find(name);
    return it == values_.end() ? std::vector<std::string>{} : it->second;
}

double Arguments::number(const std::string& name, double fallback) const {
    return optionalNumber(name).value_or(fallback);
}

std::optional<double> Arguments::optionalNumber(const std::string& name) const {
    if (auto v = value(name)) return parseNumber(*v, "--" + name);
    return std::nullopt;
}

int Arguments::integer(const std::string& name, int fallback) const {
    auto v = optionalNumber(name);
    if (!v) return fallback;
    if (*v != std::floor(*v) || std::abs(*v) > 1e9)
        throw InputError("--" + name + ": '" + *value(name) + "' is not an integer");
    return static_cast<int>(*v);
}

double parseNumber(const std::string& text, const std::string& what) {
    if (text.empty()) throw InputError(what + ": empty value, expected a number");
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v))
        throw InputError(what + ": '" + text + "' is not a finite number");
    return v;
}

std::pair<int, int> parseSize(const std::string& text, const std::string& what) {
    const auto x = text.find('x');
    if (x == std::string::npos)
        throw InputError(what + ": '" + text + "' is not WIDTHxHEIGHT (e.g. 800x600)");
    const double w = parseNumber(text.substr(0, x), what + " width");
    const double h = parseNumber(text.substr(x + 1), what + " height");
    auto valid = [](double v) { return v >= 1 && v <= 16384 && v == std::floor(v); };
    if (!valid(w) || !valid(h))
        throw InputError(what + ": '" + text + "' must be whole pixels between 1 and 16384");
    return {static_cast<int>(w), static_cast<int>(h)};
}

std::pair<std::string, double> parseAssignment(const std::string& text, const std::string& what) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
        throw InputError(what + ": '" + text + "' is not NAME=VALUE");
    return {text.substr(0, eq), parseNumber(text.substr(eq + 1), what + " " + text.substr(0, eq))};
}

std::pair<double, double> parseRange(const std::string& text, const std::string& what) {
    // The first ':' after position 0 separates, so "-20:20" works.
    const auto colon = text.find(':', 1);
    if (colon == std::string::npos) throw InputError(what + ": '" + text + "' is not LOW:HIGH");
    const double lo = parseNumber(text.substr(0, colon), what + " low");
    const double hi = parseNumber(text.substr(colon + 1), what + " high");
    if (!(lo < hi)) throw InputError(what + ": '" + text + "' needs LOW < HIGH");
    return {lo, hi};
}

}  // namespace spinscape::app
