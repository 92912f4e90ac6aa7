#include "spinscape/core/io/JsonText.h"
#include "spinscape/core/continuation/ResultIO.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>

#include "spinscape/core/Error.h"
#include "spinscape/core/io/AtomicFile.h"

namespace spinscape::core::continuation {

using nlohmann::json;

namespace {

/// printf's %.15g text of v ("nan", "inf", "-inf" where not finite), appended to out.
void appendNumber(double v, std::string& out) {
    if (std::isnan(v)) {
        out += "nan";
        return;
    }
    if (std::isinf(v)) {
        out += v > 0 ? "inf" : "-inf";
        return;
    }
    // to_chars with a precision is specified as printf's %.15g (same text), at a fraction of
    // snprintf's cost: a branch CSV has a number per column per point.
    char buf[32];
    const auto end = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 15).ptr;
    out.append(buf, end);
}

/// ',' then the number: a CSV cell.
void cell(double v, std::string& out) {
    out += ',';
    appendNumber(v, out);
}

void cell(long long v, std::string& out) {
    out += ',';
    out += std::to_string(v);
}

void cell(const std::string& v, std::string& out) {
    out += ',';
    out += v;
}

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json vectorJson(const Vector& v) {
    json a = json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(number(v[i]));
    return a;
}

json namedDisplay(const std::vector<Variable>& vars, const Vector& v) {
    json o = json::object();
    for (size_t i = 0; i < vars.size() && static_cast<Eigen::Index>(i) < v.size(); ++i) {
        o[vars[i].header()] = number(vars[i].toDisplay(v[static_cast<Eigen::Index>(i)]));
    }
    return o;
}

json eigenJson(const Eigen::VectorXcd& mu) {
    json a = json::array();
    for (Eigen::Index i = 0; i < mu.size(); ++i) {
        a.push_back(json::array({number(mu[i].real()), number(mu[i].imag())}));
    }
    return a;
}

// Objects written once per point are filled member by member: nlohmann's initializer-list
// form builds each member as a two-element array first and then copies it into the object,
// which made these few lines a tenth of writing a branch.
json stabilityJson(const Stability& s) {
    json o = json::object();
    o["label"] = s.label;
    o["n_unstable_real"] = s.n_unstable_real;
    o["n_unstable_complex"] = s.n_unstable_complex;
    o["n_critical_real"] = s.n_critical_real;
    o["n_critical_complex"] = s.n_critical_complex;
    return o;
}

void csvHeader(std::string& out, const DynamicalSystem& system) {
    for (const auto& p : system.parameters()) cell(p.header(), out);
    for (const auto& s : system.states()) cell(s.header(), out);
}

void csvValues(std::string& out, const DynamicalSystem& system, const Vector& p, const Vector& x) {
    for (size_t i = 0; i < system.parameters().size(); ++i)
        cell(system.parameters()[i].toDisplay(p[static_cast<Eigen::Index>(i)]), out);
    for (size_t i = 0; i < system.states().size(); ++i)
        cell(system.states()[i].toDisplay(x[static_cast<Eigen::Index>(i)]), out);
}

void csvStability(std::string& out, const Stability& s, const std::string& special) {
    cell(s.label, out);
    cell(static_cast<long long>(s.n_unstable_real), out);
    cell(static_cast<long long>(s.n_unstable_complex), out);
    cell(special, out);
    out += '\n';
}

template <typename T>
T field(const json& j, const char* key, const std::string& where, T fallback) {
    if (!j.contains(key) || j.at(key).is_null()) return fallback;
    try {
        return j.at(key).get<T>();
    } catch (const json::exception& e) {
        throw InputError(where + ": /" + key + ": " + e.what());
    }
}

Vector vectorField(const json& j, const char* key, const std::string& where) {
    if (!j.contains(key) || j.at(key).is_null()) return {};
    const json& a = j.at(key);
    if (!a.is_array()) throw InputError(where + ": /" + key + ": expected an array of numbers");
    Vector v(static_cast<Eigen::Index>(a.size()));
    for (size_t i = 0; i < a.size(); ++i) {
        if (a[i].is_null()) {
            v[static_cast<Eigen::Index>(i)] = std::numeric_limits<double>::quiet_NaN();
        } else if (a[i].is_number()) {
            v[static_cast<Eigen::Index>(i)] = a[i].get<double>();
        } else {
            throw InputError(where + ": /" + key + "/" + std::to_string(i) + ": not a number");
        }
    }
    return v;
}

/// The `special` cell of every point: the labels of the special points that are that point,
/// joined by '+' (e.g. "BP+EP" where a bound falls on a branch point).
std::vector<std::string> specialLabels(const std::vector<SpecialPoint>& specials, std::size_t points) {
    std::vector<std::string> labels(points);
    for (const SpecialPoint& sp : specials) {
        if (sp.point_index >= points) continue;
        std::string& cell = labels[sp.point_index];
        if (!cell.empty()) cell += '+';
        cell += label(sp.type);
    }
    return labels;
}

}  // namespace

