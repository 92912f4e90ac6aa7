// Atmospheres at known altitudes and thrust-vector forces and moments by hand (Warley eqs 1-7).
#include <gtest/gtest.h>

#include <cmath>

#include "spinscape/core/aircraft/Atmospheres.h"
#include "spinscape/core/aircraft/ThrustVectoringPropulsion.h"

using namespace spinscape::core;

namespace {
constexpr double kDeg = 1.0 / kDegPerRad;
constexpr double kSlugFt3 = 14.59390293720636 / (0.3048 * 0.3048 * 0.3048);  // kg/m^3
}  // namespace

TEST(Atmosphere, IsaTroposphereKnownValues) {
    const IsaTroposphereAtmosphere isa;
    EXPECT_NEAR(isa.density_kgpm3(0.0), 1.2250, 5e-5);
    EXPECT_NEAR(isa.density_kgpm3(11000.0), 0.3639, 5e-5);
    EXPECT_NEAR(isa.density_kgpm3(5000.0), 0.7361, 5e-5);  // ISO 2533 table
    EXPECT_FALSE(isa.flags(11000.0).outside_table);
    EXPECT_TRUE(isa.flags(12000.0).outside_table);
    EXPECT_DOUBLE_EQ(isa.density_kgpm3(12000.0), isa.density_kgpm3(11000.0));  // clamped
    const double h = 1.0;
    EXPECT_NEAR(isa.densityGradient_kgpm4(3000.0),
                (isa.density_kgpm3(3000.0 + h) - isa.density_kgpm3(3000.0 - h)) / (2 * h), 1e-9);
}

TEST(Atmosphere, WarleyFormulaAt20000ft) {
    const WarleyAtmosphere w;
    const double h = 20000 * 0.3048;
    const double expected_slug = 0.002378 * std::pow(1.0 - 6.88e-6 * 20000.0, 4.256);
    EXPECT_NEAR(expected_slug, 1.2665e-3, 1e-7);  // by hand: 0.002378 * 0.8624^4.256
    EXPECT_NEAR(w.density_kgpm3(h) / kSlugFt3, expected_slug, 1e-12);
    // Within 0.1 % of the 1962 standard atmosphere at 20,000 ft (0.0012673 slug/ft^3).
    EXPECT_NEAR(w.density_kgpm3(h) / kSlugFt3, 0.0012673, 0.0012673e-3);
    EXPECT_NEAR(w.density_kgpm3(0.0) / kSlugFt3, 0.002378, 1e-15);
    EXPECT_NEAR(w.densityGradient_kgpm4(h), (w.density_kgpm3(h + 1) - w.density_kgpm3(h - 1)) / 2, 1e-9);
    EXPECT_TRUE(w.flags(50000.0).outside_table);
    EXPECT_FALSE(w.flags(h).outside_table);
}

TEST(Atmosphere, ConstantDensity) {
    const ConstantDensityAtmosphere c(0.9);
    EXPECT_EQ(c.density_kgpm3(-100), 0.9);
    EXPECT_EQ(c.density_kgpm3(20000), 0.9);
    EXPECT_EQ(c.densityGradient_kgpm4(0), 0.0);
}

TEST(ThrustVectoring, StraightThrustWithOffsetGivesPitchMomentOnly) {
    ThrustVectoringConfig c;
    c.z_T_m = 0.5;  // thrust line 0.5 m below the c.g.
    c.x_T_m = 6.0;
    const ThrustVectoringPropulsion prop(c);
    Controls u;
    u.thrust_N = 40000;
    const BodyForcesMoments f = prop.forcesAndMoments(AeroState{}, u);
    EXPECT_DOUBLE_EQ(f.X, 40000);
    EXPECT_DOUBLE_EQ(f.Y, 0);
    EXPECT_DOUBLE_EQ(f.Z, 0);
    EXPECT_DOUBLE_EQ(f.L, 0);
    EXPECT_DOUBLE_EQ(f.M, 20000);  // eq. 5: T z_T, nose up for a thrust line below the c.g.
    EXPECT_DOUBLE_EQ(f.N, 0);
}

