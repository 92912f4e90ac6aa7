#pragma once
// Rotary-balance (RB) data blending, BACTM app. B and D.1: RB increments in the
// rotation rate omega are switched in above alpha = 55 deg and out below 30 deg
// (hysteresis, the IROTGP switch), and while they are in, the forced-oscillation rate
// terms use substituted rates so the rotation is not counted twice.
//
// The switch is an explicit input (AeroState::rotary_on) so f(x, p) stays a pure function
// for continuation; a simulation carries the switch state and updates it after each step.

#include <cmath>

#include "spinscape/core/aircraft/AircraftData.h"

namespace spinscape::core {

/// The hysteresis switch of BACTM app. D.1: on when alpha rises above on_above, off when
/// it falls below off_below, otherwise unchanged. Precondition: off_below <= on_above.
inline bool updateRotarySwitch(bool current, double alpha_rad, double on_above_alpha_rad,
                               double off_below_alpha_rad) {
    if (alpha_rad > on_above_alpha_rad) return true;
    if (alpha_rad < off_below_alpha_rad) return false;
    return current;
}

/// The same with the thresholds of an aircraft; always false without RB data.
inline bool updateRotarySwitch(bool current, double alpha_rad, const AircraftData& aircraft) {
    if (!aircraft.has_rotary_balance) return false;
    return updateRotarySwitch(current, alpha_rad, aircraft.rotary_on_above_alpha_rad,
                              aircraft.rotary_off_below_alpha_rad);
}

/// Rotation rate about the velocity-projected spin axis, BACTM eq. B.4.1:
/// omega = p cos(alpha) + r sin(alpha) (rad/s).
inline double rotaryRate(double p_radps, double r_radps, double alpha_rad) {
    return p_radps * std::cos(alpha_rad) + r_radps * std::sin(alpha_rad);
}

}  // namespace spinscape::core