std::string branchesCsv(const DynamicalSystem& system, const std::vector<Branch>& branches) {
    std::string out = "branch,index,arclength";
    csvHeader(out, system);
    out += ",stability,n_unstable_real,n_unstable_complex,special\n";
    for (size_t b = 0; b < branches.size(); ++b) {
        const Branch& br = branches[b];
        out.reserve(out.size() + br.points.size() * 24 * (3 + system.parameters().size() + system.states().size()));
        // One row per point; located special points are points of the branch already.
        const std::vector<std::string> specials = specialLabels(br.special_points, br.points.size());
        for (size_t i = 0; i < br.points.size(); ++i) {
            const BranchPoint& p = br.points[i];
            out += std::to_string(b);
            cell(static_cast<long long>(i), out);
            cell(p.arclength, out);
            csvValues(out, system, br.parametersAt(i), p.state);
            csvStability(out, p.stability, specials[i]);
        }
    }
    return out;
}

std::string curveCsv(const DynamicalSystem& system, const Curve& curve) {
    std::string out = "index,arclength";
    csvHeader(out, system);
    out += ",frequency[rad/s],kappa,lyapunov,fold_coefficient,stability,n_unstable_real,"
           "n_unstable_complex,special\n";
    const std::vector<std::string> specials = specialLabels(curve.special_points, curve.points.size());
    for (size_t i = 0; i < curve.points.size(); ++i) {
        const CurvePoint& p = curve.points[i];
        out += std::to_string(i);
        cell(p.arclength, out);
        csvValues(out, system, curve.parametersAt(i), p.state);
        cell(p.frequency, out);
        cell(p.kappa, out);
        cell(p.lyapunov, out);
        cell(p.fold_coefficient, out);
        csvStability(out, p.stability, specials[i]);
    }
    return out;
}

void writeBranchesCsv(const std::filesystem::path& path, const DynamicalSystem& system,
                      const std::vector<Branch>& branches) {
    writeFileAtomically(path, branchesCsv(system, branches));
}

void writeCurveCsv(const std::filesystem::path& path, const DynamicalSystem& system,
                   const Curve& curve) {
    writeFileAtomically(path, curveCsv(system, curve));
}

json toJson(const ContinuationOptions& o) {
    return {{"ds", o.ds},
            {"ds_min", o.ds_min},
            {"ds_max", o.ds_max},
            {"step_growth", o.step_growth},
            {"max_angle_rad", o.max_angle_rad},
            {"newton_tolerance", o.newton_tolerance},
            {"newton_max_iterations", o.newton_max_iterations},
            {"max_steps", o.max_steps},
            {"method", std::string(toString(o.method))},
            {"detection", std::string(toString(o.detection))},
            {"detect_fold", o.detect_fold},
            {"detect_hopf", o.detect_hopf},
            {"detect_branch_point", o.detect_branch_point},
            {"store_eigenvalues", o.store_eigenvalues},
            {"compute_eigenvectors", o.compute_eigenvectors},
            {"locate_tolerance", o.locate_tolerance},
            {"locate_max_iterations", o.locate_max_iterations},
            {"scaling", std::string(toString(o.scaling))},
            {"state_scale", o.state_scale},
            {"parameter_scale", o.parameter_scale}};
}

json toJson(const DynamicalSystem& system, const SpecialPoint& sp) {
    return {{"type", std::string(label(sp.type))},
            {"state", vectorJson(sp.state)},
            {"parameters", vectorJson(sp.parameters)},
            {"state_display", namedDisplay(system.states(), sp.state)},
            {"parameters_display", namedDisplay(system.parameters(), sp.parameters)},
            {"eigenvalues", eigenJson(sp.eigenvalues)},
            {"stability", stabilityJson(sp.stability)},
            {"bracket", {number(sp.bracket[0]), number(sp.bracket[1])}},
            {"bracket_indices", {sp.bracket_indices[0], sp.bracket_indices[1]}},
            {"point_index", sp.point_index},
            {"bracket_arclength", {number(sp.bracket_arclength[0]), number(sp.bracket_arclength[1])}},
            {"arclength", number(sp.arclength)},
            {"converged", sp.converged},
            {"test_value", number(sp.test_value)},
            {"frequency", number(sp.frequency)},
            {"lyapunov", number(sp.lyapunov)},
            {"fold_coefficient", number(sp.fold_coefficient)},
            {"tangent", vectorJson(sp.tangent)},
            {"branch_direction", vectorJson(sp.branch_direction)},
            {"second_parameter", sp.second_parameter},
            {"note", sp.note}};
}

