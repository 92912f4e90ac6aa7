#include "gui/AircraftPose.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "spinscape/render/AircraftMesh.h"

namespace spinscape::app {

double wrapAngle(double rad) {
    double a = std::remainder(rad, 2 * std::numbers::pi);  // [-pi, pi]
    if (a <= -std::numbers::pi) a += 2 * std::numbers::pi;
    return a;
}

namespace {

template <class Lookup>
render::Attitude attitudeFrom(Lookup value) {
    const auto phi = value("phi"), theta = value("theta"), psi = value("psi");
    const auto alpha = value("alpha"), beta = value("beta");
    render::Attitude a{};
    a.phi_rad = wrapAngle(phi.value_or(0.0));
    a.theta_rad = wrapAngle(theta.value_or(alpha.value_or(0.0)));
    a.psi_rad = wrapAngle(psi.value_or(-beta.value_or(0.0)));
    return a;
}

}  // namespace

render::Attitude attitudeOfState(const core::DynamicalSystem& system, const core::Vector& state) {
    return attitudeFrom([&](const char* name) -> std::optional<double> {
        if (auto i = system.stateIndex(name)) return state[*i];
        return std::nullopt;
    });
}

render::Attitude attitudeAtSample(const core::SimulationResult& run, std::size_t i) {
    return attitudeFrom([&](const char* name) -> std::optional<double> {
        const int c = run.column(name);
        if (c < 0 || i >= run.sampleCount()) return std::nullopt;
        return run.at(i, c);
    });
}

ModelMesh meshForModel(const std::string& model) {
    ModelMesh m;
    m.mesh = render::loadAircraftMesh(render::findAircraftMesh(model)).mesh;
    return m;
}

}  // namespace spinscape::app
