#include "cli/Arguments.h"

#include <cmath>

#include "cli/OptionValues.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/io/NumberText.h"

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
        if (!spec) throw InputError("unknown option --" + core::excerpt(name, 40) + " (see --help)");
        std::string v;
        if (spec->takes_value) {
            if (inline_value) {
                v = *inline_value;
            } else if (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0) {
                v = args[++i];  // a value may start with '-' (negative numbers), not "--"
            } else {
                throw InputError("option --" + name + " needs a value");
            }
            checkOptionValue(name, v);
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
    if (auto v = value(name)) return static_cast<int>(parseWhole(*v, "--" + name, -1000000000, 1000000000));
    return fallback;
}

std::string quoted(const std::string& text) {
    // Built with append(): GCC 12 -O3 warns falsely (-Wrestrict) on "'" + string.
    std::string q(1, '\'');
    return q.append(core::excerpt(text)).append(1, '\'');
}

double parseNumber(const std::string& text, const std::string& what) {
    if (text.empty()) throw InputError(what + ": empty value, expected a number");
    if (auto v = core::parseNumberText(text)) return *v;
    throw InputError(what + ": " + quoted(text) +
                     " is not a finite decimal number (e.g. 12, -0.5, 2.5e-3)");
}

long long parseWhole(const std::string& text, const std::string& what, long long lo, long long hi) {
    const double v = parseNumber(text, what);
    if (v != std::floor(v))
        throw InputError(what + ": " + quoted(text) + " is not a whole number");
    if (v < static_cast<double>(lo) || v > static_cast<double>(hi))
        throw InputError(what + ": " + quoted(text) + " must be between " + std::to_string(lo) +
                         " and " + std::to_string(hi));
    return static_cast<long long>(v);
}

std::pair<int, int> parseSize(const std::string& text, const std::string& what) {
    const auto x = text.find('x');
    if (x == std::string::npos)
        throw InputError(what + ": " + quoted(text) + " is not WIDTHxHEIGHT (e.g. 800x600)");
    const auto w = parseWhole(text.substr(0, x), what + " width", 1, 16384);
    const auto h = parseWhole(text.substr(x + 1), what + " height", 1, 16384);
    return {static_cast<int>(w), static_cast<int>(h)};
}

std::pair<std::string, double> parseAssignment(const std::string& text, const std::string& what) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
        throw InputError(what + ": " + quoted(text) + " is not NAME=VALUE");
    const std::string name = text.substr(0, eq);
    return {name, parseNumber(text.substr(eq + 1), what + " " + core::excerpt(name, 40))};
}

std::pair<double, double> parseRange(const std::string& text, const std::string& what) {
    // The first ':' after position 0 separates, so "-20:20" works.
    const auto colon = text.find(':', 1);
    if (colon == std::string::npos) throw InputError(what + ": " + quoted(text) + " is not LOW:HIGH");
    const double lo = parseNumber(text.substr(0, colon), what + " low");
    const double hi = parseNumber(text.substr(colon + 1), what + " high");
    if (!(lo < hi)) throw InputError(what + ": " + quoted(text) + " needs LOW < HIGH");
    return {lo, hi};
}

}  // namespace spinscape::app
