#include "spinscape/core/aircraft/ThrustVectoringPropulsion.h"

#include <algorithm>
#include <cmath>

namespace spinscape::core {

double ThrustVectoringPropulsion::authority(double alpha_rad) const {
    if (!config_.scheduled) return 1.0;
    const double span = config_.authority_full_alpha_rad - config_.authority_start_alpha_rad;
    if (span <= 0.0) return alpha_rad >= config_.authority_full_alpha_rad ? 1.0 : 0.0;
    return std::clamp((alpha_rad - config_.authority_start_alpha_rad) / span, 0.0, 1.0);
}

ThrustVectorSetting ThrustVectoringPropulsion::setting(const AeroState& s, const Controls& u) const {
    ThrustVectorSetting out;
    out.authority = authority(s.alpha_rad);
    const double lim = config_.max_deflection_rad;
    // Pitch vectoring is not scheduled: Warley's nozzles only yaw (sec. II, fig. 3 text).
    out.alpha_T_rad = std::clamp(u.tv_pitch_rad, -lim, lim);
    double yaw = u.tv_yaw_rad;
    double tip = u.tip_thrust_N;
    if (config_.rudder_gain != 0.0) {
        if (!config_.link_to_tip_thrusters) {
            yaw += config_.rudder_gain * u.delta_r_rad;  // VECTOR: BETAT = TVGAIN*TVAU*DR
        } else if (config_.tip_arm_m > 0.0 && config_.rudder_max_rad > 0.0) {
            // VECTOR (VOPT = 2): WTMX = T x_T sin(TVGAIN*DRMX)/XWT, WT = TVAU WTMX |DR/DRMX|,
            // on the left tip for DR < 0 and the right tip for DR > 0.
            const double wtmx = u.thrust_N * config_.x_T_m *
                                std::sin(config_.rudder_gain * config_.rudder_max_rad) / config_.tip_arm_m;
            tip += -wtmx * u.delta_r_rad / config_.rudder_max_rad;
        }
    }
    out.beta_T_rad = std::clamp(out.authority * yaw, -lim, lim);
    out.tip_thrust_difference_N =
        std::clamp(out.authority * tip, -config_.max_tip_thrust_N, config_.max_tip_thrust_N);
    return out;
}

BodyForcesMoments ThrustVectoringPropulsion::forcesAndMoments(const AeroState& s, const Controls& u) const {
    const ThrustVectorSetting v = setting(s, u);
    const double T = u.thrust_N;
    const double dT = (2.0 * config_.left_engine_fraction - 1.0) * T;  // T1 - T2
    // Undeflected nozzles are the common case (every derivative of a simulation): no trig.
    double sa = 0.0, ca = 1.0, sb = 0.0, cb = 1.0;
    if (v.alpha_T_rad != 0.0) sa = std::sin(v.alpha_T_rad), ca = std::cos(v.alpha_T_rad);
    if (v.beta_T_rad != 0.0) sb = std::sin(v.beta_T_rad), cb = std::cos(v.beta_T_rad);
    BodyForcesMoments f;
    f.X = T * ca * cb;                                                // eq. 1
    f.Y = T * sb;                                                     // eq. 2
    f.Z = -T * sa;                                                    // eq. 3
    f.L = dT * config_.y_T_m * sa - T * config_.z_T_m * sb;           // eq. 4
    f.M = -T * config_.x_T_m * sa + T * config_.z_T_m * ca;           // eq. 5
    f.N = -T * config_.x_T_m * sb + dT * config_.y_T_m * cb +         // eq. 6
          v.tip_thrust_difference_N * config_.tip_arm_m;              // eq. 7
    return f;
}

}  // namespace spinscape::core
