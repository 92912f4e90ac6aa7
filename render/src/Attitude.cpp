#include "spinscape/render/Attitude.h"

#include <cmath>

namespace spinscape::render {

Pose bodyToWorld(const Attitude& a, const Vec3& position_ned_m) {
    // Direction-cosine matrix of the 3-2-1 sequence, body -> NED (Stevens & Lewis, eq. 1.3-20
    // transposed): columns are the body x, y, z axes expressed in NED.
    const double cf = std::cos(a.phi_rad), sf = std::sin(a.phi_rad);
    const double ct = std::cos(a.theta_rad), st = std::sin(a.theta_rad);
    const double cp = std::cos(a.psi_rad), sp = std::sin(a.psi_rad);
    Pose pose;
    pose.rotation = {ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp,
                     ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp,
                     -st,     sf * ct,                cf * ct};
    pose.translation = position_ned_m;
    return pose;
}

}  // namespace spinscape::render
