// A small JSBSim aircraft with coefficients computable by hand (analytic terms, a 1-D
// table, a 2-D table over |beta| and a 3-D table of multilinear data, which linear
// interpolation reproduces exactly), point masses, a tilted engine and an aerodynamic
// reference point off the c.g.: forces, moments, mass properties and gradients checked
// point by point against formulas written here independently of the importer.
#include <gtest/gtest.h>

#include <cmath>

#include "ImportTestSupport.h"
#include "spinscape/core/Variable.h"
#include "spinscape/core/import/ImportReport.h"
#include "spinscape/core/import/ImportedAerodynamics.h"
#include "spinscape/core/import/JsbsimImporter.h"
#include "spinscape/core/models/AircraftFormulations.h"
#include "spinscape/core/models/ModelRegistry.h"

namespace spinscape::core {
namespace {

constexpr double kFt = 0.3048, kLbm = 0.45359237, kSlugFt2 = 14.593902937206364 * 0.3048 * 0.3048;

const char* const kToy = R"(<?xml version="1.0"?>
<fdm_config name="toy" version="2.0">
  <fileheader><author>test</author></fileheader>
  <metrics>
    <wingarea unit="FT2">200</wingarea>
    <wingspan unit="FT">40</wingspan>
    <chord unit="FT">5</chord>
    <location name="AERORP" unit="IN"><x>100</x><y>0</y><z>6</z></location>
    <location name="EYEPOINT" unit="IN"><x>30</x><y>0</y><z>20</z></location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2">1000</ixx>
    <iyy unit="SLUG*FT2">3000</iyy>
    <izz unit="SLUG*FT2">3500</izz>
    <ixz unit="SLUG*FT2">100</ixz>
    <emptywt unit="LBS">3000</emptywt>
    <location name="CG" unit="IN"><x>110</x><y>0</y><z>0</z></location>
    <pointmass name="pilot">
      <weight unit="LBS">200</weight>
      <location unit="IN"><x>50</x><y>0</y><z>-12</z></location>
    </pointmass>
  </mass_balance>
  <propulsion>
    <engine file="toy_engine">
      <thruster file="toy_prop">
        <location unit="IN"><x>200</x><y>0</y><z>-10</z></location>
        <orient unit="DEG"><roll>0</roll><pitch>2</pitch><yaw>0</yaw></orient>
      </thruster>
    </engine>
  </propulsion>
  <flight_control name="fcs"><channel name="pitch"/></flight_control>
  <aerodynamics>
    <function name="aero/toy/dail"><quotient><property>fcs/left-aileron-pos-deg</property><value>20</value></quotient></function>
    <axis name="LIFT">
      <function name="aero/coefficient/CL">
        <product><property>aero/qbar-psf</property><property>metrics/Sw-sqft</property>
          <sum><value>0.25</value><product><value>4.5</value><property>aero/alpha-rad</property></product></sum>
        </product>
      </function>
      <function name="aero/coefficient/CLde">
        <product><property>aero/qbar-psf</property><property>metrics/Sw-sqft</property>
          <table>
            <independentVar>fcs/elevator-pos-rad</independentVar>
            <tableData>
              -0.4  -0.2
               0.0   0.0
               0.4   0.3
            </tableData>
          </table>
        </product>
      </function>
    </axis>
    <axis name="DRAG">
      <function name="aero/coefficient/CD">
        <product><property>aero/qbar-psf</property><property>metrics/Sw-sqft</property>
          <sum><value>0.03</value>
            <product><value>0.08</value><pow><property>aero/alpha-rad</property><value>2</value></pow></product>
            <abs><product><value>0.05</value><property>aero/beta-rad</property></product></abs>
            <max><value>0</value><difference><property>aero/alpha-rad</property><value>0.3</value></difference></max>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="SIDE">
      <function name="aero/coefficient/CYb">
        <product><property>aero/qbar-psf</property><property>metrics/Sw-sqft</property><value>-0.6</value><property>aero/beta-rad</property></product>
      </function>
    </axis>
    <axis name="ROLL">
      <function name="aero/coefficient/Cl">
        <product><property>aero/qbar-psf</property><property>metrics/Sw-sqft</property><property>metrics/bw-ft</property>
          <sum>
            <product><value>-0.09</value><property>aero/beta-rad</property></product>
            <product><value>-0.45</value><property>aero/bi2vel</property><property>velocities/p-aero-rad_sec</property></product>
            <product><value>0.1</value><property>aero/toy/dail</property></product>
            <product><value>0.02</value><property>fcs/right-aileron-pos-rad</property></product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/coefficient/Cm">
        <product><property>aero/qbar-psf</property><property>metrics/Sw-sqft</property><property>metrics/cbarw-ft</property>
          <sum><value>-0.05</value>
            <product><value>-0.7</value><property>aero/alpha-rad</property></product>
            <product><value>-1.1</value><property>fcs/elevator-pos-rad</property></product>
            <product><value>-12</value><property>aero/ci2vel</property><property>velocities/q-aero-rad_sec</property></product>
          </sum>
        </product>
      </function>
      <function name="aero/coefficient/Cm2">
        <product><property>aero/qbar-psf</property><property>metrics/Sw-sqft</property><property>metrics/cbarw-ft</property>
          <table name="Cm_alpha_absbeta">
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <independentVar lookup="column">aero/mag-beta-deg</independentVar>
            <tableData>
                     0      10     30
              -10   0.01   0.03   0.07
                0   0      0      0
               20  -0.02  -0.06  -0.14
            </tableData>
          </table>
        </product>
      </function>
    </axis>
    <axis name="YAW">
      <function name="aero/coefficient/Cn">
        <product><property>aero/qbar-psf</property><property>metrics/Sw-sqft</property><property>metrics/bw-ft</property>
          <sum>
            <product><value>0.12</value><property>aero/beta-rad</property></product>
            <product><value>-0.15</value><property>aero/bi2vel</property><property>velocities/r-aero-rad_sec</property></product>
            <product><value>0.01</value><sin><property>aero/beta-rad</property></sin><cos><property>aero/alpha-rad</property></cos></product>
            <product><value>0.5</value><min><value>0.02</value><abs><property>aero/beta-rad</property></abs></min><sign><property>aero/beta-rad</property></sign></product>
          </sum>
        </product>
      </function>
      <function name="aero/coefficient/Cn3">
        <product><property>aero/qbar-psf</property><property>metrics/Sw-sqft</property><property>metrics/bw-ft</property>
          <table name="Cn_alpha_beta_rudder">
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <independentVar lookup="column">aero/beta-deg</independentVar>
            <independentVar lookup="table">fcs/rudder-pos-deg</independentVar>
            <tableData breakPoint="-20">
                    -20      0     20
              -10   0.028  0.06   0.092
               30  -0.004  0.06   0.124
            </tableData>
            <tableData breakPoint="20">
                    -20      0     20
              -10  -0.092 -0.06  -0.028
               30  -0.124 -0.06   0.004
            </tableData>
          </table>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
)";

// Hand formulas (angles in rad unless named _deg). The tables hold multilinear data, which
// linear interpolation reproduces exactly: Cm2 = -0.001 a (1 + 0.2 |b|) and
// Cn3 = 0.002 b (1 + a/50) - 0.003 dr (a, b, dr in deg).
double clDe(double de) {  // 1-D table (-0.4,-0.2) (0,0) (0.4,0.3)
    return de < 0 ? 0.5 * de : 0.75 * de;
}

AeroCoefficients expected(const AeroState& s, const Controls& u) {
    const double a = s.alpha_rad, b = s.beta_rad, V_fps = s.V_mps / kFt;
    const double ad = a * kDegPerRad, bd = b * kDegPerRad, rd = u.delta_r_rad * kDegPerRad;
    const double span = 40.0, chord = 5.0;
    const double CL = 0.25 + 4.5 * a + clDe(u.delta_e_rad);
    const double CD = 0.03 + 0.08 * a * a + std::abs(0.05 * b) + std::max(0.0, a - 0.3);
    const double CS = -0.6 * b;
    const double Cl = -0.09 * b - 0.45 * span / (2 * V_fps) * s.p_radps + 0.1 * (u.delta_a_rad * kDegPerRad / 20.0) -
                      0.02 * u.delta_a_rad;
    const double Cm = -0.05 - 0.7 * a - 1.1 * u.delta_e_rad - 12.0 * chord / (2 * V_fps) * s.q_radps -
                      0.001 * ad * (1 + 0.2 * std::abs(bd));
    const double Cn = 0.12 * b - 0.15 * span / (2 * V_fps) * s.r_radps + 0.01 * std::sin(b) * std::cos(a) +
                      0.5 * std::min(0.02, std::abs(b)) * (b < 0 ? -1.0 : 1.0) + 0.002 * bd * (1 + ad / 50.0) - 0.003 * rd;
    // Drag against the velocity (cos a cos b, sin b, sin a cos b); side force along the
    // wind y axis (-cos a sin b, cos b, -sin a sin b); lift perpendicular, up.
    const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
    AeroCoefficients c;
    c.Cx = -CD * ca * cb - CS * ca * sb + CL * sa;
    c.Cy = -CD * sb + CS * cb;
    c.Cz = -CD * sa * cb - CS * sa * sb - CL * ca;
    // Reference point relative to the c.g. (body axes, ft): the c.g. is at x 106.25 in,
    // z -0.75 in (structural) with the pilot, the RP at x 100, z 6 -> (6.25, 0, -6.75) in.
    const double rx = 6.25 / 12.0, rz = -6.75 / 12.0;
    c.Cl = Cl - rz * c.Cy / span;
    c.Cm = Cm + (rz * c.Cx - rx * c.Cz) / chord;
    c.Cn = Cn + rx * c.Cy / span;
    return c;
}

std::vector<std::pair<AeroState, Controls>> points(int n) {
    std::vector<std::pair<AeroState, Controls>> out;
    unsigned seed = 12345u;
    auto U = [&](double lo, double hi) {
        seed = seed * 1103515245u + 12345u;
        return lo + (hi - lo) * ((seed >> 8) & 0xffff) / 65535.0;
    };
    for (int k = 0; k < n; ++k) {
        AeroState s;
        Controls u;
        s.alpha_rad = U(-8, 18) / kDegPerRad, s.beta_rad = U(-18, 18) / kDegPerRad;
        s.p_radps = U(-1, 1), s.q_radps = U(-1, 1), s.r_radps = U(-1, 1), s.V_mps = U(40, 120);
        u.delta_e_rad = U(-0.35, 0.35), u.delta_a_rad = U(-0.3, 0.3), u.delta_r_rad = U(-0.3, 0.3);
        out.emplace_back(s, u);
    }
    return out;
}

AircraftData loadToy() {
    const auto dir = testing::freshDir("toy");
    return importJsbsim(testing::writeFile(dir / "toy.xml", kToy));
}

TEST(JsbsimAnalytic, ForcesAndMomentsMatchTheHandFormulas) {
    const AircraftData a = loadToy();
    double worst = 0.0;
    for (const auto& [s, u] : points(200)) {
        const AeroCoefficients got = a.aerodynamics->coefficients(s, u, a.geometry);
        const AeroCoefficients want = expected(s, u);
        const double g[6] = {got.Cx, got.Cy, got.Cz, got.Cl, got.Cm, got.Cn};
        const double w[6] = {want.Cx, want.Cy, want.Cz, want.Cl, want.Cm, want.Cn};
        for (int i = 0; i < 6; ++i) {
            worst = std::max(worst, std::abs(g[i] - w[i]));
            ASSERT_NEAR(g[i], w[i], 1e-13) << "coefficient " << i << " at alpha " << s.alpha_rad;
        }
    }
    std::printf("[jsbsim toy] worst |error| over 200 points: %.3g\n", worst);
}

TEST(JsbsimAnalytic, GradientsAgreeWithDifferences) {
    const AircraftData a = loadToy();
    ASSERT_TRUE(a.aerodynamics->hasExactGradient());
    for (const auto& [s0, u0] : points(60)) {
        AeroCoefficientGradient grad;
        (void)a.aerodynamics->coefficientsWithGradient(s0, u0, a.geometry, grad);
        for (int j = 0; j < kAeroVariableCount; ++j) {
            const double h = 1e-6;
            auto at = [&](double d) {
                AeroState s = s0;
                Controls u = u0;
                double* v[kAeroVariableCount] = {&s.alpha_rad, &s.beta_rad, &s.p_radps, &s.q_radps, &s.r_radps,
                                                 &s.V_mps, &s.alpha_dot_radps, &u.delta_e_rad, &u.delta_a_rad,
                                                 &u.delta_r_rad};
                *v[j] += d;
                const AeroCoefficients c = a.aerodynamics->coefficients(s, u, a.geometry);
                return Eigen::Matrix<double, 6, 1>(c.Cx, c.Cy, c.Cz, c.Cl, c.Cm, c.Cn);
            };
            const Eigen::Matrix<double, 6, 1> fd = (at(h) - at(-h)) / (2 * h);
            for (int i = 0; i < 6; ++i) EXPECT_NEAR(grad.d(i, j), fd[i], 2e-7 * (1 + std::abs(fd[i]))) << i << "," << j;
        }
    }
}

TEST(JsbsimAnalytic, MassPropertiesWithThePointMassByParallelAxes) {
    const AircraftData a = loadToy();
    const double m_pm = 200 * kLbm, dx = 4.6875 * kFt, dz = 0.9375 * kFt;  // pilot from the c.g., body axes
    EXPECT_NEAR(a.mass.mass_kg, 3200 * kLbm, 1e-9);
    EXPECT_NEAR(a.mass.Ix_kgm2, 1000 * kSlugFt2 + m_pm * dz * dz, 1e-9);
    EXPECT_NEAR(a.mass.Iy_kgm2, 3000 * kSlugFt2 + m_pm * (dx * dx + dz * dz), 1e-9);
    EXPECT_NEAR(a.mass.Iz_kgm2, 3500 * kSlugFt2 + m_pm * dx * dx, 1e-9);
    // JSBSim's ixz = 100 is a product of inertia of -100 slug ft^2.
    EXPECT_NEAR(a.mass.Ixz_kgm2, -100 * kSlugFt2 + m_pm * dx * dz, 1e-9);
    EXPECT_NEAR(a.geometry.S_m2, 200 * kFt * kFt, 1e-12);
    EXPECT_NEAR(a.geometry.b_m, 40 * kFt, 1e-12);
    EXPECT_NEAR(a.geometry.cbar_m, 5 * kFt, 1e-12);
}

TEST(JsbsimAnalytic, ThrustAlongTheTiltedEngineAxis) {
    const AircraftData a = loadToy();
    ASSERT_TRUE(a.propulsion);
    Controls u;
    u.thrust_N = 1000.0;
    const BodyForcesMoments f = a.propulsion->forcesAndMoments(AeroState{}, u);
    const double th = 2.0 / kDegPerRad, in = kFt / 12.0;
    EXPECT_NEAR(f.X, 1000 * std::cos(th), 1e-9);
    EXPECT_NEAR(f.Z, -1000 * std::sin(th), 1e-9);
    EXPECT_NEAR(f.Y, 0.0, 1e-12);
    // Engine 93.75 in aft of and 9.25 in below the c.g.
    EXPECT_NEAR(f.M, 1000 * (9.25 * std::cos(th) - 93.75 * std::sin(th)) * in, 1e-9);
    EXPECT_NEAR(f.L, 0.0, 1e-12);
    EXPECT_NEAR(f.N, 0.0, 1e-12);
}

TEST(JsbsimAnalytic, ReportAndFormulationsSeeTheImport) {
    const auto dir = testing::freshDir("toy_sys");
    const auto file = testing::writeFile(dir / "toy.xml", kToy);
    const std::shared_ptr<const DynamicalSystem> sys = loadModel(file.string(), "wind8");
    EXPECT_EQ(sys->stateCount(), 8);
    EXPECT_TRUE(sys->hasExactJacobian());
    EXPECT_EQ(sys->symmetries().size(), 1u) << "symmetric data, no rotor: the mirror is declared";
    const auto r = importReportOf(*sys);
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(r->format, "JSBSim");
    EXPECT_TRUE(r->mirror_symmetric);
    EXPECT_EQ(r->tables.size(), 3u);
    const std::string text = formatImportReport(*r);
    for (const char* piece : {"Cm_alpha_absbeta", "aero/mag-beta-deg [0 .. 30, 3 nodes]", "aero/alpha-rad -> alpha (rad)",
                              "flight_control", "FCS not simulated", "LIFT: aero/coefficient/CL + aero/coefficient/CLde",
                              "fcs/right-aileron-pos-rad"})
        EXPECT_NE(text.find(piece), std::string::npos) << piece << " not in:\n" << text;
    // An asymmetric term (a constant rolling moment) removes the declared mirror.
    const std::string asym = testing::replaced(kToy, "<value>-0.09</value>", "<value>-0.09</value></product><product><value>0.01</value><value>1</value>");
    const auto f2 = testing::writeFile(dir / "asym.xml", asym);
    const auto sys2 = loadModel(f2.string(), "wind8");
    EXPECT_TRUE(sys2->symmetries().empty());
    EXPECT_FALSE(importReportOf(*sys2)->mirror_symmetric);
}

}  // namespace
}  // namespace spinscape::core
