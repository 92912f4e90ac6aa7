#include "cli/OptionValues.h"

#include <functional>
#include <map>

#include "cli/Arguments.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/continuation/ContinuationOptions.h"
#include "spinscape/core/simulation/Integrator.h"
#include "spinscape/core/trim/TrimConditions.h"

namespace spinscape::app {

using core::InputError;

namespace {

using Check = std::function<void(const std::string& value, const std::string& what)>;

Check anyNumber() {
    return [](const std::string& v, const std::string& w) { parseNumber(v, w); };
}
Check positive() {
    return [](const std::string& v, const std::string& w) {
        if (!(parseNumber(v, w) > 0.0)) throw InputError(w + ": " + quoted(v) + " must be > 0");
    };
}
Check nonNegative() {
    return [](const std::string& v, const std::string& w) {
        if (!(parseNumber(v, w) >= 0.0)) throw InputError(w + ": " + quoted(v) + " must be >= 0");
    };
}
Check whole(long long lo, long long hi = 1000000000) {
    return [lo, hi](const std::string& v, const std::string& w) { parseWhole(v, w, lo, hi); };
}
Check size() {
    return [](const std::string& v, const std::string& w) { parseSize(v, w); };
}
Check assignment() {
    return [](const std::string& v, const std::string& w) { parseAssignment(v, w); };
}
// NAME=LO:HI, or NAME alone when `name_only` (the model's range is used).
Check namedRange(bool name_only) {
    return [name_only](const std::string& v, const std::string& w) {
        const auto eq = v.find('=');
        if (eq == 0 || (eq == std::string::npos && !name_only))
            throw InputError(w + ": " + quoted(v) + " is not NAME=LOW:HIGH (e.g. delta_a=-20:20)");
        if (eq != std::string::npos) parseRange(v.substr(eq + 1), w + " " + v.substr(0, eq));
    };
}
// NAME=LO:HI:N with N a whole number of nodes.
Check axis() {
    return [](const std::string& v, const std::string& w) {
        const auto eq = v.find('='), c2 = v.rfind(':');
        if (eq == std::string::npos || eq == 0 || c2 == std::string::npos || c2 < eq)
            throw InputError(w + ": " + quoted(v) + " is not NAME=LO:HI:N");
        parseRange(v.substr(eq + 1, c2 - eq - 1), w);
        parseWhole(v.substr(c2 + 1), w + " N", 1, 100000);
    };
}
Check oneOf(std::vector<std::string> words) {
    return [words](const std::string& v, const std::string& w) {
        std::string list;
        for (const auto& x : words) {
            if (x == v) return;
            list += (list.empty() ? "" : ", ") + x;
        }
        throw InputError(w + ": " + quoted(v) + " is not one of " + list);
    };
}

const std::map<std::string, Check>& checks() {
    static const std::map<std::string, Check> table{
        // time, steps and tolerances
        {"duration", positive()}, {"dt", positive()}, {"output-interval", nonNegative()},
        {"rtol", positive()}, {"atol", positive()}, {"ds", positive()}, {"ds-min", positive()},
        {"ds-max", positive()}, {"distance-tol", positive()}, {"tolerance", nonNegative()},
        // angles and other signed values
        {"gamma", anyNumber()}, {"bank", anyNumber()}, {"roll-rate", anyNumber()},
        {"phi", anyNumber()}, {"theta", anyNumber()}, {"psi", anyNumber()}, {"at", anyNumber()},
        {"load-factor", positive()},
        // counts
        {"threads", whole(1, 1024)}, {"max-steps", whole(1)}, {"starts", whole(1)},
        {"multistart", whole(1)}, {"find-equilibria", whole(1)}, {"steps", whole(1)},
        {"seed", whole(0)}, {"point", whole(0)}, {"index", whole(0)},
        // structured values
        {"size", size()}, {"grid", size()}, {"chunks", size()},
        {"set", assignment()}, {"state", assignment()}, {"perturb", assignment()},
        {"free", namedRange(true)}, {"over", namedRange(false)}, {"first", namedRange(false)},
        {"x", axis()}, {"y", axis()}, {"axis", axis()}, {"chunk-cells", whole(1, 100000000)},
        // choices
        {"method", [](const std::string& v, const std::string& w) { core::continuation::parseContinuationMethod(v, w); }},
        {"detection", [](const std::string& v, const std::string& w) { core::continuation::parseDetectionLevel(v, w); }},
        {"scaling", [](const std::string& v, const std::string& w) { core::continuation::parseScalingMode(v, w); }},
        {"integrator", [](const std::string& v, const std::string& w) { core::parseIntegratorKind(v, w); }},
        {"condition", [](const std::string& v, const std::string& w) {
             if (!core::parseTrimCondition(v))
                 throw InputError(w + ": " + quoted(v) + " is not level, climb, turn, roll or equilibrium");
         }},
        // a start word, or a result FILE[#SELECTOR] / inline JSON read later (docs/pipeline.md)
        {"init", [](const std::string& v, const std::string& w) {
             if (v.find_first_of("./#{") == std::string::npos)
                 oneOf({"trim", "equilibrium", "default", "state", "branch"})(v, w + " (or FILE[#SELECTOR])");
         }},
        {"view", oneOf({"three-quarter", "rear"})},
    };
    return table;
}

}  // namespace

void checkOptionValue(const std::string& name, const std::string& value) {
    const std::string what = "--" + name;
    if (value.empty()) throw InputError(what + ": empty value");
    const auto it = checks().find(name);
    if (it != checks().end()) it->second(value, what);
}

}  // namespace spinscape::app
