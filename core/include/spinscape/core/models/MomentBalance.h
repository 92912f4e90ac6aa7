#pragma once
// Moment-balance analysis (Jahnke 1998 figs 3, 6, 8): pdot, qdot, rdot at a state split into
// inertial coupling, each aerodynamic term (static, damping, per control) and propulsion.

#include <optional>
#include <string>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/aircraft/AircraftData.h"

namespace spinscape::core {

/// One contribution to the body angular accelerations (rad/s^2). Moments are mapped through
/// the inverse inertia tensor, so with Ixz != 0 a rolling moment also appears in rdot.
struct MomentTerm {
    std::string name;   ///< e.g. "inertial (Iy-Iz)qr", "aero static", "aero delta_a"
    std::string group;  ///< "inertial", "aerodynamic", "control", "propulsion"
    double pdot = 0.0, qdot = 0.0, rdot = 0.0;
};

/// All terms; they sum to (pdot, qdot, rdot) of the system's f to round-off.
struct MomentBalance {
    std::vector<MomentTerm> terms;
    double pdot = 0.0, qdot = 0.0, rdot = 0.0;  ///< the sums
};

/// Implemented by systems that can explain their rotational equations.
class MomentBalanceProvider {
public:
    virtual ~MomentBalanceProvider() = default;
    virtual MomentBalance momentBalance(ConstVectorRef x, ConstVectorRef p) const = 0;
};

/// The moment balance of a system at (x, p), or nothing when it has no rotational
/// equations to split (equation models).
std::optional<MomentBalance> momentBalance(const DynamicalSystem& system, ConstVectorRef x,
                                           ConstVectorRef p);

/// The split for an aircraft at the given motion and controls. Control terms are increments
/// C(state, only that control) - C(state, no control) (exact for data linear in the controls,
/// as Warley's and Jahnke's are); "aero interaction" holds whatever nonlinearity is left, so
/// the terms always add up.
MomentBalance aircraftMomentBalance(const AircraftData& a, const AeroState& s, const Controls& u);

}  // namespace spinscape::core
