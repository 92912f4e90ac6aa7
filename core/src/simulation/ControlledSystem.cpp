#include "spinscape/core/simulation/ControlledSystem.h"

#include <algorithm>
#include <cmath>

#include "spinscape/core/Error.h"

namespace spinscape::core {
namespace {
// FlightState fields addressable by name from a feedback term.
constexpr const char* kFlightNames[] = {"alpha", "beta", "V", "p", "q", "r", "phi",
                                        "theta", "psi", "x", "y", "h"};
double flightField(const FlightState& s, int k) {
    const double values[] = {s.alpha, s.beta, s.V, s.p, s.q, s.r,
                             s.phi, s.theta, s.psi, s.x, s.y, s.h};
    return values[k];
}
}  // namespace

ControlledSystem::ControlledSystem(const DynamicalSystem& system, Vector parameters,
                                   ControlSchedule schedule, double reference_speed)
    : system_(system), kinematics_(system, reference_speed), schedule_(std::move(schedule)),
      p0_(std::move(parameters)) {
    n_ = system.stateCount();
    naux_ = static_cast<Eigen::Index>(kinematics_.auxiliaries().size());
    if (p0_.size() != system.parameterCount())
        throw InputError("simulation: " + std::to_string(p0_.size()) + " parameter values for " +
                         system.name() + ", which has " +
                         std::to_string(system.parameterCount()));
    for (const auto& spec : schedule_.channels) {
        const std::string where = "controls/" + spec.parameter;
        Channel c;
        c.parameter = system.requireParameterIndex(spec.parameter);
        for (const auto& other : channels_)
            if (other.parameter == c.parameter)
                throw InputError(where + ": parameter is driven by two channels");
        const Variable& var = system.parameters()[c.parameter];
        c.lo = std::max(spec.min, var.lower);
        c.hi = std::min(spec.max, var.upper);
        if (c.lo > c.hi) throw InputError(where + ": min > max after the model's limits");
        if (spec.hasActuator()) c.actuator = static_cast<int>(nact_++);
        for (const auto& term : spec.feedback) {
            Term t;
            t.of = resolve(term.of, where + "/feedback");
            if (!term.scheduled_by.empty()) {
                t.scheduled = true;
                t.by = resolve(term.scheduled_by, where + "/feedback/schedule");
            }
            c.terms.push_back(t);
        }
        channels_.push_back(std::move(c));
    }
    p_ = p0_;
    cmd_.resize(channels_.size());
    // The flight state costs trigonometry on every evaluation; skip it when nothing reads it.
    needs_flight_state_ = naux_ > 0;
    for (const Channel& c : channels_)
        for (const Term& t : c.terms)
            needs_flight_state_ = needs_flight_state_ || t.of.source == Source::FlightQuantity ||
                                  (t.scheduled && t.by.source == Source::FlightQuantity);
}

ControlledSystem::Ref ControlledSystem::resolve(const std::string& name,
                                                const std::string& where) const {
    if (kinematics_.isFlight()) {
        for (int k = 0; k < static_cast<int>(std::size(kFlightNames)); ++k)
            if (name == kFlightNames[k]) return {Source::FlightQuantity, k};
    }
    if (auto i = system_.stateIndex(name)) return {Source::State, static_cast<int>(*i)};
    if (auto i = system_.parameterIndex(name)) return {Source::Parameter, static_cast<int>(*i)};
    throw InputError(where + ": unknown quantity '" + name +
                     "' (a state, parameter, or alpha/beta/V/p/q/r/phi/theta/psi/h/x/y)");
}

double ControlledSystem::value(const Ref& ref, const double* x, const FlightState& s,
                               const Vector& p) const {
    switch (ref.source) {
        case Source::FlightQuantity: return flightField(s, ref.index);
        case Source::State: return x[ref.index];
        case Source::Parameter: return p[ref.index];
    }
    return 0.0;
}

void ControlledSystem::evaluateControls(double t, const double* z, double* cmd) const {
    if (t == left_limit_at_) t -= 1e-9 * std::max(1.0, std::abs(t));
    p_ = p0_;
    if (needs_flight_state_) kinematics_.state(z, p0_, z + n_ + nact_, s_);
    for (size_t k = 0; k < channels_.size(); ++k) {
        const Channel& c = channels_[k];
        const ControlChannel& spec = schedule_.channels[k];
        double u = (spec.base_is_initial ? p0_[c.parameter] : spec.base) + spec.command.value(t);
        for (size_t j = 0; j < c.terms.size(); ++j) {
            const FeedbackTerm& term = spec.feedback[j];
            double gain = term.gain;
            if (c.terms[j].scheduled)
                gain *= interpolateTable(term.schedule, value(c.terms[j].by, z, s_, p_));
            u += gain * (value(c.terms[j].of, z, s_, p_) - term.reference.value(t));
        }
        u = std::clamp(u, c.lo, c.hi);
        if (cmd) cmd[k] = u;
        p_[c.parameter] = c.actuator >= 0 ? z[n_ + c.actuator] : u;
    }
}

void ControlledSystem::operator()(double t, ConstVectorRef z, VectorRef dz) const {
    evaluateControls(t, z.data(), cmd_.data());
    for (size_t k = 0; k < channels_.size(); ++k) {
        const Channel& c = channels_[k];
        if (c.actuator < 0) continue;
        const ControlChannel& spec = schedule_.channels[k];
        // Rate-limited first-order actuator: a' = sat((c - a) / tau, +-rate limit).
        const double a = z[n_ + c.actuator];
        const double rate = (cmd_[k] - a) / spec.actuatorTimeConstant();
        dz[n_ + c.actuator] = std::clamp(rate, -spec.rate_limit, spec.rate_limit);
    }
    system_.evaluate(z.head(n_), p_, dz.head(n_));
    if (naux_ > 0) {
        kinematics_.rates(s_, dz.data(), d_);
        kinematics_.auxiliaryRates(d_, dz.data() + n_ + nact_);
    }
}

Vector ControlledSystem::initialState(double t0, const Vector& x0) const {
    if (x0.size() != n_)
        throw InputError("simulation: initial state has " + std::to_string(x0.size()) +
                         " values, " + system_.name() + " has " + std::to_string(n_) + " states");
    Vector z = Vector::Zero(dimension());
    z.head(n_) = x0;
    const auto& aux = kinematics_.auxiliaries();
    for (size_t k = 0; k < aux.size(); ++k)
        z[n_ + nact_ + static_cast<Eigen::Index>(k)] = kinematics_.auxiliaryInitial(aux[k], p0_);
    // Actuators start at their command, channel by channel (a later channel may read an
    // earlier one's value), so a trimmed start has no actuator transient.
    for (size_t k = 0; k < channels_.size(); ++k) {
        evaluateControls(t0, z.data(), cmd_.data());
        if (channels_[k].actuator >= 0) z[n_ + channels_[k].actuator] = cmd_[k];
    }
    return z;
}

void ControlledSystem::parametersAt(double t, ConstVectorRef z, VectorRef p) const {
    evaluateControls(t, z.data(), cmd_.data());
    p = p_;
}

void ControlledSystem::commandsAt(double t, ConstVectorRef z, VectorRef commands) const {
    evaluateControls(t, z.data(), cmd_.data());
    for (size_t k = 0; k < channels_.size(); ++k) commands[static_cast<Eigen::Index>(k)] = cmd_[k];
}

void ControlledSystem::flightAt(ConstVectorRef z, ConstVectorRef f, FlightState& s,
                                FlightRates& d) const {
    kinematics_.state(z.data(), p0_, z.data() + n_ + nact_, s);
    kinematics_.rates(s, f.data(), d);
}

}  // namespace spinscape::core
