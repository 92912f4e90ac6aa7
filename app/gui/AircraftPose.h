#pragma once
// The aircraft's attitude for the 3-D view at an equilibrium or at a time of a run. Angles
// are wrapped to (-180, 180] deg, never clamped. Where a formulation has no Euler angles
// (ALFLEX, wind5) the aircraft is drawn with its velocity along the view's x axis: pitched up
// by alpha and yawed by -beta (a positive sideslip has the wind from the right).

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/simulation/Simulator.h"
#include <string>

#include "spinscape/render/Attitude.h"
#include "spinscape/render/TriangleMesh.h"

namespace spinscape::app {

/// Angle wrapped to (-pi, pi].
double wrapAngle(double rad);

/// From the states phi, theta, psi where present, else from alpha and beta as above.
render::Attitude attitudeOfState(const core::DynamicalSystem& system, const core::Vector& state);

/// At sample i of a run: its phi/theta/psi columns where recorded, else alpha/beta.
render::Attitude attitudeAtSample(const core::SimulationResult& run, std::size_t i);

/// The 3-D view's aircraft for a model: the model's own mesh (its "mesh", as the playback
/// finds it; the generic fighter where it names none). The camera is fitted to it at its
/// attitude (gui/AircraftFraming.h).
struct ModelMesh {
    render::TriangleMesh mesh;
};
/// Throws core::InputError when the mesh file is unreadable.
ModelMesh meshForModel(const std::string& model);

}  // namespace spinscape::app
