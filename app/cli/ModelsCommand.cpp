// spinscape models: the built-in models with their kinds and formulations.

#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/Arguments.h"
#include "cli/Command.h"
#include "spinscape/core/models/ModelRegistry.h"

namespace spinscape::app {
namespace {

int runModels(const std::vector<std::string>& args) {
    const Arguments a(args, {{"json", false}}, "models");
    const auto models = core::listModels();
    if (a.has("json")) {
        nlohmann::json j = nlohmann::json::array();
        for (const auto& m : models)
            j.push_back({{"name", m.name}, {"kind", m.kind}, {"formulations", m.formulations},
                         {"description", m.description}, {"file", m.file}});
        std::cout << j.dump(2) << "\n";
        return 0;
    }
    for (const auto& m : models) {
        std::string name = m.name, kind = m.kind, forms;
        for (const auto& f : m.formulations) forms += (forms.empty() ? "" : ",") + f;
        name.resize(12, ' ');
        kind.resize(11, ' ');
        forms.resize(28, ' ');
        std::cout << name << kind << forms << m.description << "\n";
    }
    return 0;
}

const RegisterCommand kRegister({"models", "list the built-in models and their formulations",
                                 "Usage: spinscape models [--json]\n\n"
                                 "Lists the built-in models: name, kind (aircraft, alflex, equations),\n"
                                 "formulations (the first is the default) and description. Any model file\n"
                                 "can also be given by path to --model.\n"
                                 "  --json   the list as JSON (name, kind, formulations, description, file)\n",
                                 runModels});

}  // namespace
}  // namespace spinscape::app
