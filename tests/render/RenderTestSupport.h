#pragma once
// Shared helpers for the render tests: one renderer per test program (creating OSMesa
// contexts is cheap, but initialising VTK's GL state is not), and aircraft masks.

#include <numbers>

#include "spinscape/render/AircraftScene.h"
#include "spinscape/render/ImageMetrics.h"
#include "spinscape/render/OffscreenRenderer.h"

namespace spinscape::render::testing {

constexpr double kDeg = std::numbers::pi / 180.0;

inline OffscreenRenderer& sharedRenderer() {
    static OffscreenRenderer renderer;
    return renderer;
}

inline AircraftSceneOptions aircraftOptions(double phi_deg, double theta_deg, double psi_deg) {
    AircraftSceneOptions o;
    o.attitude = {phi_deg * kDeg, theta_deg * kDeg, psi_deg * kDeg};
    return o;
}

inline Image renderScene(const Scene& scene, const Camera& camera, int w, int h) {
    return sharedRenderer().render(scene, camera, w, h);
}

/// Pixels the aircraft changes: the scene rendered with and without the aircraft layer
/// (everything else identical) differ exactly where the aircraft is drawn. This works on
/// any background (gradient sky, grid) where "differs from the background colour" would not.
inline Mask aircraftMask(Scene scene, const Camera& camera, int w, int h) {
    const Image with = renderScene(scene, camera, w, h);
    scene.setVisible(layer_names::kAircraft, false);
    const Image without = renderScene(scene, camera, w, h);
    return differenceMask(with, without, 8);
}

/// The aircraft alone against the sky gradient, which is left-right symmetric: no body axes
/// (the y axis arrow is deliberately one-sided) and no ground grid (its lines run at the
/// heading's angle, and where the grey skin matches the grey ground within the mask
/// tolerance the mask would get holes that differ left and right).
inline Scene aircraftOnlyScene(double phi_deg, double theta_deg, double psi_deg) {
    AircraftSceneOptions o = aircraftOptions(phi_deg, theta_deg, psi_deg);
    o.show_body_axes = false;
    o.show_ground = false;
    return makeAircraftScene(o);
}

}  // namespace spinscape::render::testing