namespace {

json branchJson(const DynamicalSystem& system, const Branch& b, bool with_points) {
    json points = json::array();
    for (size_t i = 0; with_points && i < b.points.size(); ++i) {
        const BranchPoint& p = b.points[i];
        json row = json::object();
        row["parameter"] = number(p.parameter);
        row["state"] = vectorJson(p.state);
        row["arclength"] = number(p.arclength);
        row["stability"] = stabilityJson(p.stability);
        row["newton_iterations"] = p.newton_iterations;
        row["continuation_variable"] = p.continuation_variable;
        if (p.eigenvalues.size() > 0) row["eigenvalues"] = eigenJson(p.eigenvalues);
        points.push_back(std::move(row));
    }
    json specials = json::array();
    for (const auto& sp : b.special_points) specials.push_back(toJson(system, sp));
    return {{"system", b.system_name},
            {"free_parameter", system.parameters()[static_cast<size_t>(b.free_parameter)].name},
            {"free_parameter_index", b.free_parameter},
            {"parameters", vectorJson(b.parameters)},
            {"parameters_display", namedDisplay(system.parameters(), b.parameters)},
            {"parameter_min", number(b.parameter_min)},
            {"parameter_max", number(b.parameter_max)},
            {"state_min", vectorJson(b.state_min)},
            {"state_max", vectorJson(b.state_max)},
            {"state_scale", vectorJson(b.state_scale)},
            {"parameter_scale", b.parameter_scale},
            {"arclength", "sqrt(sum (dx_i/state_scale_i)^2 + (dp/parameter_scale)^2), internal units"},
            {"options", toJson(b.options)},
            {"start_index", b.start_index},
            {"stop_forward", std::string(toString(b.stop_forward))},
            {"stop_backward", std::string(toString(b.stop_backward))},
            {"stop_detail", b.stop_detail},
            {"points", std::move(points)},
            {"special_points", std::move(specials)}};
}

json curveJson(const DynamicalSystem& system, const Curve& c, bool with_points) {
    json points = json::array();
    for (const CurvePoint& p : c.points) {
        if (!with_points) break;
        json row = json::object();
        row["parameters"] = json::array({number(p.parameters[0]), number(p.parameters[1])});
        row["state"] = vectorJson(p.state);
        row["arclength"] = number(p.arclength);
        row["kappa"] = number(p.kappa);
        row["frequency"] = number(p.frequency);
        row["lyapunov"] = number(p.lyapunov);
        row["fold_coefficient"] = number(p.fold_coefficient);
        row["stability"] = stabilityJson(p.stability);
        points.push_back(std::move(row));
    }
    json specials = json::array();
    for (const auto& sp : c.special_points) specials.push_back(toJson(system, sp));
    const auto& vars = system.parameters();
    return {{"system", c.system_name},
            {"type", std::string(toString(c.type))},
            {"free_parameters",
             {vars[static_cast<size_t>(c.free_parameters[0])].name,
              vars[static_cast<size_t>(c.free_parameters[1])].name}},
            {"free_parameter_indices", {c.free_parameters[0], c.free_parameters[1]}},
            {"parameters", vectorJson(c.parameters)},
            {"state_scale", vectorJson(c.state_scale)},
            {"parameter_scale", {c.parameter_scale[0], c.parameter_scale[1]}},
            {"options", toJson(c.options)},
            {"start_index", c.start_index},
            {"stop_forward", std::string(toString(c.stop_forward))},
            {"stop_backward", std::string(toString(c.stop_backward))},
            {"stop_detail", c.stop_detail},
            {"points", std::move(points)},
            {"special_points", std::move(specials)}};
}

json results(const DynamicalSystem& system, const std::vector<Branch>& branches,
             const std::vector<Curve>& curves, bool with_points) {
    json out = {{"system", system.name()}, {"branches", json::array()}, {"curves", json::array()},
                {"special_points", json::array()}};
    for (const auto& b : branches) {
        out["branches"].push_back(branchJson(system, b, with_points));
        for (const auto& sp : b.special_points) out["special_points"].push_back(toJson(system, sp));
    }
    for (const auto& c : curves) {
        out["curves"].push_back(curveJson(system, c, with_points));
        for (const auto& sp : c.special_points) out["special_points"].push_back(toJson(system, sp));
    }
    return out;
}

}  // namespace

json toJson(const DynamicalSystem& system, const Branch& b) { return branchJson(system, b, true); }

json toJson(const DynamicalSystem& system, const Curve& c) { return curveJson(system, c, true); }

json resultsJson(const DynamicalSystem& system, const std::vector<Branch>& branches,
                 const std::vector<Curve>& curves) {
    return results(system, branches, curves, true);
}

