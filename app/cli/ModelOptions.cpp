#include "cli/ModelOptions.h"

#include <algorithm>
#include <iostream>

#include "spinscape/core/Error.h"
#include "spinscape/core/io/AtomicFile.h"
#include "spinscape/core/models/ModelRegistry.h"

namespace spinscape::app {

using core::InputError;

bool ModelSelection::wasAssigned(const std::string& name) const {
    return std::find(assigned.begin(), assigned.end(), name) != assigned.end();
}

std::vector<OptionSpec> modelOptionSpecs() {
    return {{"model"}, {"formulation"}, {"set", true, true}, {"state", true, true}};
}

const char* const kModelOptionsHelp =
    "  --model NAME|FILE      built-in model (spinscape models) or a model file\n"
    "  --formulation F        e.g. wind8 (default), body12, wind6, wind5; alflex5, alflex7\n"
    "  --set NAME=VALUE       a parameter (or a state) in display units; repeatable\n"
    "  --state NAME=VALUE     a state in display units; repeatable\n";

namespace {
std::string names(const std::vector<core::Variable>& vars) {
    std::string s;
    for (const auto& v : vars) s += (s.empty() ? "" : ", ") + v.name;
    return s;
}
}  // namespace

void applyAssignment(const core::DynamicalSystem& system, const std::string& text,
                     const std::string& option, bool allow_parameters, core::Vector& x,
                     core::Vector& p, std::string* name_out) {
    const auto [name, value] = parseAssignment(text, option);
    if (allow_parameters) {
        if (auto k = system.parameterIndex(name)) {
            p[*k] = system.parameters()[static_cast<size_t>(*k)].fromDisplay(value);
            if (name_out) *name_out = name;
            return;
        }
    }
    if (auto i = system.stateIndex(name)) {
        x[*i] = system.states()[static_cast<size_t>(*i)].fromDisplay(value);
        if (name_out) *name_out = name;
        return;
    }
    throw InputError(option + " " + text + ": '" + name + "' is not a " +
                     (allow_parameters ? "parameter or state" : "state") + " of " + system.name() +
                     (allow_parameters ? " (parameters: " + names(system.parameters()) + "; " : " (") +
                     "states: " + names(system.states()) + ")");
}

ModelSelection selectModel(const Arguments& args) {
    ModelSelection s;
    s.model = args.required("model");
    s.formulation = args.value("formulation").value_or("");
    s.system = std::shared_ptr<const core::DynamicalSystem>(core::loadModel(s.model, s.formulation));
    s.state = s.system->defaultState();
    s.parameters = s.system->defaultParameters();
    for (const auto& [option, allow_p] : {std::pair{"set", true}, std::pair{"state", false}}) {
        for (const std::string& text : args.values(option)) {
            std::string name;
            applyAssignment(*s.system, text, std::string("--") + option, allow_p, s.state, s.parameters, &name);
            s.assigned.push_back(name);
            s.texts.push_back(std::string("--") + option + " " + text);
        }
    }
    return s;
}

nlohmann::json namedValues(const std::vector<core::Variable>& vars, const core::Vector& values) {
    nlohmann::json j = nlohmann::json::object();
    for (size_t i = 0; i < vars.size(); ++i)
        j[vars[i].header()] = vars[i].toDisplay(values[static_cast<Eigen::Index>(i)]);
    return j;
}

nlohmann::json namedRates(const std::vector<core::Variable>& states, const core::Vector& f) {
    nlohmann::json j = nlohmann::json::object();
    for (size_t i = 0; i < states.size(); ++i)
        j[states[i].name + "_dot[" + states[i].display_unit + "/s]"] =
            states[i].toDisplay(f[static_cast<Eigen::Index>(i)]);
    return j;
}

void writeJson(const Arguments& args, const nlohmann::json& json) {
    const std::string text = json.dump(2) + "\n";
    if (auto out = args.value("output")) {
        core::writeFileAtomically(*out, text);
    } else {
        std::cout << text;
    }
}

}  // namespace spinscape::app
