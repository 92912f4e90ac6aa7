#include "JsbsimFunctions.h"

#include <algorithm>
#include <cstring>
#include <functional>
#include <memory>

#include "spinscape/core/Error.h"
#include "spinscape/core/Variable.h"

namespace spinscape::core {

namespace {

constexpr double kFtPerM = 1.0 / 0.3048;

struct Mapping {
    std::string name;
    const char* meaning;  // what the report says
    std::function<int(FunctionGraph&, const JsbsimMetrics&)> build;
};

int scaled(FunctionGraph& g, int slot, double k) { return g.binary(GraphOp::Mul, g.input(slot), g.constant(k)); }
int vFps(FunctionGraph& g) { return scaled(g, kAeroV, kFtPerM); }

// JSBSim's own property names (its units: ft, lbf, rad unless -deg) for what Spinscape
// knows; the FCS is not simulated, so surface positions are the model's controls.
const std::vector<Mapping>& mappings() {
    static const std::vector<Mapping> m = [] {
        std::vector<Mapping> v;
        auto in = [&](const std::string& n, const char* what, int slot, double k) {
            v.push_back({n, what, [slot, k](FunctionGraph& g, const JsbsimMetrics&) {
                             return k == 1.0 ? g.input(slot) : scaled(g, slot, k);
                         }});
        };
        in("aero/alpha-rad", "alpha (rad)", kAeroAlpha, 1.0);
        in("aero/alpha-deg", "alpha (deg)", kAeroAlpha, kDegPerRad);
        in("aero/beta-rad", "beta (rad)", kAeroBeta, 1.0);
        in("aero/beta-deg", "beta (deg)", kAeroBeta, kDegPerRad);
        in("aero/alphadot-rad_sec", "alpha_dot (rad/s)", kAeroAlphaDot, 1.0);
        in("aero/alphadot-deg_sec", "alpha_dot (deg/s)", kAeroAlphaDot, kDegPerRad);
        // Body rates; with no wind the aero rates equal them.
        in("velocities/p-aero-rad_sec", "p (rad/s)", kAeroP, 1.0);
        in("velocities/q-aero-rad_sec", "q (rad/s)", kAeroQ, 1.0);
        in("velocities/r-aero-rad_sec", "r (rad/s)", kAeroR, 1.0);
        in("velocities/p-rad_sec", "p (rad/s)", kAeroP, 1.0);
        in("velocities/q-rad_sec", "q (rad/s)", kAeroQ, 1.0);
        in("velocities/r-rad_sec", "r (rad/s)", kAeroR, 1.0);
        in("fcs/elevator-pos-rad", "delta_e (rad)", kAeroDeltaE, 1.0);
        in("fcs/elevator-pos-deg", "delta_e (deg)", kAeroDeltaE, kDegPerRad);
        in("fcs/left-aileron-pos-rad", "delta_a (rad)", kAeroDeltaA, 1.0);
        in("fcs/left-aileron-pos-deg", "delta_a (deg)", kAeroDeltaA, kDegPerRad);
        in("fcs/aileron-pos-rad", "delta_a (rad)", kAeroDeltaA, 1.0);
        in("fcs/aileron-pos-deg", "delta_a (deg)", kAeroDeltaA, kDegPerRad);
        in("fcs/right-aileron-pos-rad", "-delta_a (rad): the right aileron mirrors the left", kAeroDeltaA, -1.0);
        in("fcs/right-aileron-pos-deg", "-delta_a (deg): the right aileron mirrors the left", kAeroDeltaA, -kDegPerRad);
        in("fcs/rudder-pos-rad", "delta_r (rad)", kAeroDeltaR, 1.0);
        in("fcs/rudder-pos-deg", "delta_r (deg)", kAeroDeltaR, kDegPerRad);
        in("aero/qbar-psf", "dynamic pressure (psf; forces are divided by it)", kGraphQbar, 1.0);
        v.push_back({"aero/mag-beta-rad", "|beta| (rad)", [](FunctionGraph& g, const JsbsimMetrics&) {
                         return g.unary(GraphOp::Abs, g.input(kAeroBeta));
                     }});
        v.push_back({"aero/mag-beta-deg", "|beta| (deg)", [](FunctionGraph& g, const JsbsimMetrics&) {
                         return g.unary(GraphOp::Abs, scaled(g, kAeroBeta, kDegPerRad));
                     }});
        v.push_back({"velocities/vt-fps", "V (ft/s)", [](FunctionGraph& g, const JsbsimMetrics&) { return vFps(g); }});
        v.push_back({"aero/bi2vel", "b/(2V) (s)", [](FunctionGraph& g, const JsbsimMetrics& m) {
                         return g.binary(GraphOp::Div, g.constant(m.b_ft / 2.0), vFps(g));
                     }});
        v.push_back({"aero/ci2vel", "cbar/(2V) (s)", [](FunctionGraph& g, const JsbsimMetrics& m) {
                         return g.binary(GraphOp::Div, g.constant(m.cbar_ft / 2.0), vFps(g));
                     }});
        auto metric = [&](const char* n, double JsbsimMetrics::*f, double k) {
            v.push_back({n, "metrics (constant)", [f, k](FunctionGraph& g, const JsbsimMetrics& m) {
                             return g.constant(m.*f * k);
                         }});
        };
        metric("metrics/Sw-sqft", &JsbsimMetrics::S_ft2, 1.0);
        metric("metrics/bw-ft", &JsbsimMetrics::b_ft, 1.0);
        metric("metrics/cbarw-ft", &JsbsimMetrics::cbar_ft, 1.0);
        metric("metrics/Sh-sqft", &JsbsimMetrics::Sh_ft2, 1.0);
        metric("metrics/lh-ft", &JsbsimMetrics::lh_ft, 1.0);
        metric("metrics/Sv-sqft", &JsbsimMetrics::Sv_ft2, 1.0);
        metric("metrics/lv-ft", &JsbsimMetrics::lv_ft, 1.0);
        metric("metrics/iw-deg", &JsbsimMetrics::iw_deg, 1.0);
        metric("metrics/iw-rad", &JsbsimMetrics::iw_deg, 1.0 / kDegPerRad);
        return v;
    }();
    return m;
}

// Configuration properties with no Spinscape variable: held at 0 (clean, gear up) and
// listed under "fixed" by describe.
const char* const kFixedAtZero[] = {
    "fcs/flap-pos-deg", "fcs/flap-pos-rad", "fcs/flap-pos-norm", "fcs/speedbrake-pos-rad",
    "fcs/speedbrake-pos-deg", "fcs/speedbrake-pos-norm", "fcs/spoiler-pos-rad", "fcs/spoiler-pos-deg",
    "fcs/spoiler-pos-norm", "gear/gear-pos-norm"};

bool isIgnorable(const XmlElement* c) { return std::strcmp(c->Name(), "description") == 0; }

}  // namespace

void JsbsimFunctions::declare(const XmlElement* f) {
    const std::string name = XmlSource::attribute(f, "name");
    if (name.empty()) return;
    const auto [it, fresh] = declared_.emplace(name, f);
    if (!fresh && it->second != f)
        xml_.fail(f, "function '" + name + "' is defined twice (first at " + xml_.where(it->second) + ")");
}

int JsbsimFunctions::function(const XmlElement* f) {
    const std::string name = XmlSource::attribute(f, "name");
    if (!name.empty()) {
        if (auto it = built_.find(name); it != built_.end()) return it->second;
        if (std::find(building_.begin(), building_.end(), name) != building_.end()) {
            std::string chain;
            for (const auto& n : building_) chain += n + " -> ";
            xml_.fail(f, "cyclic function reference: " + chain + name);
        }
        building_.push_back(name);
    }
    const XmlElement* body = nullptr;
    for (const XmlElement* c = f->FirstChildElement(); c; c = c->NextSiblingElement()) {
        if (isIgnorable(c)) continue;
        if (body) xml_.fail(c, "a function has one expression; a second one was found");
        body = c;
    }
    if (!body) xml_.fail(f, "function has no expression");
    const int node = expression(body);
    if (!name.empty()) {
        building_.pop_back();
        built_[name] = node;
    }
    return node;
}

std::vector<int> JsbsimFunctions::operands(const XmlElement* e, size_t min_count, size_t max_count) {
    std::vector<int> args;
    for (const XmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
        if (!isIgnorable(c)) args.push_back(expression(c));
    if (args.size() < min_count || args.size() > max_count) {
        const std::string want = min_count == max_count ? std::to_string(min_count)
                                 : max_count > 1000    ? "at least " + std::to_string(min_count)
                                                       : std::to_string(min_count) + " to " + std::to_string(max_count);
        xml_.fail(e, std::string("<") + e->Name() + "> takes " + want + " arguments, got " + std::to_string(args.size()));
    }
    return args;
}

int JsbsimFunctions::expression(const XmlElement* e) {
    const std::string n = e->Name();
    constexpr size_t many = 1u << 20;
    auto fold = [&](GraphOp op) {
        const std::vector<int> a = operands(e, 1, many);
        int acc = a[0];
        for (size_t k = 1; k < a.size(); ++k) acc = g_.binary(op, acc, a[k]);
        return acc;
    };
    if (n == "property" || n == "p") return property(XmlSource::text(e), e);
    if (n == "value" || n == "v") return g_.constant(xml_.number(e));
    if (n == "product") return fold(GraphOp::Mul);
    if (n == "sum") return fold(GraphOp::Add);
    if (n == "difference") return fold(GraphOp::Sub);
    if (n == "min") return fold(GraphOp::Min);
    if (n == "max") return fold(GraphOp::Max);
    if (n == "quotient") { const auto a = operands(e, 2, 2); return g_.binary(GraphOp::Div, a[0], a[1]); }
    if (n == "pow") { const auto a = operands(e, 2, 2); return g_.binary(GraphOp::Pow, a[0], a[1]); }
    if (n == "sqrt") { const auto a = operands(e, 1, 1); return g_.binary(GraphOp::Pow, a[0], g_.constant(0.5)); }
    if (n == "abs") return g_.unary(GraphOp::Abs, operands(e, 1, 1)[0]);
    if (n == "sign") return g_.unary(GraphOp::Sign, operands(e, 1, 1)[0]);
    if (n == "sin") return g_.unary(GraphOp::Sin, operands(e, 1, 1)[0]);
    if (n == "cos") return g_.unary(GraphOp::Cos, operands(e, 1, 1)[0]);
    if (n == "toradians") return g_.binary(GraphOp::Mul, operands(e, 1, 1)[0], g_.constant(1.0 / kDegPerRad));
    if (n == "todegrees") return g_.binary(GraphOp::Mul, operands(e, 1, 1)[0], g_.constant(kDegPerRad));
    if (n == "table") return table(e);
    if (n == "function") return function(e);
    xml_.fail(e, "unsupported function element <" + n +
                     "> (supported: product, sum, difference, quotient, pow, sqrt, abs, sign, sin, cos, min, max, "
                     "toradians, todegrees, table, value, property)");
}

int JsbsimFunctions::property(const std::string& raw, const XmlElement* e) {
    if (raw.empty()) xml_.fail(e, "empty property name");
    if (raw[0] == '-') return g_.unary(GraphOp::Neg, property(raw.substr(1), e));
    if (auto it = built_.find(raw); it != built_.end()) return it->second;
    if (auto it = declared_.find(raw); it != declared_.end()) {
        if (std::find(building_.begin(), building_.end(), raw) != building_.end()) {
            std::string chain;
            for (const auto& n : building_) chain += n + " -> ";
            xml_.fail(e, "cyclic function reference: " + chain + raw);
        }
        return function(it->second);
    }
    return mapped(raw, e);
}

int JsbsimFunctions::mapped(const std::string& name, const XmlElement* e) {
    for (const Mapping& m : mappings()) {
        if (name != m.name) continue;
        const int node = name == "aero/qbar-psf" && !qbar_input_ ? g_.constant(1.0) : m.build(g_, m_);
        built_[name] = node;
        report_.mapped.push_back(name + " -> " + m.meaning);
        return node;
    }
    for (const char* f : kFixedAtZero) {
        if (name != f) continue;
        const int node = g_.constant(0.0);
        built_[name] = node;
        report_.fixed.push_back(name + " = 0 (no Spinscape variable: clean configuration, gear up)");
        return node;
    }
    std::string known;
    for (const Mapping& m : mappings()) known += (known.empty() ? "" : ", ") + m.name;
    xml_.fail(e, "unknown property '" + name + "': not a function of this file and not mapped to Spinscape (mapped: " +
                     known + ")");
}

namespace {
// Numbers of a <tableData> grouped by the line they are on.
std::vector<std::pair<int, std::vector<double>>> tableLines(const XmlSource& xml, const XmlElement* d) {
    std::vector<std::pair<int, std::vector<double>>> lines;
    for (const auto& [v, line] : xml.numbers(d)) {
        if (lines.empty() || lines.back().first != line) lines.push_back({line, {}});
        lines.back().second.push_back(v);
    }
    return lines;
}

[[noreturn]] void lineFail(const XmlSource& xml, const XmlElement* d, int line, const std::string& problem) {
    const std::string w = xml.where(d);
    throw InputError(xml.fileOf(d) + ":" + std::to_string(line) + ": " + w.substr(w.find(": ") + 2) + ": " + problem);
}

void increasing(const XmlSource& xml, const XmlElement* d, int line, const std::vector<double>& b, const char* what) {
    for (size_t k = 1; k < b.size(); ++k)
        if (!(b[k] > b[k - 1]))
            lineFail(xml, d, line, std::string(what) + " breakpoints are not strictly increasing (" +
                                       std::to_string(b[k]) + " after " + std::to_string(b[k - 1]) + ")");
}

// One 1-D or 2-D <tableData>: row keys, column keys (2-D) and values, row-major.
void parseSlice(const XmlSource& xml, const XmlElement* d, int dim, std::vector<double>& rows,
                std::vector<double>& cols, std::vector<double>& values) {
    const auto lines = tableLines(xml, d);
    if (lines.empty()) xml.fail(d, "empty tableData");
    size_t first = 0;
    if (dim >= 2) {
        cols = lines[0].second;
        increasing(xml, d, lines[0].first, cols, "column");
        first = 1;
    }
    const size_t width = dim >= 2 ? cols.size() + 1 : 2;
    std::vector<double> row_keys;
    for (size_t k = first; k < lines.size(); ++k) {
        const auto& [line, nums] = lines[k];
        if (nums.size() != width)
            lineFail(xml, d, line, std::to_string(nums.size()) + " numbers on the row, expected " + std::to_string(width) +
                                       (dim >= 2 ? " (row breakpoint + one value per column)" : " (breakpoint, value)"));
        row_keys.push_back(nums[0]);
        values.insert(values.end(), nums.begin() + 1, nums.end());
    }
    if (row_keys.size() < 2) xml.fail(d, "a table needs at least 2 rows");
    for (size_t k = 1; k < row_keys.size(); ++k)
        if (!(row_keys[k] > row_keys[k - 1]))
            lineFail(xml, d, lines[first + k].first,
                     "row breakpoints are not strictly increasing (" + std::to_string(row_keys[k]) + " after " +
                         std::to_string(row_keys[k - 1]) + ")");
    rows = row_keys;
}
}  // namespace

int JsbsimFunctions::table(const XmlElement* e) {
    const XmlElement* vars[3] = {nullptr, nullptr, nullptr};
    for (const XmlElement* v = e->FirstChildElement("independentVar"); v; v = v->NextSiblingElement("independentVar")) {
        const std::string lookup = XmlSource::attribute(v, "lookup");
        const int k = lookup.empty() || lookup == "row" ? 0 : lookup == "column" ? 1 : lookup == "table" ? 2 : -1;
        if (k < 0) xml_.fail(v, "lookup='" + lookup + "' (expected row, column or table)");
        if (vars[k]) xml_.fail(v, "a second independentVar with lookup " + lookup);
        vars[k] = v;
    }
    const int dim = vars[2] ? 3 : vars[1] ? 2 : vars[0] ? 1 : 0;
    if (dim == 0) xml_.fail(e, "table without an independentVar");
    for (int k = 0; k < dim; ++k)
        if (!vars[k]) xml_.fail(e, "table with a column or table lookup but no row lookup");
    for (const XmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string n = c->Name();
        if (n != "independentVar" && n != "tableData" && n != "description") xml_.fail(c, "unexpected <" + n + "> in a table");
    }
    std::vector<double> rows, cols, values, slices;
    std::vector<std::vector<double>> slice_values;
    for (const XmlElement* d = e->FirstChildElement("tableData"); d; d = d->NextSiblingElement("tableData")) {
        std::vector<double> r, c, v;
        parseSlice(xml_, d, std::min(dim, 2), r, c, v);
        if (dim == 3) {
            if (!d->Attribute("breakPoint")) xml_.fail(d, "a 3-D table's tableData needs a breakPoint attribute");
            const double bp = d->DoubleAttribute("breakPoint");
            if (!slices.empty() && !(bp > slices.back()))
                xml_.fail(d, "breakPoint values are not strictly increasing");
            if (!slices.empty() && (r != rows || c != cols))
                xml_.fail(d, "the row and column breakpoints differ from the first tableData");
            slices.push_back(bp);
        } else if (!rows.empty()) {
            xml_.fail(d, "a 1-D or 2-D table has one tableData");
        }
        rows = r, cols = c;
        slice_values.push_back(v);
    }
    if (slice_values.empty()) xml_.fail(e, "table without tableData");
    if (dim == 3 && slices.size() < 2) xml_.fail(e, "a 3-D table needs at least 2 tableData breakPoints");
    const size_t nr = rows.size(), nc = dim >= 2 ? cols.size() : 1, nt = dim == 3 ? slices.size() : 1;
    values.assign(nr * nc * nt, 0.0);
    for (size_t t = 0; t < nt; ++t)
        for (size_t i = 0; i < nr * nc; ++i) values[i * nt + t] = slice_values[t][i];
    std::vector<TableAxis> axes;
    std::vector<int> args;
    ImportedTableInfo info;
    const XmlElement* fn = e->Parent() ? e->Parent()->ToElement() : nullptr;
    info.name = XmlSource::attribute(e, "name");
    if (info.name.empty() && fn) info.name = XmlSource::attribute(fn, "name");
    if (info.name.empty()) info.name = "table";
    info.where = xml_.fileOf(e) + ":" + std::to_string(e->GetLineNum());
    const std::vector<double>* keys[3] = {&rows, &cols, &slices};
    for (int k = 0; k < dim; ++k) {
        const std::string prop = XmlSource::text(vars[k]);
        axes.push_back(TableAxis{prop, *keys[k]});
        args.push_back(property(prop, vars[k]));
        info.axes.push_back({prop, static_cast<int>(keys[k]->size()), keys[k]->front(), keys[k]->back()});
    }
    report_.tables.push_back(info);
    auto t = std::make_shared<const Table>(info.name, std::move(axes), std::move(values), Interpolation::Linear);
    return g_.table(std::move(t), args);
}

}  // namespace spinscape::core
