#include "spinscape/core/cycles/CycleIO.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "spinscape/core/io/AtomicFile.h"

namespace spinscape::core::cycles {

namespace {
using nlohmann::json;

std::string fmt(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.15g", v);
    return buf;
}
json number(double v) {
    return std::isfinite(v) ? json(v) : json(nullptr);
}
json vectorJson(const Vector& v) {
    json a = json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(number(v[i]));
    return a;
}
json named(const std::vector<Variable>& vars, const Vector& v) {
    json o = json::object();
    for (std::size_t i = 0; i < vars.size() && static_cast<Eigen::Index>(i) < v.size(); ++i) {
        o[vars[i].header()] = number(vars[i].toDisplay(v[static_cast<Eigen::Index>(i)]));
    }
    return o;
}
json multipliersJson(const Eigen::VectorXcd& mu) {
    json a = json::array();
    for (Eigen::Index i = 0; i < mu.size(); ++i) {
        a.push_back(json::array({number(mu[i].real()), number(mu[i].imag())}));
    }
    return a;
}

/// Special-point label per orbit row.
std::vector<std::string> rowLabels(const CycleFamily& f) {
    std::vector<std::string> labels(f.orbits.size());
    for (const CycleSpecialPoint& sp : f.special_points) {
        if (sp.index < labels.size()) {
            std::string& l = labels[sp.index];
            if (!l.empty()) l += '+';
            l += label(sp.type);
        }
    }
    return labels;
}

json orbitSamples(const DynamicalSystem& system, const CycleOrbit& o) {
    json s = json::object();
    if (o.orbit.nodes.size() == 0) return s;
    const Vector t = o.orbit.nodeTimes();
    s["t"] = vectorJson(t);
    s["time[s]"] = vectorJson(t * o.period());
    for (std::size_t i = 0; i < system.states().size(); ++i) {
        const Variable& v = system.states()[i];
        s[v.header()] = vectorJson(o.orbit.nodes.row(static_cast<Eigen::Index>(i)).transpose() *
                                   v.display_per_internal);
    }
    s["mesh"] = vectorJson(o.orbit.mesh);
    return s;
}

json orbitJson(const DynamicalSystem& system, const CycleFamily& f, const CycleOrbit& o,
               bool with_orbit) {
    const Variable& free = system.parameters()[static_cast<std::size_t>(f.free_parameter)];
    json j = {{"parameter", number(o.parameter())},
              {"parameter_display", number(free.toDisplay(o.parameter()))},
              {"period", number(o.period())},
              {"arclength", number(o.arclength)},
              {"amplitude_scaled", number(o.amplitude)},
              {"state_min", named(system.states(), o.state_min)},
              {"state_max", named(system.states(), o.state_max)},
              {"multipliers", multipliersJson(o.multipliers)},
              {"trivial_error", number(o.trivial_error)},
              {"stability",
               {{"label", o.stability.label},
                {"n_unstable_real", o.stability.n_unstable_real},
                {"n_unstable_complex", o.stability.n_unstable_complex}}},
              {"newton_iterations", o.newton_iterations}};
    if (with_orbit) j["orbit"] = orbitSamples(system, o);
    return j;
}
}  // namespace

std::string familyCsv(const DynamicalSystem& system, const CycleFamily& f) {
    std::ostringstream out;
    const Eigen::Index n = system.stateCount();
    out << "orbit";
    for (const auto& p : system.parameters()) out << ',' << p.header();
    out << ",period[s]";
    for (const auto& s : system.states()) {
        const std::string u = "[" + s.display_unit + "]";
        out << ',' << s.name << "_min" << u << ',' << s.name << "_max" << u << ',' << s.name
            << "_amplitude" << u;
    }
    out << ",stability,n_unstable_real,n_unstable_complex,trivial_error";
    for (Eigen::Index k = 0; k < n; ++k) out << ",mu" << k << "_re,mu" << k << "_im";
    out << ",special\n";
    const std::vector<std::string> labels = rowLabels(f);
    for (std::size_t r = 0; r < f.orbits.size(); ++r) {
        const CycleOrbit& o = f.orbits[r];
        Vector p = f.parameters;
        p[f.free_parameter] = o.parameter();
        out << r;
        for (std::size_t i = 0; i < system.parameters().size(); ++i) {
            out << ',' << fmt(system.parameters()[i].toDisplay(p[static_cast<Eigen::Index>(i)]));
        }
        out << ',' << fmt(o.period());
        for (Eigen::Index i = 0; i < n; ++i) {
            const Variable& v = system.states()[static_cast<std::size_t>(i)];
            out << ',' << fmt(v.toDisplay(o.state_min[i])) << ','
                << fmt(v.toDisplay(o.state_max[i])) << ','
                << fmt(0.5 * v.toDisplay(o.state_max[i] - o.state_min[i]));
        }
        out << ',' << o.stability.label << ',' << o.stability.n_unstable_real << ','
            << o.stability.n_unstable_complex << ',' << fmt(o.trivial_error);
        for (Eigen::Index k = 0; k < n; ++k) {
            const bool has = k < o.multipliers.size();
            out << ',' << fmt(has ? o.multipliers[k].real() : NAN) << ','
                << fmt(has ? o.multipliers[k].imag() : NAN);
        }
        out << ',' << labels[r] << '\n';
    }
    return out.str();
}

void writeFamilyCsv(const std::filesystem::path& path, const DynamicalSystem& system,
                    const CycleFamily& family) {
    writeFileAtomically(path, familyCsv(system, family));
}

json toJson(const CycleOptions& o) {
    return {{"ntst", o.ntst},
            {"ncol", o.ncol},
            {"ds", o.ds},
            {"ds_min", o.ds_min},
            {"ds_max", o.ds_max},
            {"step_growth", o.step_growth},
            {"newton_tolerance", o.newton_tolerance},
            {"newton_max_iterations", o.newton_max_iterations},
            {"max_steps", o.max_steps},
            {"adapt_every", o.adapt_every},
            {"detect_events", o.detect_events},
            {"locate_events", o.locate_events},
            {"locate_tolerance", o.locate_tolerance},
            {"max_period", number(o.max_period)},
            {"max_period_factor", o.max_period_factor},
            {"min_amplitude", o.min_amplitude},
            {"period_scale", o.period_scale},
            {"scaling", std::string(continuation::toString(o.scaling))}};
}

json toJson(const DynamicalSystem& system, const CycleFamily& f, bool with_orbits) {
    json orbits = json::array();
    for (const CycleOrbit& o : f.orbits) orbits.push_back(orbitJson(system, f, o, with_orbits));
    json specials = json::array();
    for (const CycleSpecialPoint& sp : f.special_points) {
        json s = orbitJson(system, f, sp.orbit, with_orbits);
        s["type"] = std::string(label(sp.type));
        s["orbit_index"] = sp.index;
        s["converged"] = sp.converged;
        s["test_value"] = number(sp.test_value);
        s["note"] = sp.note;
        specials.push_back(std::move(s));
    }
    const Variable& free = system.parameters()[static_cast<std::size_t>(f.free_parameter)];
    return {{"kind", "cycle-family"},
            {"system", f.system_name},
            {"free_parameter", free.name},
            {"free_parameter_index", f.free_parameter},
            {"parameters", vectorJson(f.parameters)},
            {"parameters_display", named(system.parameters(), f.parameters)},
            {"parameter_min", number(f.parameter_min)},
            {"parameter_max", number(f.parameter_max)},
            {"state_scale", vectorJson(f.state_scale)},
            {"period_scale", f.period_scale},
            {"parameter_scale", f.parameter_scale},
            {"options", toJson(f.options)},
            {"start", f.start},
            {"stop", std::string(toString(f.stop))},
            {"stop_detail", f.stop_detail},
            {"orbits", std::move(orbits)},
            {"special_points", std::move(specials)}};
}

}  // namespace spinscape::core::cycles
