#include "spinscape/core/trim/TrimConditions.h"

#include <algorithm>
#include <cmath>

#include "spinscape/core/Error.h"
#include "spinscape/core/models/AircraftFormulations.h"

namespace spinscape::core {

std::optional<TrimCondition> parseTrimCondition(const std::string& name) {
    if (name == "level") return TrimCondition::Level;
    if (name == "climb" || name == "descent") return TrimCondition::Climb;
    if (name == "turn") return TrimCondition::Turn;
    if (name == "roll" || name == "velocity-vector-roll") return TrimCondition::VelocityVectorRoll;
    if (name == "equilibrium" || name == "spin") return TrimCondition::Equilibrium;
    return std::nullopt;
}

std::string toString(TrimCondition c) {
    switch (c) {
        case TrimCondition::Level: return "level";
        case TrimCondition::Climb: return "climb";
        case TrimCondition::Turn: return "turn";
        case TrimCondition::VelocityVectorRoll: return "roll";
        default: return "equilibrium";
    }
}

namespace {

struct WindIndices {
    Eigen::Index p, q, r, alpha, beta;
    std::optional<Eigen::Index> V, theta, phi;
};

WindIndices windIndices(const DynamicalSystem& s, const std::string& condition) {
    for (const char* n : {"p", "q", "r", "alpha", "beta"})
        if (!s.stateIndex(n))
            throw InputError("trim condition '" + condition + "' needs the wind-axis states (p, q, r, alpha, "
                             "beta, ...); " + s.name() + " has no state '" + n + "'");
    return {*s.stateIndex("p"), *s.stateIndex("q"), *s.stateIndex("r"), *s.stateIndex("alpha"),
            *s.stateIndex("beta"), s.stateIndex("V"), s.stateIndex("theta"), s.stateIndex("phi")};
}

// Flight-path sine from wind-axis states (Jahnke's kinematics; h_dot / V).
double flightPathSine(const Vector& x, const WindIndices& w) {
    const double a = x[w.alpha], b = x[w.beta], th = x[*w.theta], ph = x[*w.phi];
    return std::cos(a) * std::cos(b) * std::sin(th) -
           (std::sin(ph) * std::sin(b) + std::cos(ph) * std::sin(a) * std::cos(b)) * std::cos(th);
}

TrimUnknown parameterUnknown(const DynamicalSystem& s, const std::string& name) {
    return {false, s.requireParameterIndex(name)};
}

void allStatesUnknown(const DynamicalSystem& s, TrimProblem& pr) {
    for (Eigen::Index i = 0; i < s.stateCount(); ++i) pr.unknowns.push_back({true, i});
}

// Level, climb and turn on the 8-state wind-axis set: 12 unknowns (8 states, 4 controls),
// 8 + 4 equations (V, gamma, and two lateral conditions).
void aircraftFlight(const DynamicalSystem& s, const TrimSpec& spec, TrimProblem& pr) {
    const std::string cname = toString(spec.condition);
    const WindIndices w = windIndices(s, cname);
    if (!w.V || !w.theta || !w.phi)
        throw InputError("trim condition '" + cname + "' needs speed and attitude states (V, theta, phi): "
                         "use the wind8 formulation (" + s.name() + " has none)");
    allStatesUnknown(s, pr);
    for (const char* n : {"delta_e", "delta_a", "delta_r", "thrust"}) pr.unknowns.push_back(parameterUnknown(s, n));
    Vector& x = pr.x0;
    Vector& p = pr.p0;
    const double V0 = std::isnan(spec.V_mps) ? x[*w.V] : spec.V_mps;
    if (!(V0 > 0)) throw InputError("trim: the speed V must be positive");
    const double gamma0 = spec.condition == TrimCondition::Climb ? spec.gamma_rad : 0.0;
    double bank = 0.0;
    if (spec.condition == TrimCondition::Turn) {
        if (!std::isnan(spec.load_factor)) {
            if (!(spec.load_factor >= 1.0)) throw InputError("trim turn: load factor must be >= 1");
            bank = std::acos(1.0 / spec.load_factor);  // level coordinated turn: n = 1/cos(phi)
        } else if (!std::isnan(spec.bank_rad)) {
            bank = spec.bank_rad;
        } else {
            throw InputError("trim turn: give a bank angle or a load factor");
        }
        if (!(std::abs(bank) < kPi / 2 - 1e-3)) throw InputError("trim turn: bank must be below 90 deg");
    }
    // Initial guess: a few degrees of alpha, theta = alpha + gamma, the turn rates of a
    // coordinated turn at the bank, some thrust.
    x[*w.V] = V0;
    if (x[w.alpha] == 0.0) x[w.alpha] = 4.0 / kDegPerRad;
    x[*w.theta] = x[w.alpha] + gamma0;
    x[*w.phi] = bank;
    x[w.beta] = 0.0;
    const auto g_index = s.parameterIndex("g");
    const double g = g_index ? p[*g_index] : 9.80665;
    const double omega = g * std::tan(bank) / V0;
    x[w.p] = -omega * std::sin(x[*w.theta]);
    x[w.q] = omega * std::sin(bank) * std::cos(x[*w.theta]);
    x[w.r] = omega * std::cos(bank) * std::cos(x[*w.theta]);
    const Eigen::Index ti = s.requireParameterIndex("thrust");
    if (p[ti] == 0.0)
        if (auto data = aircraftDataOf(s)) p[ti] = 0.1 * data->mass.mass_kg * g;
    pr.constraints.push_back({"V", [i = *w.V, V0](const Vector& xx, const Vector&) { return xx[i] - V0; }});
    pr.constraints.push_back({"gamma", [w, gamma0](const Vector& xx, const Vector&) {
                                  return flightPathSine(xx, w) - std::sin(gamma0);
                              }});
    pr.constraints.push_back({"phi", [i = *w.phi, bank](const Vector& xx, const Vector&) { return xx[i] - bank; }});
    if (spec.condition == TrimCondition::Turn) {
        pr.constraints.push_back({"beta", [i = w.beta](const Vector& xx, const Vector&) { return xx[i]; }});
    } else {
        // Straight: no heading rate (Jahnke eq. 2.9), times cos(theta) to stay smooth.
        pr.constraints.push_back({"psi_dot", [w](const Vector& xx, const Vector&) {
                                      return xx[w.q] * std::sin(xx[*w.phi]) + xx[w.r] * std::cos(xx[*w.phi]);
                                  }});
    }
}

void velocityVectorRoll(const DynamicalSystem& s, const TrimSpec& spec, TrimProblem& pr) {
    const WindIndices w = windIndices(s, "roll");
    if (w.theta)
        throw InputError("a steady velocity-vector roll is a pseudo-steady state (g = 0): use the wind5 or "
                         "wind6 formulation, not " + s.name());
    allStatesUnknown(s, pr);
    pr.unknowns.push_back(parameterUnknown(s, "delta_a"));
    pr.unknowns.push_back(parameterUnknown(s, "delta_r"));
    const double pw = spec.roll_rate_radps;
    if (pr.x0[w.p] == 0.0) pr.x0[w.p] = pw;
    pr.constraints.push_back({"p_wind", [w, pw](const Vector& x, const Vector&) {
                                  const double a = x[w.alpha], b = x[w.beta];
                                  return x[w.p] * std::cos(a) * std::cos(b) + x[w.q] * std::sin(b) +
                                         x[w.r] * std::sin(a) * std::cos(b) - pw;
                              }});
    pr.constraints.push_back({"beta", [i = w.beta](const Vector& x, const Vector&) { return x[i]; }});
}

}  // namespace

TrimProblem makeTrimProblem(const DynamicalSystem& system, const Vector& x, const Vector& p,
                            const TrimSpec& spec) {
    TrimProblem pr;
    pr.system = &system;
    pr.condition = toString(spec.condition);
    pr.x0 = x;
    pr.p0 = p;
    switch (spec.condition) {
        case TrimCondition::Level:
        case TrimCondition::Climb:
        case TrimCondition::Turn: aircraftFlight(system, spec, pr); break;
        case TrimCondition::VelocityVectorRoll: velocityVectorRoll(system, spec, pr); break;
        default:
            allStatesUnknown(system, pr);
            for (const auto& name : spec.free_parameters) pr.unknowns.push_back(parameterUnknown(system, name));
            break;
    }
    return pr;
}

TrimResult trim(const DynamicalSystem& system, const Vector& x, const Vector& p, const TrimSpec& spec,
                const TrimOptions& options) {
    return solveTrim(makeTrimProblem(system, x, p, spec), options);
}

namespace {

std::pair<double, double> defaultBox(const Variable& v) {
    const double inf_cap = 1e6;
    double lo = v.lower, hi = v.upper;
    if (v.unit == "rad") lo = std::max(lo, -kPi / 2), hi = std::min(hi, kPi / 2);
    else if (v.unit == "rad/s") lo = std::max(lo, -3.0), hi = std::min(hi, 3.0);
    else if (v.unit == "m/s" && v.default_value > 0) lo = 0.3 * v.default_value, hi = 2.0 * v.default_value;
    lo = std::max(lo, -inf_cap);
    hi = std::min(hi, inf_cap);
    if (!(lo < hi)) lo = v.default_value - 1.0, hi = v.default_value + 1.0;
    return {lo, hi};
}

bool same(const Vector& a, const Vector& b, double tol) {
    for (Eigen::Index i = 0; i < a.size(); ++i)
        if (std::abs(a[i] - b[i]) > tol * std::max(1.0, std::abs(a[i]))) return false;
    return true;
}

}  // namespace

std::vector<FoundEquilibrium> multiStartEquilibria(const DynamicalSystem& system, const Vector& p,
                                                   const MultiStartOptions& o, const TrimOptions& to) {
    const Eigen::Index n = system.stateCount();
    std::vector<std::pair<double, double>> box = o.box;
    if (box.empty())
        for (const auto& v : system.states()) box.push_back(defaultBox(v));
    if (static_cast<Eigen::Index>(box.size()) != n)
        throw InputError("multi-start: the sampling box needs one range per state");
    std::mt19937 rng(o.seed);
    std::vector<FoundEquilibrium> found;
    TrimSpec spec;
    for (int k = 0; k < o.starts; ++k) {
        Vector x(n);
        for (Eigen::Index i = 0; i < n; ++i)
            x[i] = std::uniform_real_distribution<double>(box[static_cast<size_t>(i)].first,
                                                          box[static_cast<size_t>(i)].second)(rng);
        TrimResult r = trim(system, x, p, spec, to);
        if (!(r.residual_norm < to.tolerance)) continue;
        if (!o.keep_out_of_range) {
            bool inside = true;
            for (Eigen::Index i = 0; i < n; ++i) {
                const Variable& v = system.states()[static_cast<size_t>(i)];
                inside = inside && r.x[i] >= v.lower && r.x[i] <= v.upper;
            }
            if (!inside) continue;
        }
        bool merged = false;
        for (auto& f : found) {
            if (same(f.result.x, r.x, o.merge_tolerance)) { ++f.hits; merged = true; break; }
            if (!o.merge_mirrors) continue;
            for (const auto& sym : system.symmetries()) {
                if (!same(sym.applyToParameters(p), p, 1e-14)) continue;
                if (same(sym.applyToState(r.x), f.result.x, o.merge_tolerance)) {
                    ++f.hits;
                    f.has_mirror = true;
                    merged = true;
                    break;
                }
            }
            if (merged) break;
        }
        if (!merged) {
            FoundEquilibrium fe{std::move(r)};
            // A point that is not its own mirror image has a distinct twin.
            for (const auto& sym : system.symmetries())
                if (same(sym.applyToParameters(p), p, 1e-14) &&
                    !same(sym.applyToState(fe.result.x), fe.result.x, o.merge_tolerance))
                    fe.has_mirror = true;
            found.push_back(std::move(fe));
        }
    }
    std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.hits > b.hits; });
    return found;
}

}  // namespace spinscape::core
