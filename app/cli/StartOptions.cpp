#include "cli/StartOptions.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "cli/ModelOptions.h"
#include "spinscape/core/Error.h"

namespace spinscape::app {

using core::InputError;

namespace {

bool contains(const std::vector<std::string>& names, const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

nlohmann::json internal(const core::Vector& v) {
    nlohmann::json a = nlohmann::json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
    return a;
}

// A point of another formulation gives some states by name but not all (alpha, beta, V but
// not u, v, w): refused, as applying half of it would start from a point nobody named.
void requireEveryState(const core::SelectedPoint& s, const core::DynamicalSystem& system,
                       const std::string& what) {
    std::string missing;
    for (const auto& v : system.states())
        if (!contains(s.from_file, v.name)) missing += (missing.empty() ? "" : ", ") + v.name;
    if (!missing.empty())
        throw InputError(what + ": " + s.where + " gives no " + missing + " of " + system.name() +
                         " (start from a result of the same model and formulation)");
}

}  // namespace

ResultStart startFromResult(const std::string& option, const std::string& reference,
                            const core::DynamicalSystem& system, const core::Vector& state,
                            const core::Vector& parameters,
                            const std::vector<std::string>& assigned) {
    ResultStart r;
    try {
        r.point = core::selectResultPoint(reference, system, state, parameters);
        if (r.point.kind != "state") requireEveryState(r.point, system, r.point.describe());
    } catch (const InputError& e) {
        throw InputError(option + ": " + e.what());
    }
    r.state = r.point.state;
    r.parameters = r.point.parameters;
    nlohmann::json values = nlohmann::json::object();
    const auto source = [&](const std::string& name) {
        return contains(assigned, name)            ? "command line"
               : contains(r.point.from_file, name) ? "start"
                                                   : "default";
    };
    for (std::size_t i = 0; i < system.states().size(); ++i) {
        const std::string& name = system.states()[i].name;
        if (contains(assigned, name))
            r.state[static_cast<Eigen::Index>(i)] = state[static_cast<Eigen::Index>(i)];
        values[name] = source(name);
    }
    for (std::size_t k = 0; k < system.parameters().size(); ++k) {
        const std::string& name = system.parameters()[k].name;
        if (contains(assigned, name))
            r.parameters[static_cast<Eigen::Index>(k)] = parameters[static_cast<Eigen::Index>(k)];
        values[name] = source(name);
    }
    const core::ResultReference ref = core::splitResultReference(reference);
    std::error_code ec;
    r.record = {{"option", option},
                {"reference", ref.inline_json ? "inline JSON" : reference},
                {"file", ref.inline_json ? std::string()
                                         : std::filesystem::absolute(ref.file, ec).string()},
                {"selector", ref.selector},
                {"point", r.point.where},
                {"label", r.point.label},
                {"values", values}};
    r.record.update(startValues(system, r.state, r.parameters));
    if (std::isfinite(r.point.time)) r.record["t"] = r.point.time;
    return r;
}

nlohmann::json startValues(const core::DynamicalSystem& system, const core::Vector& state,
                           const core::Vector& parameters) {
    return {{"state", internal(state)},
            {"parameters", internal(parameters)},
            {"state_display", namedValues(system.states(), state)},
            {"parameters_display", namedValues(system.parameters(), parameters)}};
}

std::vector<OptionSpec> trimConditionSpecs() {
    return {{"condition"}, {"gamma"}, {"bank"}, {"load-factor"}, {"roll-rate"}};
}

const char* const kTrimConditionHelp =
    "  --condition C          with --start trim: trim this flight condition (level, climb,\n"
    "                         turn, roll, equilibrium; see `spinscape trim --help`); its solved\n"
    "                         parameters (delta_e, thrust, ...) come along\n"
    "  --gamma DEG, --bank DEG, --load-factor N, --roll-rate DEG/S   the condition's values\n";

core::TrimSpec trimSpecFrom(const Arguments& a, const core::DynamicalSystem& system,
                            const core::Vector& state, bool v_assigned,
                            const std::string& fallback) {
    const std::string name = a.value("condition").value_or(fallback);
    const auto c = core::parseTrimCondition(name);
    if (!c)
        throw InputError("--condition: '" + name +
                         "' is not level, climb, turn, roll or equilibrium");
    core::TrimSpec spec;
    spec.condition = *c;
    if (auto v = system.stateIndex("V"); v && v_assigned) spec.V_mps = state[*v];
    if (auto g = a.optionalNumber("gamma")) spec.gamma_rad = *g / core::kDegPerRad;
    if (auto b = a.optionalNumber("bank")) spec.bank_rad = *b / core::kDegPerRad;
    if (auto n = a.optionalNumber("load-factor")) spec.load_factor = *n;
    if (auto p = a.optionalNumber("roll-rate")) spec.roll_rate_radps = *p / core::kDegPerRad;
    if (spec.condition == core::TrimCondition::Climb && !a.has("gamma"))
        throw InputError("--condition climb needs --gamma DEG");
    return spec;
}

}  // namespace spinscape::app
