#pragma once
// The aircraft's attitude for the 3-D view at an equilibrium or at a time of a run. Angles
// are wrapped to (-180, 180] deg, never clamped. Where a formulation has no Euler angles
// (ALFLEX, wind5) the aircraft is drawn with its velocity along the view's x axis: pitched up
// by alpha and yawed by -beta (a positive sideslip has the wind from the right).

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/simulation/Simulator.h"
#include "spinscape/render/Attitude.h"

namespace spinscape::app {

/// Angle wrapped to (-pi, pi].
double wrapAngle(double rad);

/// From the states phi, theta, psi where present, else from alpha and beta as above.
render::Attitude attitudeOfState(const core::DynamicalSystem& system, const core::Vector& state);

/// At sample i of a run: its phi/theta/psi columns where recorded, else alpha/beta.
render::Attitude attitudeAtSample(const core::SimulationResult& run, std::size_t i);

}  // namespace spinscape::app
