#include "spinscape/core/simulation/DerivedOutputs.h"

#include <cmath>

#include "spinscape/core/Error.h"

namespace spinscape::core {
namespace {
enum FlightCode {
    kAlpha, kBeta, kV, kAlphaDot, kBetaDot, kVDot, kAx, kAy, kAz, kNz, kGamma, kTurns, kOmega,
    kKE, kKEDot, kSpinEnergy
};
Variable make(const std::string& name, const std::string& unit, const std::string& display,
              double scale, const std::string& description) {
    Variable v{name, unit, display, scale};
    v.description = description;
    return v;
}
const Variable* findVar(const DynamicalSystem& s, const std::string& name) {
    if (auto i = s.stateIndex(name)) return &s.states()[*i];
    if (auto i = s.parameterIndex(name)) return &s.parameters()[*i];
    return nullptr;
}
}  // namespace

void DerivedOutputs::add(Variable v, Kind kind, int index) {
    if (column(v.name) >= 0) return;  // a state of that name already covers it
    columns_.push_back(std::move(v));
    kinds_.push_back({kind, index});
}

int DerivedOutputs::column(const std::string& name) const {
    for (size_t i = 0; i < columns_.size(); ++i)
        if (columns_[i].name == name) return static_cast<int>(i);
    return -1;
}

DerivedOutputs::DerivedOutputs(const ControlledSystem& rhs,
                               std::optional<InertiaProperties> inertia,
                               std::optional<SpinReference> spin, double psi0)
    : rhs_(rhs), inertia_(inertia), psi0_(psi0) {
    const DynamicalSystem& sys = rhs.system();
    for (int i = 0; i < static_cast<int>(sys.stateCount()); ++i)
        add(sys.states()[i], Kind::State, i);
    const auto& kin = rhs.kinematics();
    if (kin.isFlight()) {
        const Variable* speed = findVar(sys, "V");
        if (!speed) speed = findVar(sys, "u");
        const double vs = speed ? speed->display_per_internal : 1.0;
        const std::string vu = speed ? speed->display_unit : "m/s";
        const Variable* length = findVar(sys, "h");
        const double ls = length ? length->display_per_internal : vs;
        const std::string lu = length ? length->display_unit : (vu == "ft/s" ? "ft" : "m");
        const auto& aux = kin.auxiliaries();
        for (size_t k = 0; k < aux.size(); ++k) {
            const bool angle = aux[k] <= FlightKinematics::kPsi;
            add(angle ? make(FlightKinematics::auxName(aux[k]), "rad", "deg", kDegPerRad,
                             "auxiliary (integrated from the Euler kinematics)")
                      : make(FlightKinematics::auxName(aux[k]), "m", lu, ls,
                             "auxiliary (integrated from the earth-axis velocity)"),
                Kind::Aux, static_cast<int>(k));
        }
        add(make("alpha", "rad", "deg", kDegPerRad, "angle of attack"), Kind::Flight, kAlpha);
        add(make("beta", "rad", "deg", kDegPerRad, "sideslip"), Kind::Flight, kBeta);
        add(make("V", "m/s", vu, vs, "airspeed"), Kind::Flight, kV);
        add(make("alphadot", "rad/s", "deg/s", kDegPerRad, ""), Kind::Flight, kAlphaDot);
        add(make("betadot", "rad/s", "deg/s", kDegPerRad, ""), Kind::Flight, kBetaDot);
        add(make("Vdot", "m/s^2", vu + "/s", vs, ""), Kind::Flight, kVDot);
        add(make("ax", "g", "g", 1.0, "specific force along body x / g"), Kind::Flight, kAx);
        add(make("ay", "g", "g", 1.0, "specific force along body y / g"), Kind::Flight, kAy);
        add(make("az", "g", "g", 1.0, "specific force along body z / g (-1 level)"),
            Kind::Flight, kAz);
        add(make("n_z", "g", "g", 1.0, "normal load factor -az (+1 level)"), Kind::Flight, kNz);
        add(make("gamma", "rad", "deg", kDegPerRad, "flight-path angle"), Kind::Flight, kGamma);
        add(make("turns", "1", "1", 1.0, "spin turns (psi - psi0)/360 deg"), Kind::Flight,
            kTurns);
        add(make("omega", "rad/s", "deg/s", kDegPerRad, "|(p, q, r)|"), Kind::Flight, kOmega);
        if (inertia_) {
            add(make("KE", "J", "J", 1.0, "kinetic energy (BACTM E.9)"), Kind::Flight, kKE);
            add(make("KEdot", "W", "W", 1.0, "rate of kinetic energy (BACTM E.10)"),
                Kind::Flight, kKEDot);
            add(make("spin_energy", "J", "J", 1.0, "1/2 I_v omega^2 (BACTM E.14)"),
                Kind::Flight, kSpinEnergy);
        }
    }
    for (size_t k = 0; k < rhs.schedule().channels.size(); ++k) {
        Variable v = sys.parameters()[rhs.channelParameter(k)];
        add(v, Kind::Control, static_cast<int>(k));
        if (rhs.schedule().channels[k].hasActuator()) {
            v.name += "_cmd";
            v.description = "limited command before the actuator";
            add(v, Kind::Command, static_cast<int>(k));
        }
    }
    for (int i = 0; i < static_cast<int>(sys.outputs().size()); ++i)
        add(sys.outputs()[i], Kind::ModelOutput, i);
    if (spin) {
        for (const auto& e : spin->entries) {
            const int c = column(e.name);
            if (c < 0) throw InputError("spin_state: unknown quantity '" + e.name + "'");
            spin_.push_back({c, e});
        }
        add(make("dspin", "1", "1", 1.0, "distance to the spin state (BACTM E.13)"), Kind::Spin, 0);
    }
    for (const auto& k : kinds_) model_outputs_used_ = model_outputs_used_ || k.kind == Kind::ModelOutput;
    p_.resize(sys.parameterCount());
    commands_.resize(static_cast<Eigen::Index>(rhs.schedule().channels.size()));
    outputs_.resize(static_cast<Eigen::Index>(sys.outputs().size()));
}

double DerivedOutputs::flightValue(int k, const FlightState& s, const FlightRates& d,
                                   double g) const {
    // sin/cos of theta and phi come with the rates (FlightKinematics computed them).
    const double st = d.sin_theta, ct = d.cos_theta, sp = d.sin_phi, cp = d.cos_phi;
    switch (k) {
        case kAlpha: return s.alpha;
        case kBeta: return s.beta;
        case kV: return s.V;
        case kAlphaDot: return d.alphadot;
        case kBetaDot: return d.betadot;
        case kVDot: return d.Vdot;
        case kAx: return (d.udot + s.q * s.w - s.r * s.v) / g + st;
        case kAy: return (d.vdot + s.r * s.u - s.p * s.w) / g - ct * sp;
        case kAz:
        case kNz: {
            const double az = (d.wdot + s.p * s.v - s.q * s.u) / g - ct * cp;
            return k == kAz ? az : -az;
        }
        case kGamma: return s.V > 0 ? std::asin(std::clamp(d.hdot / s.V, -1.0, 1.0)) : 0.0;
        case kTurns: return (s.psi - psi0_) / (2.0 * kPi);
        case kOmega: return std::sqrt(s.p * s.p + s.q * s.q + s.r * s.r);
        default: break;
    }
    const InertiaProperties& m = *inertia_;
    if (k == kKE)
        return 0.5 * m.mass_kg * s.V * s.V +
               0.5 * (m.Ix * s.p * s.p + m.Iy * s.q * s.q + m.Iz * s.r * s.r) - m.Ixz * s.p * s.r;
    if (k == kKEDot)
        return m.mass_kg * s.V * d.Vdot + m.Ix * s.p * d.pdot + m.Iy * s.q * d.qdot +
               m.Iz * s.r * d.rdot - m.Ixz * (d.pdot * s.r + s.p * d.rdot);
    // I_v = k^T I k with k the earth vertical in body axes (-sin th, sin ph cos th, cos ph cos th).
    const double Iv = m.Ix * st * st + (m.Iy * sp * sp + m.Iz * cp * cp) * ct * ct +
                      2.0 * m.Ixz * st * ct * cp;
    return 0.5 * Iv * (s.p * s.p + s.q * s.q + s.r * s.r);
}

void DerivedOutputs::evaluate(double t, ConstVectorRef z, ConstVectorRef dz, double* row) const {
    const DynamicalSystem& sys = rhs_.system();
    const Eigen::Index n = sys.stateCount();
    FlightState s;
    FlightRates d;
    const bool flight = rhs_.kinematics().isFlight();
    if (flight) rhs_.flightAt(z, dz.head(n), s, d);
    const double g = rhs_.kinematics().gravity(rhs_.fixedParameters());
    rhs_.parametersAt(t, z, p_);
    if (commands_.size() > 0) rhs_.commandsAt(t, z, commands_);
    // Model outputs cost an evaluation; skip them when every one is shadowed by a column.
    if (model_outputs_used_) sys.evaluateOutputs(z.head(n), p_, outputs_);
    const Eigen::Index aux0 = n + rhs_.actuatorCount();
    for (size_t c = 0; c < kinds_.size(); ++c) {
        const Column& k = kinds_[c];
        switch (k.kind) {
            case Kind::State: row[c] = z[k.index]; break;
            case Kind::Aux: row[c] = z[aux0 + k.index]; break;
            case Kind::Flight: row[c] = flightValue(k.index, s, d, g); break;
            case Kind::Control: row[c] = p_[rhs_.channelParameter(k.index)]; break;
            case Kind::Command: row[c] = commands_[k.index]; break;
            case Kind::ModelOutput: row[c] = outputs_[k.index]; break;
            case Kind::Spin: {
                double sum = 0.0;
                for (const auto& [col, e] : spin_) {
                    const double x = (row[col] - e.value) / e.scale;
                    sum += x * x;
                }
                row[c] = std::sqrt(sum);
                break;
            }
        }
    }
}

bool DerivedOutputs::isStateColumn(int c) const {
    const Kind k = kinds_[static_cast<size_t>(c)].kind;
    return k == Kind::State || k == Kind::Aux;
}

double DerivedOutputs::valueFromState(int c, ConstVectorRef z) const {
    const Column& k = kinds_[static_cast<size_t>(c)];
    if (k.kind == Kind::State) return z[k.index];
    return z[rhs_.system().stateCount() + rhs_.actuatorCount() + k.index];
}

}  // namespace spinscape::core
