#pragma once
// The first real scene: the fighter mesh at an attitude, its body axes as labelled arrows,
// over a neutral ground grid; and the camera presets that look at it.

#include <filesystem>
#include <string>

#include "spinscape/render/Attitude.h"
#include "spinscape/render/Camera.h"
#include "spinscape/render/Scene.h"

namespace spinscape::render {

/// Layer names used by makeAircraftScene, so callers can toggle or replace them.
namespace layer_names {
inline constexpr const char* kAircraft = "aircraft";
inline constexpr const char* kBodyX = "body-x";
inline constexpr const char* kBodyY = "body-y";
inline constexpr const char* kBodyZ = "body-z";
inline constexpr const char* kGround = "ground";
}  // namespace layer_names

struct AircraftSceneOptions {
    Attitude attitude;
    Vec3 position_ned_m{0, 0, 0};
    bool show_body_axes = true;
    bool show_ground = true;
    double ground_depth_m = 7.0;   ///< ground plane this far below the aircraft's CG
    /// OBJ file with body-axis coordinates (x fwd, y right, z down, metres).
    std::filesystem::path mesh_path = defaultAircraftMeshPath();

    static std::filesystem::path defaultAircraftMeshPath();
};

/// Builds the scene. Throws core::InputError if the mesh file cannot be read.
Scene makeAircraftScene(const AircraftSceneOptions& options);
/// Same, with an already loaded mesh (no file access; what the GUI uses on attitude changes).
Scene makeAircraftScene(const AircraftSceneOptions& options, const TriangleMesh& mesh);

/// Moves the aircraft and its axes to a new attitude in an existing aircraft scene.
void setAircraftAttitude(Scene& scene, const TriangleMesh& mesh, const Attitude& attitude,
                         const Vec3& position_ned_m = {0, 0, 0});

enum class ViewPreset {
    Rear,          ///< from behind along body x, horizon kept level so roll tilts the silhouette
    ThreeQuarter,  ///< from behind-left and above, following the heading
};

/// "rear" / "three-quarter" -> preset; throws core::InputError naming the text otherwise.
ViewPreset parseViewPreset(const std::string& text);
std::string toString(ViewPreset preset);

/// Rear: the view direction is body x (azimuth psi, elevation -theta) raised by
/// kRearRaiseDeg so wings and tails, edge-on from dead astern, show a little planform;
/// raising the eye within the aircraft's plane of symmetry keeps the phi = 0 view symmetric.
inline constexpr double kRearRaiseDeg = 8.0;
Camera cameraForView(ViewPreset preset, const Attitude& attitude,
                     const Vec3& target_ned_m = {0, 0, 0});

}  // namespace spinscape::render
