#pragma once
// An equilibrium surface (BACTM ch. V-VI: a state over two controls) as a scene: the sheet
// coloured by local stability, the fold and Hopf curves on it, and labelled axes. Inputs
// are plain numbers in display units; the scene fits them into a unit box so the three
// axes (deg, deg, deg/s) read alike.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "spinscape/render/Camera.h"
#include "spinscape/render/Scene.h"

namespace spinscape::render {

struct SurfaceSceneData {
    /// (parameter 1, parameter 2, lifted state) per vertex, display units.
    std::vector<Vec3> vertices;
    std::vector<std::string> stability;  ///< seed label per vertex: "S", "U", "L", "UL", ...
    std::vector<std::array<std::uint32_t, 3>> triangles;
    struct Curve {
        std::string type;  ///< "LP" or "HB"
        std::vector<Vec3> points;  ///< same coordinates as vertices
    };
    std::vector<Curve> curves;
    std::array<std::string, 3> axis_labels{"p1", "p2", "x"};  ///< with units
};

/// Colour of a stability label: S green, a U (real divergence) red, only L (oscillatory)
/// orange; the same convention as the branch plots.
Rgb stabilityColor(const std::string& label);

/// Builds the scene: vertices mapped to the box [-10, 10]^2 x [-6, 6] (parameter 1 north,
/// parameter 2 east, the lifted state up). Throws core::InputError if sizes disagree or a
/// triangle indexes outside the vertices.
Scene makeSurfaceScene(const SurfaceSceneData& data);
/// A three-quarter camera from the axes' corner (south-west), looking at the box.
Camera cameraForSurface(double azimuth_deg = 45.0, double elevation_deg = 25.0);

}  // namespace spinscape::render
