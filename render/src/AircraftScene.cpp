#include "spinscape/render/AircraftScene.h"

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "spinscape/core/Error.h"
#include "spinscape/core/io/ResourceDir.h"

namespace spinscape::render {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// Neutral, matte colours: the aircraft must read against both the grey ground and the sky.
const Rgb kSkin{0.70, 0.72, 0.75};
const Rgb kCanopy{0.10, 0.14, 0.22};
const Rgb kNozzle{0.24, 0.24, 0.26};
const Rgb kAxisX{0.86, 0.16, 0.14};
const Rgb kAxisY{0.12, 0.62, 0.20};
const Rgb kAxisZ{0.18, 0.34, 0.90};

// Arrow lengths in body axes (m): each reaches clear of the airframe (nose at x = 8.3,
// wing tip at y = 4.8, fuselage bottom near z = 1.2) so the labelled tip is visible.
constexpr double kAxisLengthX = 11.5;
constexpr double kAxisLengthY = 7.5;
constexpr double kAxisLengthZ = 5.0;

MeshLayer aircraftLayer(const TriangleMesh& mesh, const Pose& pose) {
    MeshLayer layer;
    layer.mesh = mesh;
    layer.pose = pose;
    layer.color = kSkin;
    layer.part_colors.assign(mesh.part_names.size(), kSkin);
    if (int i = mesh.partIndex("canopy"); i >= 0) layer.part_colors[i] = kCanopy;
    if (int i = mesh.partIndex("nozzle"); i >= 0) layer.part_colors[i] = kNozzle;
    return layer;
}

ArrowLayer axisArrow(const Pose& pose, const Vec3& body_axis, double length, const Rgb& color,
                     const char* label) {
    ArrowLayer a;
    a.origin = pose.translation;
    a.vector = length * pose.rotate(body_axis);
    a.color = color;
    a.label = label;
    return a;
}

void placeAircraft(Scene& scene, const TriangleMesh& mesh, const Pose& pose, bool show_axes) {
    scene.set(layer_names::kAircraft, aircraftLayer(mesh, pose));
    scene.set(layer_names::kBodyX, axisArrow(pose, {1, 0, 0}, kAxisLengthX, kAxisX, "x"), show_axes);
    scene.set(layer_names::kBodyY, axisArrow(pose, {0, 1, 0}, kAxisLengthY, kAxisY, "y"), show_axes);
    scene.set(layer_names::kBodyZ, axisArrow(pose, {0, 0, 1}, kAxisLengthZ, kAxisZ, "z"), show_axes);
}

}  // namespace

std::filesystem::path AircraftSceneOptions::defaultAircraftMeshPath() {
    return core::resourceDir() / "meshes" / "fighter.obj";
}

Scene makeAircraftScene(const AircraftSceneOptions& options) {
    return makeAircraftScene(options, loadObjMesh(options.mesh_path));
}

Scene makeAircraftScene(const AircraftSceneOptions& options, const TriangleMesh& mesh) {
    Scene scene;
    placeAircraft(scene, mesh, bodyToWorld(options.attitude, options.position_ned_m),
                  options.show_body_axes);
    GridLayer ground;
    ground.center = options.position_ned_m + Vec3{0, 0, options.ground_depth_m};
    scene.set(layer_names::kGround, ground, options.show_ground);
    return scene;
}

void setAircraftAttitude(Scene& scene, const TriangleMesh& mesh, const Attitude& attitude,
                         const Vec3& position_ned_m) {
    const Layer* x = scene.find(layer_names::kBodyX);
    const bool show_axes = x == nullptr || x->visible;
    placeAircraft(scene, mesh, bodyToWorld(attitude, position_ned_m), show_axes);
}

ViewPreset parseViewPreset(const std::string& text) {
    if (text == "rear") return ViewPreset::Rear;
    if (text == "three-quarter" || text == "threequarter" || text == "3q")
        return ViewPreset::ThreeQuarter;
    throw core::InputError("--view: '" + text + "' is not a view (rear, three-quarter)");
}

std::string toString(ViewPreset preset) {
    return preset == ViewPreset::Rear ? "rear" : "three-quarter";
}

Camera cameraForView(ViewPreset preset, const Attitude& attitude, const Vec3& target_ned_m) {
    Camera camera;
    camera.focal_point = target_ned_m;
    camera.view_angle_deg = 30;
    const double psi_deg = attitude.psi_rad * kRadToDeg;
    if (preset == ViewPreset::Rear) {
        // Body x in NED has heading psi and elevation theta above the horizon; the camera
        // elevation angle counts downwards, hence the sign.
        camera.azimuth_deg = psi_deg;
        camera.elevation_deg = -attitude.theta_rad * kRadToDeg + kRearRaiseDeg;
        camera.distance_m = 30;
    } else {
        camera.azimuth_deg = psi_deg + 35;  // eye behind and to the left (port) of the heading
        camera.elevation_deg = 22;
        camera.distance_m = 34;
    }
    camera.orbit(0, 0);  // normalise and clamp
    return camera;
}

}  // namespace spinscape::render
