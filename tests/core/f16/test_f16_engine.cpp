// The F-16 engine map (Stevens & Lewis TGEAR, THRUST) and atmosphere, and the one place
// where our build-up (the README's literal 57.3) and NASA's check cases differ below 1e-6.
#include <gtest/gtest.h>

#include <cmath>

#include "F16TestSupport.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/Variable.h"
#include "ScratchFolder.h"

namespace spinscape::core {
namespace {

TEST(F16Engine, ReproducesTableNodesAndPowerBlend) {
    const F16Engine e(testing::f16Dir());
    // Nodes: power 0 -> idle, 50 -> mil, 100 -> max (thrust_*_lbf.csv).
    EXPECT_DOUBLE_EQ(e.thrust_lbf(0.0, 10000.0, 0.6), -710.0);
    EXPECT_DOUBLE_EQ(e.thrust_lbf(50.0, 10000.0, 0.6), 9839.0);
    EXPECT_DOUBLE_EQ(e.thrust_lbf(100.0, 10000.0, 0.6), 18910.0);
    EXPECT_DOUBLE_EQ(e.thrust_lbf(100.0, 50000.0, 1.0), 5057.0);
    // Bilinear between nodes: mil at 5,000 ft, Mach 0.3.
    const double m0 = 0.5 * (12680 + 12610), m1 = 0.5 * (9150 + 9312);
    EXPECT_NEAR(e.thrust_lbf(50.0, 5000.0, 0.3), 0.5 * (m0 + m1), 1e-9);
    // Power below 50 blends idle -> mil linearly.
    EXPECT_NEAR(e.thrust_lbf(25.0, 0.0, 0.0), 1060.0 + (12680.0 - 1060.0) * 0.5, 1e-9);
    // Beyond Mach 1 the last cell extrapolates (index held, fraction free), as the book.
    EXPECT_NEAR(e.thrust_lbf(50.0, 0.0, 1.1), 11680.0 + (11680.0 - 12390.0) * 0.5, 1e-9);
}

TEST(F16Engine, ThrottleGearAndInverse) {
    EXPECT_DOUBLE_EQ(F16Engine::powerCommand(0.5), 32.47);
    EXPECT_NEAR(F16Engine::powerCommand(1.0), 100.0, 1e-12);
    // The two TGEAR segments meet at 0.77 within the book's rounding (50.0038 vs 50.0026).
    EXPECT_NEAR(F16Engine::powerCommand(0.77), 217.38 * 0.77 - 117.38, 2e-3);
    const F16Engine e(testing::f16Dir());
    for (double t : {0.05, 0.3, 0.76, 0.78, 0.95}) {
        const double T = e.thrustAtThrottle_lbf(t, 0.0, 0.45);
        EXPECT_NEAR(e.throttleForThrust(T, 0.0, 0.45), t, 1e-10);
    }
    EXPECT_TRUE(std::isnan(e.throttleForThrust(1e6, 0.0, 0.45)));
}

TEST(F16Engine, BadThrustTableIsRejected) {
    const std::string dir = spinscape::testing::scratchFolder("f16_engine_bad").string();
    std::filesystem::create_directories(dir);
    for (const char* f : {"thrust_idle_lbf.csv", "thrust_mil_lbf.csv", "thrust_max_lbf.csv"})
        std::filesystem::copy_file(testing::f16Dir() + "/" + f, dir + "/" + f,
                                   std::filesystem::copy_options::overwrite_existing);
    {
        std::ofstream out(dir + "/thrust_mil_lbf.csv");
        out << "alt_ft,mach=0.0,mach=0.5\n0,1,2\n10000,3,4\n";
    }
    try {
        const F16Engine e(dir);
        FAIL() << "accepted";
    } catch (const InputError& err) {
        EXPECT_NE(std::string(err.what()).find("thrust_mil_lbf.csv"), std::string::npos) << err.what();
    }
}

TEST(F16Atmosphere, StevensLewisValues) {
    const StevensLewisAtmosphere at;
    constexpr double kSlugFt3 = 14.5939029372 / (0.3048 * 0.3048 * 0.3048);
    EXPECT_NEAR(at.density_kgpm3(0.0), 2.377e-3 * kSlugFt3, 1e-12);
    const double h = 20000.0;
    EXPECT_NEAR(at.density_kgpm3(h * 0.3048), 2.377e-3 * std::pow(1 - 0.703e-5 * h, 4.14) * kSlugFt3, 1e-12);
    EXPECT_NEAR(StevensLewisAtmosphere::speedOfSound_fps(0.0), std::sqrt(1.4 * 1716.3 * 519.0), 1e-9);
    EXPECT_NEAR(StevensLewisAtmosphere::speedOfSound_fps(40000.0), std::sqrt(1.4 * 1716.3 * 390.0), 1e-9);
}

// Check case 02 (beta = 2.34 deg) agrees to 1.0e-7, not to rounding: NASA's CZ uses
// beta in radians squared (exact 180/pi), the README and the book 57.3. The residual must be
// exactly CZ0 (beta_rad^2 - (beta_deg/57.3)^2), which proves the rest of CZ (and Cm through
// the reference shift) is exact.
TEST(F16CheckCases, SideslipResidualIsTheLiteral573) {
    const AircraftData a = testing::loadF16();
    const auto& base = dynamic_cast<const F16Aerodynamics&>(*a.aerodynamics);
    const F16Aerodynamics m(base.tables(), 0.25);
    AeroState s;
    s.V_mps = 300 * 0.3048, s.alpha_rad = 5.0 / kDegPerRad, s.beta_rad = 2.34 / kDegPerRad;
    const AeroCoefficients c = m.coefficients(s, Controls{}, a.geometry);
    const double nasa_cz = -0.41530612733219, nasa_cm = -0.04653061273322;
    const double expected = -0.416 * (s.beta_rad * s.beta_rad - std::pow(2.34 / 57.3, 2));
    EXPECT_NEAR(c.Cz - nasa_cz, expected, 1e-13);
    EXPECT_NEAR(c.Cm - nasa_cm, expected * 0.1, 1e-13);
    EXPECT_GT(std::abs(expected), 5e-8);
}

}  // namespace
}  // namespace spinscape::core
