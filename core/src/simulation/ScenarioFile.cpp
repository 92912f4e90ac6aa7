#include "spinscape/core/simulation/ScenarioFile.h"

#include <set>

#include "spinscape/core/Error.h"
#include "spinscape/core/simulation/JsonCursor.h"

namespace spinscape::core {
namespace {

const Variable* findVariable(const DynamicalSystem& s, const std::string& name) {
    if (auto i = s.stateIndex(name)) return &s.states()[*i];
    if (auto i = s.parameterIndex(name)) return &s.parameters()[*i];
    return nullptr;
}

void checkInputStructure(const JsonCursor& in) {
    const std::string type = in.child("type").string();
    static const std::set<std::string> types = {"step", "ramp", "doublet", "sine", "table"};
    if (!types.count(type))
        in.child("type").fail("unknown input type '" + type +
                              "' (expected step, ramp, doublet, sine, table)");
}

}  // namespace

double displayScale(const DynamicalSystem& system, const std::string& name) {
    if (const Variable* v = findVariable(system, name)) return v->display_per_internal;
    if (name.size() > 4 && name.substr(name.size() - 4) == "_cmd")
        return displayScale(system, name.substr(0, name.size() - 4));
    static const std::set<std::string> angles = {
        "alpha", "beta", "phi", "theta", "psi", "gamma", "p", "q", "r",
        "alphadot", "betadot", "omega"};
    if (angles.count(name)) return kDegPerRad;
    const Variable* speed = findVariable(system, "V");
    if (!speed) speed = findVariable(system, "u");
    if (name == "V" || name == "Vdot") return speed ? speed->display_per_internal : 1.0;
    if (name == "h" || name == "x" || name == "y") {
        if (const Variable* h = findVariable(system, "h")) return h->display_per_internal;
        return speed ? speed->display_per_internal : 1.0;
    }
    return 1.0;
}

ScenarioFile readScenarioFile(const std::string& path) {
    return parseScenario(readJsonFile(path), path);
}

ScenarioFile parseScenario(const nlohmann::json& document, const std::string& file) {
    ScenarioFile s;
    s.file = file;
    s.document = document;
    JsonCursor root(s.document, file);
    root.allowOnly({"format", "version", "description", "model", "formulation", "set",
                    "initial", "duration", "output_interval", "integrator", "controls",
                    "events", "spin_state"});
    if (root.has("format") && root.child("format").string() != "spinscape-scenario")
        root.child("format").fail("expected \"spinscape-scenario\"");
    if (root.has("version") && root.child("version").number() != 1.0)
        root.child("version").fail("unsupported version (this program reads version 1)");
    s.description = root.string("description", "");
    s.model = root.string("model", "");
    s.formulation = root.string("formulation", "");
    if (root.has("set"))
        for (const auto& key : root.child("set").keys())
            s.set.emplace_back(key, root.child("set").child(key).number());
    s.duration = root.optionalNumber("duration");
    if (s.duration && !(*s.duration > 0.0)) root.child("duration").fail("must be > 0 s");
    s.output_interval = root.optionalNumber("output_interval");
    if (s.output_interval && !(*s.output_interval > 0.0))
        root.child("output_interval").fail("must be > 0 s");
    if (root.has("integrator")) {
        JsonCursor in = root.child("integrator");
        in.allowOnly({"method", "dt", "rtol", "atol", "initial_step", "max_step", "min_step"});
        IntegratorOptions o;
        if (in.has("method")) {
            try {
                o.kind = parseIntegratorKind(in.child("method").string(), "method");
            } catch (const InputError& e) {
                in.child("method").fail(e.what());
            }
        }
        o.dt = in.number("dt", o.dt);
        o.rtol = in.number("rtol", o.rtol);
        o.atol = in.number("atol", o.atol);
        o.initial_step = in.number("initial_step", o.initial_step);
        o.max_step = in.number("max_step", o.max_step);
        o.min_step = in.number("min_step", o.min_step);
        try {
            o.validate("integrator");
        } catch (const InputError& e) {
            in.fail(e.what());
        }
        s.integrator = o;
    }
    if (root.has("controls")) {
        JsonCursor controls = root.child("controls");
        for (const auto& name : controls.keys()) {
            JsonCursor c = controls.child(name);
            c.allowOnly({"base", "inputs", "feedback", "limits", "description"});
            if (c.has("inputs"))
                for (size_t i = 0; i < c.child("inputs").size(); ++i)
                    checkInputStructure(c.child("inputs").at(i));
        }
    }
    return s;
}

const nlohmann::json* initialSection(const ScenarioFile& scenario) {
    auto it = scenario.document.find("initial");
    return it == scenario.document.end() ? nullptr : &*it;
}

}  // namespace spinscape::core
