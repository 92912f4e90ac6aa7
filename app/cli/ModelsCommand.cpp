// spinscape models: the built-in models with their kinds and formulations.

#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/Arguments.h"
#include "cli/Command.h"
#include "cli/ModelOptions.h"
#include "spinscape/core/models/ModelRegistry.h"

namespace spinscape::app {
namespace {

int runModels(const std::vector<std::string>& args) {
    const Arguments a(args, {{"json", false}}, "models");
    rejectPositionals(a);
    const auto models = core::listModels();
    if (a.has("json")) {
        nlohmann::json j = nlohmann::json::array();
        for (const auto& m : models)
            j.push_back({{"name", m.name}, {"kind", m.kind}, {"formulations", m.formulations},
                         {"description", m.description}, {"file", m.file}});
        std::cout << j.dump(2) << "\n";
        return 0;
    }
    // Column widths from the longest entry, so no name is cut ("bogdanov_takens").
    std::vector<std::string> forms(models.size());
    size_t name_w = 4, kind_w = 4, forms_w = 12;
    for (size_t i = 0; i < models.size(); ++i) {
        // append(), not operator+ chains: GCC 12 -O3 warns falsely (-Wrestrict).
        for (const auto& f : models[i].formulations) forms[i].append(forms[i].empty() ? "" : ",").append(f);
        if (forms[i].empty()) forms[i].push_back('-');  // equation models have none
        name_w = std::max(name_w, models[i].name.size());
        kind_w = std::max(kind_w, models[i].kind.size());
        forms_w = std::max(forms_w, forms[i].size());
    }
    auto pad = [](std::string s, size_t w) {
        s.resize(w + 2, ' ');
        return s;
    };
    std::cout << pad("name", name_w) << pad("kind", kind_w) << pad("formulations", forms_w) << "description\n";
    for (size_t i = 0; i < models.size(); ++i)
        std::cout << pad(models[i].name, name_w) << pad(models[i].kind, kind_w) << pad(forms[i], forms_w)
                  << models[i].description << "\n";
    return 0;
}

const RegisterCommand kRegister({"models", "list the built-in models and their formulations",
                                 "Usage: spinscape models [--json]\n\n"
                                 "Lists the built-in models: name, kind (aircraft, alflex, equations),\n"
                                 "formulations (the first is the default) and description. Any model file\n"
                                 "can also be given by path to --model.\n"
                                 "  --json   the list as JSON (name, kind, formulations, description, file)\n\n"
                                 "Examples:\n"
                                 "  spinscape models\n"
                                 "  spinscape models --json\n"
                                 "  spinscape describe --model bogdanov_takens   (a listed name works with --model)\n",
                                 runModels});

}  // namespace
}  // namespace spinscape::app
