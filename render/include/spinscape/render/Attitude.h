#pragma once
// Aircraft attitude as aerospace 3-2-1 Euler angles and the body-to-world rotation.

#include "spinscape/render/Geometry.h"

namespace spinscape::render {

/// Euler angles in radians: yaw psi about z (north-east-down), then pitch theta about the
/// new y, then roll phi about body x (Stevens & Lewis sequence 3-2-1). Body axes: x forward,
/// y right, z down, so phi > 0 is right wing down and theta > 0 is nose up.
struct Attitude {
    double phi_rad = 0;
    double theta_rad = 0;
    double psi_rad = 0;
};

/// Rotation taking body-frame vectors to the world (NED) frame: R = Rz(psi) Ry(theta) Rx(phi).
Pose bodyToWorld(const Attitude& attitude, const Vec3& position_ned_m = {0, 0, 0});

}  // namespace spinscape::render
