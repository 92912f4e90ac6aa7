#pragma once
// The equation-of-motion formulations of one aircraft (architecture: "the formulation is
// the DynamicalSystem; the rest is data and physics"). All take the same AircraftData.
//
//   body12  (u, v, w, p, q, r, phi, theta, psi, x, y, h)  Warley app. B, eqs B-1a..B-12
//   wind8   (p, q, r, alpha, beta, V, theta, phi)         Jahnke (1998) eqs 2.1-2.8, Ixz != 0
//   wind6   (p, q, r, alpha, beta, V), g = 0              Jahnke sec. 2 pseudo-steady set
//   wind5   (p, q, r, alpha, beta), V a parameter, g = 0  Jahnke sec. 2, BACTM app. D.2
//
// Parameters (in this order): delta_e, delta_a, delta_r, thrust, tv_pitch, tv_yaw,
// tip_thrust, then h (wind8/6/5: altitude for the density), then g (wind8, body12) or V
// (wind5). All systems declare the lateral mirror symmetry and have exact Jacobians
// (automatic differentiation; the aerodynamic gradient is analytic when the model is a
// DifferentiableAerodynamicModel, differenced otherwise).

#include <memory>
#include <string>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/aircraft/AircraftData.h"

namespace spinscape::core {

/// Formulation names accepted by makeAircraftSystem, the first being the default.
const std::vector<std::string>& aircraftFormulations();

/// The aircraft under one formulation. Throws InputError for an unknown formulation or
/// data that cannot be integrated (no aerodynamics, non-positive mass or inertia).
std::unique_ptr<DynamicalSystem> makeAircraftSystem(std::shared_ptr<const AircraftData> data,
                                                    const std::string& formulation);

/// The wind-axis set of the given order (8, 6 or 5) and the body-axis 12-state set;
/// makeAircraftSystem dispatches to these by name.
std::unique_ptr<DynamicalSystem> makeWindAxisSystem(std::shared_ptr<const AircraftData> data,
                                                    int order);
std::unique_ptr<DynamicalSystem> makeBodyAxisSystem(std::shared_ptr<const AircraftData> data);

/// The aircraft data a system was built from (nullptr for other systems).
std::shared_ptr<const AircraftData> aircraftDataOf(const DynamicalSystem& system);

}  // namespace spinscape::core
