#pragma once
// The gravity homotopy of Jahnke (1998) sec. 2: with g = 0 the 8th-order wind-axis equations
// decouple into the pseudo-steady 6th (5th) order set plus the kinematics of theta and phi,
// so a wind6/wind5 solution, with theta and phi chosen so the angular velocity is vertical,
// is an equilibrium of wind8 at g = 0; continuing in g from 0 to its value connects it to an
// 8th-order solution.

#include <memory>
#include <string>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/continuation/Branch.h"
#include "spinscape/core/continuation/ContinuationOptions.h"

namespace spinscape::core::analysis {

inline constexpr double kStandardGravity = 9.80665;  ///< m/s^2

struct HomotopyResult {
    continuation::Branch branch;  ///< the branch in g, from g = 0
    bool reached = false;         ///< the branch reached g_target (EP at the bound)
    Vector state;                 ///< equilibrium at g_target when reached (internal units)
    Vector parameters;            ///< all parameters with g = g_target
};

/// Continues f(x, p) = 0 in the parameter named `g_name` from 0 to g_target, starting from
/// start_state (an equilibrium, or close to one, at g = 0; parameters[g] is set to 0).
/// Throws InputError if the system has no such parameter or sizes disagree; a fold in g or a
/// continuation failure is reported by reached = false.
HomotopyResult gravityHomotopy(std::shared_ptr<const DynamicalSystem> system,
                               const Vector& start_state, const Vector& parameters,
                               const continuation::ContinuationOptions& options,
                               double g_target = kStandardGravity,
                               const std::string& g_name = "g");

/// Sets the Euler angles theta and phi of a state so that the body angular velocity (p, q, r)
/// points along the earth vertical: p = -W sin(theta), q = W sin(phi) cos(theta),
/// r = W cos(phi) cos(theta) (Jahnke 1998 eq. 2.8 with phi' = theta' = 0), with the sign of
/// W chosen so |theta| <= 90 deg and |phi| <= 90 deg. Needs states named p, q, r, theta, phi;
/// InputError otherwise. Zero angular velocity leaves theta and phi unchanged.
Vector withVerticalSpinAxis(const DynamicalSystem& system, const Vector& state);

}  // namespace spinscape::core::analysis
