#pragma once
// An equilibrium surface (BACTM ch. V-VI: a state over two controls) as a scene: the sheet
// split into stability regions exactly where the label changes (SurfaceCut.h), lit with
// smooth normals, the fold and Hopf curves on it, axes with ticks and values, titles and
// legends drawn over the geometry. Inputs are plain numbers in display units; the scene fits
// them into a box so the three axes (deg, deg, deg/s) read alike.

#include <array>
#include <cstdint>
#include <optional>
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
    /// Per vertex the real parts of the Jacobian's eigenvalues (optional: empty, or one
    /// list per vertex); they place the region boundaries inside the cells.
    std::vector<std::vector<double>> real_parts;
    struct Curve {
        std::string type;  ///< "LP" or "HB"
        std::vector<Vec3> points;  ///< same coordinates as vertices
    };
    std::vector<Curve> curves;
    /// Codimension-two points on the curves: type ("CP", "BT", "GH", "ZH") and position.
    struct Mark {
        std::string type;
        Vec3 at{0, 0, 0};
    };
    std::vector<Mark> special_points;
    std::array<std::string, 3> axis_labels{"p1", "p2", "x"};  ///< with units
};

struct SurfaceSceneOptions {
    double opacity = 1.0;               ///< < 1 shows the sheets behind
    std::vector<double> slices;         ///< parameter-2 values: the sheet's section drawn there
    std::optional<Vec3> marker;         ///< a selected point (data units)
    bool legend = true;
    bool axes = true;
    int font_px = 14;
};

/// Maps data (display units) into the scene's box [-10, 10]^2 x [-6, 6] (parameter 1 north,
/// parameter 2 east, the lifted state up, i.e. world -z) and back.
struct SurfaceBox {
    Vec3 lo{0, 0, 0}, hi{0, 0, 0};
    static constexpr double kHalfWidth = 10.0;
    static constexpr double kHalfHeight = 6.0;
    Vec3 toWorld(const Vec3& data) const;
    Vec3 toData(const Vec3& world) const;
};
/// The box that holds every finite vertex and curve point.
SurfaceBox fitSurfaceBox(const SurfaceSceneData& data);

/// Colour of a stability label: S green, a U (real divergence) red, only L (oscillatory)
/// orange; the same convention as the branch plots.
Rgb stabilityColor(const std::string& label);
/// Colour of a curve type: LP black, HB blue.
Rgb curveColor(const std::string& type);

/// Builds the scene. Throws core::InputError if sizes disagree or a triangle indexes outside
/// the vertices. Layers: "surface", "curve-<i>", "slice-<i>", "axes", "ticks", "titles",
/// "legend", "marker", "special-points".
Scene makeSurfaceScene(const SurfaceSceneData& data, const SurfaceSceneOptions& options = {});
/// A three-quarter camera from the axes' corner (south-west), looking at the box.
Camera cameraForSurface(double azimuth_deg = 45.0, double elevation_deg = 25.0);

/// Adds box edges, ticks with values and axis titles for the box (layers "axes", "ticks",
/// "tick-values", "titles"); base_z is the world height of the box's floor.
void addSurfaceAxes(Scene& scene, const SurfaceBox& box, const std::array<std::string, 3>& titles, int font_px);
/// Tick values for [lo, hi]: steps of 1, 2 or 5 times a power of ten, about `count` of them.
std::vector<double> niceTicks(double lo, double hi, int count = 5);

/// The vertex (index) drawn nearest to the image pixel (px, py) of a w x h render with this
/// camera, among those within radius_px; the one nearest the camera wins. -1 when none.
int pickVertex(const SurfaceSceneData& data, const Camera& camera, int w, int h, double px, double py,
               double radius_px = 12.0);
/// Image position (pixels, y down) and depth of a world point under the camera.
Vec3 projectToImage(const Camera& camera, const Vec3& world, int w, int h);
/// projectToImage for many points under one camera: the camera's position and axes (a dozen
/// sines and cosines) computed once, not per point (fitting a surface's 20 k points took
/// 100 ms on the GUI thread); the same numbers, bit for bit.
class ImageProjection {
public:
    ImageProjection(const Camera& camera, int w, int h);
    Vec3 operator()(const Vec3& world) const;

private:
    Vec3 position_, view_, right_, up_;
    double half_, aspect_;
    int w_, h_;
};

}  // namespace spinscape::render