json resultsJsonWithoutPoints(const DynamicalSystem& system, const std::vector<Branch>& branches,
                              const std::vector<Curve>& curves) {
    return results(system, branches, curves, false);
}

void writeResultsJson(const std::filesystem::path& path, const DynamicalSystem& system,
                      const std::vector<Branch>& branches, const std::vector<Curve>& curves) {
    const json document = resultsJsonWithoutPoints(system, branches, curves);
    writeFileAtomically(path, documentText(document, resultPointsText(document, branches, curves)));
}

ContinuationOptions optionsFromJson(const json& j, const std::string& where) {
    if (!j.is_object()) throw InputError(where + ": options must be a JSON object");
    ContinuationOptions o;
    o.ds = field(j, "ds", where, o.ds);
    o.ds_min = field(j, "ds_min", where, o.ds_min);
    o.ds_max = field(j, "ds_max", where, o.ds_max);
    o.step_growth = field(j, "step_growth", where, o.step_growth);
    o.max_angle_rad = field(j, "max_angle_rad", where, o.max_angle_rad);
    o.newton_tolerance = field(j, "newton_tolerance", where, o.newton_tolerance);
    o.newton_max_iterations = field(j, "newton_max_iterations", where, o.newton_max_iterations);
    o.max_steps = field(j, "max_steps", where, o.max_steps);
    o.method = parseContinuationMethod(field<std::string>(j, "method", where, "pseudo-arclength"),
                                       where + ": /method");
    o.detection = parseDetectionLevel(field<std::string>(j, "detection", where, "locate"),
                                      where + ": /detection");
    o.detect_fold = field(j, "detect_fold", where, o.detect_fold);
    o.detect_hopf = field(j, "detect_hopf", where, o.detect_hopf);
    o.detect_branch_point = field(j, "detect_branch_point", where, o.detect_branch_point);
    o.store_eigenvalues = field(j, "store_eigenvalues", where, o.store_eigenvalues);
    o.compute_eigenvectors = field(j, "compute_eigenvectors", where, o.compute_eigenvectors);
    o.locate_tolerance = field(j, "locate_tolerance", where, o.locate_tolerance);
    o.locate_max_iterations = field(j, "locate_max_iterations", where, o.locate_max_iterations);
    o.scaling = parseScalingMode(field<std::string>(j, "scaling", where, "internal"),
                                 where + ": /scaling");
    o.state_scale = field(j, "state_scale", where, o.state_scale);
    o.parameter_scale = field(j, "parameter_scale", where, o.parameter_scale);
    try {
        o.validate();
    } catch (const InputError& e) {
        throw InputError(where + ": " + e.what());
    }
    return o;
}

SpecialPoint specialPointFromJson(const json& j, const std::string& where) {
    if (!j.is_object()) throw InputError(where + ": special point must be a JSON object");
    SpecialPoint sp;
    if (!j.contains("type")) throw InputError(where + ": /type: missing");
    sp.type = parseSpecialPointType(field<std::string>(j, "type", where, ""), where + ": /type");
    sp.state = vectorField(j, "state", where);
    sp.parameters = vectorField(j, "parameters", where);
    if (sp.state.size() == 0) throw InputError(where + ": /state: missing or empty");
    if (sp.parameters.size() == 0) throw InputError(where + ": /parameters: missing or empty");
    if (!sp.state.allFinite() || !sp.parameters.allFinite()) {
        throw InputError(where + ": /state or /parameters contains null or non-finite values");
    }
    sp.converged = field(j, "converged", where, false);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    sp.frequency = field(j, "frequency", where, nan);
    sp.lyapunov = field(j, "lyapunov", where, nan);
    sp.fold_coefficient = field(j, "fold_coefficient", where, nan);
    sp.arclength = field(j, "arclength", where, nan);
    sp.tangent = vectorField(j, "tangent", where);
    sp.branch_direction = vectorField(j, "branch_direction", where);
    sp.second_parameter = field<Eigen::Index>(j, "second_parameter", where, -1);
    sp.point_index = field<std::size_t>(j, "point_index", where, 0);
    sp.note = field<std::string>(j, "note", where, "");
    if (j.contains("stability") && j.at("stability").is_object()) {
        const json& s = j.at("stability");
        sp.stability.label = field<std::string>(s, "label", where + ": /stability", "");
        sp.stability.n_unstable_real = field(s, "n_unstable_real", where + ": /stability", 0);
        sp.stability.n_unstable_complex = field(s, "n_unstable_complex", where + ": /stability", 0);
        sp.stability.n_critical_real = field(s, "n_critical_real", where + ": /stability", 0);
        sp.stability.n_critical_complex = field(s, "n_critical_complex", where + ": /stability", 0);
    }
    return sp;
}

}  // namespace spinscape::core::continuation
