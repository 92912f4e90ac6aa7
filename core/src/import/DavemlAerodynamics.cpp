#include "spinscape/core/import/DavemlAerodynamics.h"

#include <mutex>

#include "DavemlModel.h"
#include "spinscape/core/Variable.h"
#include "spinscape/core/aircraft/AircraftLoader.h"
#include "spinscape/core/import/ImportedAerodynamics.h"

namespace spinscape::core {

using nlohmann::json;

namespace {

struct InputSlot {
    const char* name;  // Spinscape variable
    int slot;
    const char* kind;  // unit class: angle, rate, speed
};
constexpr InputSlot kInputs[] = {
    {"alpha", kAeroAlpha, "angle"}, {"beta", kAeroBeta, "angle"}, {"p", kAeroP, "rate"}, {"q", kAeroQ, "rate"},
    {"r", kAeroR, "rate"}, {"V", kAeroV, "speed"}, {"alpha_dot", kAeroAlphaDot, "rate"},
    {"delta_e", kAeroDeltaE, "angle"}, {"delta_a", kAeroDeltaA, "angle"}, {"delta_r", kAeroDeltaR, "angle"}};

// Factor from Spinscape's internal unit (rad, rad/s, m/s) to the DAVE-ML variable's units.
double factorTo(const std::string& kind, const std::string& units) {
    if (kind == "angle") return units == "deg" ? kDegPerRad : units == "rad" ? 1.0 : 0.0;
    if (kind == "rate") return units == "deg_s" || units == "deg/s" ? kDegPerRad : units == "rad_s" || units == "rad/s" ? 1.0 : 0.0;
    return units == "ft_s" || units == "ft/s" || units == "fps" ? 1.0 / 0.3048 : units == "m_s" || units == "m/s" ? 1.0 : 0.0;
}

std::shared_ptr<const AerodynamicModel> parseDaveml(const json& aero, const AerodynamicsParseContext& c) {
    const JsonReader& r = c.reader;
    r.checkKeys(aero, "/aerodynamics", {"model", "file", "inputs", "outputs", "constants"});
    const std::string file = r.string(aero, "/aerodynamics", "file");
    XmlSource xml;
    const XmlElement* root = xml.load(c.base_dir / file);
    DavemlModel dm(xml, root);
    ImportReport report;
    report.format = "DAVE-ML";
    report.file = file;
    report.check_cases = dm.runCheckCases();
    std::map<std::string, int> input_of;      // varID -> slot
    std::map<std::string, double> scale_of;   // varID -> factor
    const json& inputs = r.object(aero, "/aerodynamics", "inputs");
    for (const auto& [name, id] : inputs.items()) {
        const std::string path = "/aerodynamics/inputs/" + name;
        const InputSlot* in = nullptr;
        for (const auto& k : kInputs)
            if (name == k.name) in = &k;
        if (!in) r.fail(path, "unknown variable (alpha, beta, p, q, r, V, alpha_dot, delta_e, delta_a, delta_r)");
        if (!id.is_string()) r.fail(path, "expected a DAVE-ML varID");
        const std::string v = id.get<std::string>();
        if (!dm.has(v)) r.fail(path, "'" + v + "' is no variableDef of " + file);
        const auto free = dm.freeVariables();
        if (std::find(free.begin(), free.end(), v) == free.end()) r.fail(path, "'" + v + "' is calculated in " + file + ", not an input");
        const double k = factorTo(in->kind, dm.units(v));
        if (k == 0.0) r.fail(path, "units '" + dm.units(v) + "' of " + v + " do not fit a " + in->kind + " (deg, rad; deg_s, rad_s; ft_s, m_s)");
        input_of[v] = in->slot, scale_of[v] = k;
        report.mapped.push_back(v + " [" + dm.units(v) + "] <- " + name);
    }
    std::map<std::string, double> constants;
    if (const json* cs = r.optionalMember(aero, "constants")) {
        for (const auto& [id, value] : cs->items()) {
            if (!dm.has(id)) r.fail("/aerodynamics/constants/" + id, "'" + id + "' is no variableDef of " + file);
            constants[id] = r.numberValue(value, "/aerodynamics/constants/" + id);
        }
    }
    auto graph = std::make_shared<FunctionGraph>();
    const DavemlModel::Binder bind = [&](const std::string& v, FunctionGraph& g) -> std::optional<int> {
        if (auto it = input_of.find(v); it != input_of.end())
            return scale_of[v] == 1.0 ? g.input(it->second) : g.binary(GraphOp::Mul, g.input(it->second), g.constant(scale_of[v]));
        if (auto it = constants.find(v); it != constants.end()) {
            report.fixed.push_back(v + " = " + std::to_string(it->second) + " (constants)");
            return g.constant(it->second);
        }
        report.fixed.push_back(v + " = its initialValue");
        return std::nullopt;
    };
    const json& outputs = r.object(aero, "/aerodynamics", "outputs");
    int out[6];
    const char* names[6] = {"Cx", "Cy", "Cz", "Cl", "Cm", "Cn"};
    for (int i = 0; i < 6; ++i) {
        const std::string path = std::string("/aerodynamics/outputs/") + names[i];
        if (!outputs.contains(names[i]) || !outputs[names[i]].is_string())
            r.fail(path, "missing: give the varID of each of Cx, Cy, Cz, Cl, Cm, Cn (\"-ID\" negates)");
        std::string v = outputs[names[i]].get<std::string>();
        const bool neg = !v.empty() && v[0] == '-';
        if (neg) v = v.substr(1);
        if (!dm.has(v)) r.fail(path, "'" + v + "' is no variableDef of " + file);
        const int n = dm.node(v, *graph, bind, &report);
        out[i] = neg ? graph->unary(GraphOp::Neg, n) : n;
        report.coefficients.push_back(std::string(names[i]) + " <- " + (neg ? "-" : "") + v);
    }
    for (const auto& [name, _] : outputs.items())
        if (!name.starts_with("_") && std::find(std::begin(names), std::end(names), name) == std::end(names))
            r.fail("/aerodynamics/outputs/" + name, "unknown output (Cx, Cy, Cz, Cl, Cm, Cn: body axes, moments about the c.g.)");
    auto model = std::make_shared<ImportedAerodynamics>(graph, out, report);
    report.mirror_symmetric = model->checkMirror().empty();
    if (!report.mirror_symmetric) report.notes.push_back("lateral mirror symmetry not declared: " + model->checkMirror());
    return std::make_shared<ImportedAerodynamics>(graph, out, std::move(report));
}

}  // namespace

void registerDavemlAerodynamics() {
    static std::once_flag once;
    std::call_once(once, [] { registerAerodynamicsModel("dave-ml", parseDaveml); });
}

}  // namespace spinscape::core
