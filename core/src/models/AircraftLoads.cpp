#include "spinscape/core/models/AircraftLoads.h"

namespace spinscape::core::detail {

BodyForcesMoments propulsion(const AircraftData& a, const AeroState& s, const Controls& u) {
    if (a.propulsion) return a.propulsion->forcesAndMoments(s, u);
    // No propulsion model: thrust along body x through the c.g. (Jahnke's X + T).
    BodyForcesMoments f;
    f.X = u.thrust_N;
    return f;
}

namespace {
Eigen::Matrix<double, 6, 1> asVector(const BodyForcesMoments& f) {
    Eigen::Matrix<double, 6, 1> v;
    v << f.X, f.Y, f.Z, f.L, f.M, f.N;
    return v;
}


// Perturbs input k of (V, h, thrust, tv_pitch, tv_yaw, tip_thrust).
void perturb(AeroState& s, Controls& u, size_t k, double delta) {
    switch (k) {
        case 0: s.V_mps += delta; break;
        case 1: s.h_m += delta; break;
        case 2: u.thrust_N += delta; break;
        case 3: u.tv_pitch_rad += delta; break;
        case 4: u.tv_yaw_rad += delta; break;
        default: u.tip_thrust_N += delta; break;
    }
}
}  // namespace

BodyForcesMoments propulsionAndJacobian(const AircraftData& a, const AeroState& s,
                                        const Controls& u, const std::array<bool, 6>& needed,
                                        Eigen::Matrix<double, 6, 6>& J) {
    J.setZero();
    const BodyForcesMoments f = propulsion(a, s, u);
    const std::array<double, 6> values{s.V_mps, s.h_m, u.thrust_N,
                                       u.tv_pitch_rad, u.tv_yaw_rad, u.tip_thrust_N};
    for (size_t k = 0; k < 6; ++k) {
        if (!needed[k]) continue;
        const double h = centralDifferenceStep(values[k]);
        AeroState sp = s, sm = s;
        Controls up = u, um = u;
        perturb(sp, up, k, h);
        perturb(sm, um, k, -h);
        J.col(static_cast<Eigen::Index>(k)) =
            (asVector(propulsion(a, sp, up)) - asVector(propulsion(a, sm, um))) /
            (2 * h);
    }
    return f;
}

}  // namespace spinscape::core::detail
