#pragma once
// Engine thrust with nozzle offsets, thrust vectoring and auxiliary wing-tip thrusters:
// Warley (1973) eqs 1-7, with the deflection limit (15 deg, sec. II) and the authority
// schedule and rudder link of app. D subroutine VECTOR.

#include "spinscape/core/aircraft/AircraftData.h"

namespace spinscape::core {

/// Geometry and laws of the propulsion model. Lengths as Warley defines them (fig. 2):
/// x_T is the nozzle distance AFT of the c.g. (eqs 5-6 carry -x_T), y_T each nozzle's
/// lateral offset (left engine at -y_T, right at +y_T), z_T the distance BELOW the c.g.
struct ThrustVectoringConfig {
    double x_T_m = 0.0, y_T_m = 0.0, z_T_m = 0.0;
    double left_engine_fraction = 0.5;      ///< T1 = fraction * thrust, T2 = the rest
    double max_deflection_rad = 15.0 / kDegPerRad;  ///< |alpha_T|, |beta_T| limit
    double tip_arm_m = 0.0;                 ///< X_WT of eq. 7 (Warley's FORTRAN: 58 ft)
    double max_tip_thrust_N = 1e300;        ///< limit on |W_T1 - W_T2|
    /// Authority TVAU(alpha) = clamp((alpha - start)/(full - start), 0, 1) multiplies the
    /// yaw deflection and the tip thrust when scheduled (VECTOR; 30 and 50 deg in the thesis).
    bool scheduled = false;
    double authority_start_alpha_rad = 30.0 / kDegPerRad;
    double authority_full_alpha_rad = 50.0 / kDegPerRad;
    /// Rudder link of VECTOR: beta_T += gain * delta_r (TVGAIN; 0.4 gives 12 deg at 30 deg
    /// rudder), or, with link_to_tip_thrusters, W_T1 - W_T2 += -T x_T sin(gain dr_max) /
    /// X_WT * delta_r / dr_max (equal moment to the nozzle at full rudder).
    double rudder_gain = 0.0;
    bool link_to_tip_thrusters = false;
    double rudder_max_rad = 30.0 / kDegPerRad;
};

/// The deflections actually applied after authority, links and limits.
struct ThrustVectorSetting {
    double alpha_T_rad = 0.0, beta_T_rad = 0.0;
    double tip_thrust_difference_N = 0.0;  ///< W_T1 - W_T2 of eq. 7
    double authority = 1.0;
};

class ThrustVectoringPropulsion : public PropulsionModel {
public:
    explicit ThrustVectoringPropulsion(ThrustVectoringConfig config) : config_(config) {}
    /// Warley eqs 1-7: X_T = T cos aT cos bT, Y_T = T sin bT, Z_T = -T sin aT,
    /// L_T = (T1 - T2) y_T sin aT - T z_T sin bT, M_T = -T x_T sin aT + T z_T cos aT,
    /// N_T = -T x_T sin bT + (T1 - T2) y_T cos bT + (W_T1 - W_T2) X_WT, T = u.thrust_N.
    BodyForcesMoments forcesAndMoments(const AeroState& s, const Controls& u) const override;
    /// Authority, links and limits applied to the commands in u at the state s.
    ThrustVectorSetting setting(const AeroState& s, const Controls& u) const;
    /// TVAU(alpha) of app. D VECTOR (1 when not scheduled).
    double authority(double alpha_rad) const;
    const ThrustVectoringConfig& config() const { return config_; }

private:
    ThrustVectoringConfig config_;
};

}  // namespace spinscape::core
