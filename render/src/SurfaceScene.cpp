#include "spinscape/render/SurfaceScene.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "spinscape/core/Error.h"

namespace spinscape::render {

namespace {

constexpr double kHalfWidth = 10.0;  // parameter axes span [-10, 10]
constexpr double kHalfHeight = 6.0;  // the lifted state spans [-6, 6]

struct BoxMap {
    Vec3 lo{}, hi{};
    Vec3 operator()(const Vec3& v) const {
        Vec3 out{};
        const std::array<double, 3> half{kHalfWidth, kHalfWidth, kHalfHeight};
        for (int i = 0; i < 3; ++i) {
            const double span = hi[i] - lo[i];
            const double unit = span > 0 ? (v[i] - lo[i]) / span * 2.0 - 1.0 : 0.0;
            out[i] = unit * half[i];
        }
        out[2] = -out[2];  // world z is down; the lifted state goes up
        return out;
    }
};

BoxMap fit(const SurfaceSceneData& data) {
    BoxMap map;
    map.lo = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
              std::numeric_limits<double>::infinity()};
    map.hi = {-map.lo[0], -map.lo[1], -map.lo[2]};
    auto include = [&](const Vec3& v) {
        for (int i = 0; i < 3; ++i) {
            if (!std::isfinite(v[i])) continue;
            map.lo[i] = std::min(map.lo[i], v[i]);
            map.hi[i] = std::max(map.hi[i], v[i]);
        }
    };
    for (const auto& v : data.vertices) include(v);
    for (const auto& c : data.curves)
        for (const auto& v : c.points) include(v);
    for (int i = 0; i < 3; ++i)
        if (!(map.lo[i] <= map.hi[i])) map.lo[i] = map.hi[i] = 0.0;
    return map;
}

}  // namespace

Rgb stabilityColor(const std::string& label) {
    if (label.empty()) return {0.6, 0.6, 0.6};
    if (label == "S") return {0.10, 0.62, 0.25};
    if (label.find('U') != std::string::npos) return {0.84, 0.16, 0.14};
    return {0.95, 0.55, 0.05};
}

Scene makeSurfaceScene(const SurfaceSceneData& data) {
    if (data.stability.size() != data.vertices.size())
        throw core::InputError("surface: " + std::to_string(data.stability.size()) +
                               " stability labels for " + std::to_string(data.vertices.size()) +
                               " vertices");
    const BoxMap map = fit(data);
    MeshLayer sheet;
    sheet.flat_shading = false;
    sheet.mesh.points.reserve(data.vertices.size());
    for (std::size_t i = 0; i < data.vertices.size(); ++i) {
        sheet.mesh.points.push_back(map(data.vertices[i]));
        sheet.vertex_colors.push_back(stabilityColor(data.stability[i]));
    }
    for (const auto& t : data.triangles) {
        for (auto index : t)
            if (index >= data.vertices.size())
                throw core::InputError("surface: triangle vertex " + std::to_string(index) +
                                       " is beyond the " + std::to_string(data.vertices.size()) +
                                       " vertices");
        sheet.mesh.triangles.push_back({static_cast<int>(t[0]), static_cast<int>(t[1]),
                                        static_cast<int>(t[2])});
        sheet.mesh.triangle_part.push_back(0);
    }
    sheet.mesh.part_names = {"surface"};
    Scene scene;
    scene.set("ground", GridLayer{{0, 0, kHalfHeight + 0.5}, kHalfWidth + 2.0, 2.0});
    if (!sheet.mesh.triangles.empty()) scene.set("surface", sheet);
    for (std::size_t c = 0; c < data.curves.size(); ++c) {
        PolylineLayer line;
        line.color = data.curves[c].type == "HB" ? Rgb{0.10, 0.25, 0.85} : Rgb{0.05, 0.05, 0.05};
        line.width_px = 3.0;
        for (const auto& p : data.curves[c].points) line.points.push_back(map(p));
        if (line.points.size() >= 2) scene.set("curve-" + std::to_string(c), line);
    }
    // Axes from the box corner, labelled with names and units.
    const Vec3 corner{-kHalfWidth, -kHalfWidth, kHalfHeight};
    const std::array<Vec3, 3> directions{Vec3{2 * kHalfWidth + 2, 0, 0}, Vec3{0, 2 * kHalfWidth + 2, 0},
                                         Vec3{0, 0, -(2 * kHalfHeight + 2)}};
    for (int i = 0; i < 3; ++i) {
        ArrowLayer axis;
        axis.origin = corner;
        axis.vector = directions[i];
        axis.color = {0.15, 0.15, 0.15};
        axis.label = data.axis_labels[i];
        axis.shaft_radius_m = 0.06;
        axis.tip_length_m = 0.8;
        axis.tip_radius_m = 0.25;
        scene.set("axis-" + std::to_string(i), axis);
    }
    return scene;
}

Camera cameraForSurface(double azimuth_deg, double elevation_deg) {
    Camera camera;
    camera.focal_point = {0, 0, 0};
    camera.azimuth_deg = azimuth_deg;
    camera.elevation_deg = elevation_deg;
    camera.distance_m = 62.0;
    return camera;
}

}  // namespace spinscape::render
