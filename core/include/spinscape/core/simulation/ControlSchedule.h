#pragma once
// What drives the parameters of a system during a simulation: per parameter (delta_e,
// delta_a, delta_r, thrust, tv_yaw, ... - any parameter by name) an open-loop command, linear
// feedback on any state or flight quantity with scheduled gains, position limits, and an
// optional rate-limited first-order actuator. Warley eqs 14-15 are two channels:
//   delta_a = K1 p                     (feedback {of p, gain K1})
//   delta_r = K2 r - K3 (beta - beta_cmd(t))
//                                      (feedback {of r, gain K2}, {of beta, gain -K3,
//                                       reference beta_cmd(t)})
// and Warley's exhaust deflection (app. D subroutine VECTOR, beta_T = TVGAIN TVAU(alpha)
// delta_r) is a tv_yaw channel with feedback {of delta_r, gain TVGAIN, schedule TVAU(alpha)}.

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "spinscape/core/simulation/Signal.h"

namespace spinscape::core {

/// gain * schedule(scheduled_by) * (quantity - reference(t)), internal units.
struct FeedbackTerm {
    std::string of;      ///< state, flight quantity (alpha, beta, V, p, q, r, phi, theta, psi,
                         ///< h, x, y) or parameter (its value after earlier channels)
    double gain = 0.0;   ///< internal units of the channel per internal unit of `of`
    Signal reference;    ///< internal units of `of`
    std::string scheduled_by;  ///< quantity the gain is scheduled on; empty = constant gain
    std::vector<std::pair<double, double>> schedule;  ///< (quantity, multiplier), held outside
};

struct ControlChannel {
    std::string parameter;
    bool base_is_initial = true;  ///< base = the parameter's value at the start (e.g. trim)
    double base = 0.0;            ///< internal units, when !base_is_initial
    Signal command;               ///< added to the base
    std::vector<FeedbackTerm> feedback;
    double min = -std::numeric_limits<double>::infinity();  ///< position limits, internal
    double max = std::numeric_limits<double>::infinity();
    double rate_limit = std::numeric_limits<double>::infinity();  ///< internal units / s
    /// First-order actuator lag [s]; 0 = none. A finite rate_limit implies an actuator
    /// with kDefaultActuatorTimeConstant when none is given: a' = sat((c - a)/tau, +-rate).
    double time_constant = 0.0;

    bool hasActuator() const;
    double actuatorTimeConstant() const;
};

/// Lag used for a rate-limited actuator whose time constant is not given [s].
inline constexpr double kDefaultActuatorTimeConstant = 0.05;

struct ControlSchedule {
    std::vector<ControlChannel> channels;  ///< evaluated in this order
    /// Discontinuity times of every command and reference.
    std::vector<double> breakpoints() const;
    bool empty() const { return channels.empty(); }
};

}  // namespace spinscape::core