TEST(ThrustVectoring, YawDeflectionForcesAndMomentsByHand) {
    ThrustVectoringConfig c;
    c.x_T_m = 6.0;
    c.y_T_m = 1.0;
    c.z_T_m = 0.3;
    c.left_engine_fraction = 0.6;
    const ThrustVectoringPropulsion prop(c);
    Controls u;
    u.thrust_N = 10000;
    u.tv_yaw_rad = 10 * kDeg;
    const BodyForcesMoments f = prop.forcesAndMoments(AeroState{}, u);
    const double sb = std::sin(10 * kDeg), cb = std::cos(10 * kDeg);
    EXPECT_NEAR(f.X, 10000 * cb, 1e-9);                      // eq. 1
    EXPECT_NEAR(f.Y, 10000 * sb, 1e-9);                      // eq. 2
    EXPECT_NEAR(f.Z, 0, 1e-12);                              // eq. 3
    EXPECT_NEAR(f.L, -10000 * 0.3 * sb, 1e-9);               // eq. 4, T1 - T2 = 2000 but sin aT = 0
    EXPECT_NEAR(f.M, 10000 * 0.3, 1e-9);                     // eq. 5
    EXPECT_NEAR(f.N, -10000 * 6.0 * sb + 2000 * 1.0 * cb, 1e-9);  // eq. 6
}

TEST(ThrustVectoring, PitchDeflectionAndLimit) {
    ThrustVectoringConfig c;
    c.x_T_m = 5.0;
    const ThrustVectoringPropulsion prop(c);
    Controls u;
    u.thrust_N = 1000;
    u.tv_pitch_rad = 25 * kDeg;  // beyond the 15 deg limit (Warley sec. II)
    const BodyForcesMoments f = prop.forcesAndMoments(AeroState{}, u);
    const double s15 = std::sin(15 * kDeg);
    EXPECT_NEAR(f.Z, -1000 * s15, 1e-9);
    EXPECT_NEAR(f.M, -1000 * 5.0 * s15, 1e-9);
    EXPECT_NEAR(f.X, 1000 * std::cos(15 * kDeg), 1e-9);
}

TEST(ThrustVectoring, WingTipThrustersGiveYawMomentWithoutForce) {
    ThrustVectoringConfig c;
    c.tip_arm_m = 58 * 0.3048;
    const ThrustVectoringPropulsion prop(c);
    Controls u;
    u.tip_thrust_N = 300;  // W_T1 - W_T2
    const BodyForcesMoments f = prop.forcesAndMoments(AeroState{}, u);
    EXPECT_NEAR(f.N, 300 * 58 * 0.3048, 1e-9);  // eq. 7
    EXPECT_EQ(f.X, 0);
    EXPECT_EQ(f.Y, 0);
    EXPECT_EQ(f.L, 0);
    EXPECT_EQ(f.M, 0);
}

TEST(ThrustVectoring, AuthorityScheduleAndRudderLinkOfWarleyVector) {
    ThrustVectoringConfig c;
    c.x_T_m = 6.0;
    c.scheduled = true;  // TVAU: 0 below 30 deg, linear to 1 at 50 deg
    c.rudder_gain = 0.4;  // 12 deg at 30 deg rudder (Table 1, 100 % authority)
    const ThrustVectoringPropulsion nozzle(c);
    Controls u;
    u.thrust_N = 10000;
    u.delta_r_rad = 30 * kDeg;
    AeroState s;
    s.alpha_rad = 20 * kDeg;
    EXPECT_EQ(nozzle.setting(s, u).beta_T_rad, 0.0);
    s.alpha_rad = 40 * kDeg;
    EXPECT_NEAR(nozzle.setting(s, u).authority, 0.5, 1e-12);
    EXPECT_NEAR(nozzle.setting(s, u).beta_T_rad, 0.5 * 12 * kDeg, 1e-12);
    s.alpha_rad = 60 * kDeg;
    EXPECT_NEAR(nozzle.setting(s, u).beta_T_rad, 12 * kDeg, 1e-12);
    // Tip thrusters linked to the rudder: the same yaw moment at full rudder and authority.
    c.link_to_tip_thrusters = true;
    c.tip_arm_m = 58 * 0.3048;
    const ThrustVectoringPropulsion tips(c);
    EXPECT_NEAR(tips.forcesAndMoments(s, u).N, nozzle.forcesAndMoments(s, u).N, 1e-9);
    EXPECT_LT(tips.forcesAndMoments(s, u).N, 0.0);  // positive rudder: negative N, like Cndr < 0
    EXPECT_EQ(tips.forcesAndMoments(s, u).Y, 0.0);
}
