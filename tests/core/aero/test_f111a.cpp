// The F-111A table model against its own CSV files (read independently), Warley's
// build-up (eqs B-18..B-23), mirror asymmetry, gradients and flags.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

#include "F111aCsv.h"
#include "spinscape/core/aircraft/AircraftLoader.h"
#include "spinscape/core/aircraft/TableAerodynamicModel.h"

using namespace spinscape::core;
using f111a_test::value1;
using f111a_test::value2;

namespace {

constexpr double kDeg = 1.0 / kDegPerRad;

AircraftData load(std::optional<Interpolation> i = std::nullopt) {
    AircraftLoadOptions o;
    o.interpolation = i;
    return loadAircraftData(builtinModelFile("f111a"), o);
}

const Interpolation kAll[] = {Interpolation::Linear, Interpolation::Spline, Interpolation::Monotone};

/// A random flight condition: alpha and beta uniform in the given ranges (deg), rates in
/// +-0.5 rad/s, controls in -20..10 deg, V uniform in [V_lo, V_hi] m/s.
std::pair<AeroState, Controls> randomCondition(std::mt19937& rng, double a_lo, double a_hi, double b_lo,
                                               double b_hi, double V_lo, double V_hi) {
    std::uniform_real_distribution<double> ua(a_lo, a_hi), ub(b_lo, b_hi), ur(-0.5, 0.5), uv(V_lo, V_hi),
        ud(-20, 10);
    AeroState s;
    s.alpha_rad = ua(rng) * kDeg;
    s.beta_rad = ub(rng) * kDeg;
    s.p_radps = ur(rng);
    s.q_radps = ur(rng);
    s.r_radps = ur(rng);
    s.V_mps = uv(rng);
    Controls u;
    u.delta_e_rad = ud(rng) * kDeg;
    u.delta_a_rad = ud(rng) * kDeg;
    u.delta_r_rad = ud(rng) * kDeg;
    return {s, u};
}

}  // namespace

TEST(F111a, LoadsMassGeometryLimitsInSi) {
    const AircraftData a = load();
    EXPECT_EQ(a.name, "f111a");
    EXPECT_TRUE(a.warnings.empty());
    EXPECT_TRUE(a.imperial_display);
    EXPECT_NEAR(a.g_mps2, 32.174 * 0.3048, 1e-12);
    EXPECT_NEAR(a.mass.mass_kg, 50000.0 * 4.4482216152605 / (32.174 * 0.3048), 1e-9);
    EXPECT_NEAR(a.mass.mass_kg / 14.59390293720636, 1554.0499, 1e-3);  // slug, Warley app. A
    EXPECT_NEAR(a.mass.Iz_kgm2, 351500.0 * 1.3558179483314004, 1e-6);
    EXPECT_NEAR(a.geometry.S_m2, 525.0 * 0.3048 * 0.3048, 1e-12);
    EXPECT_NEAR(a.geometry.b_m, 63.0 * 0.3048, 1e-12);
    EXPECT_NEAR(a.delta_e_min_rad, -25.0 * kDeg, 1e-15);
    EXPECT_NEAR(a.delta_e_max_rad, 10.0 * kDeg, 1e-15);
    EXPECT_NEAR(a.default_h_m, 20000 * 0.3048, 1e-9);
    EXPECT_NEAR(a.default_V_mps, 500 * 0.3048, 1e-12);
}

TEST(F111a, CoefficientsAtTableNodesEqualTheTables) {
    for (Interpolation interp : kAll) {
        const AircraftData a = load(interp);
        for (int i = 0; i < 21; i += 3) {
            for (int j = 0; j < 9; j += 2) {
                AeroState s;
                s.alpha_rad = (-10 + 5 * i) * kDeg;
                s.beta_rad = (-40 + 10 * j) * kDeg;
                s.V_mps = 150;
                const AeroCoefficients c = a.aerodynamics->coefficients(s, Controls{}, a.geometry);
                EXPECT_NEAR(c.Cx, value1("Cx", i), 1e-12);
                EXPECT_NEAR(c.Cz, value1("Cz", i), 1e-12);
                EXPECT_NEAR(c.Cy, value2("Cy", i, j), 1e-12);
                EXPECT_NEAR(c.Cl, value2("Cl", i, j), 1e-12);
                EXPECT_NEAR(c.Cm, value2("Cm", i, j), 1e-12);
                EXPECT_NEAR(c.Cn, value2("Cn", i, j), 1e-12) << interpolationName(interp) << " " << i << " " << j;
            }
        }
    }
}

TEST(F111a, BuildUpWithControlsAndRatesFollowsWarleyB18toB23) {
    // At nodes and beta = 0, every coefficient is its table plus per-degree control
    // derivatives times degrees and rate derivatives times p b/2V, q cbar/2V, r b/2V.
    const AircraftData a = load(Interpolation::Spline);
    const double b = 63.0, c = 9.04, V = 600.0;  // ft, ft/s: the nondimensional rates need no conversion
    const double de = -7.0, da = 4.0, dr = -11.0, p = 0.3, q = -0.1, r = 0.2;  // deg, rad/s
    for (int i : {0, 4, 8, 9, 13, 20}) {
        AeroState s;
        s.alpha_rad = (-10 + 5 * i) * kDeg;
        s.V_mps = V * 0.3048;
        s.p_radps = p;
        s.q_radps = q;
        s.r_radps = r;
        Controls u;
        u.delta_e_rad = de * kDeg;
        u.delta_a_rad = da * kDeg;
        u.delta_r_rad = dr * kDeg;
        const AeroCoefficients k = a.aerodynamics->coefficients(s, u, a.geometry);
        const double ph = p * b / (2 * V), qh = q * c / (2 * V), rh = r * b / (2 * V);
        EXPECT_NEAR(k.Cx, value1("Cx", i) + value1("Cxde", i) * de, 1e-12);
        EXPECT_NEAR(k.Cz, value1("Cz", i) + value1("Czde", i) * de, 1e-12);
        EXPECT_NEAR(k.Cm, value2("Cm", i, 4) + value1("Cmde", i) * de + value1("Cmq", i) * qh, 1e-12);
        EXPECT_NEAR(k.Cy, value2("Cy", i, 4) + value1("Cyda", i) * da + value1("Cydr", i) * dr + value1("Cyp", i) * ph +
                              value1("Cyr", i) * rh, 1e-12);
        EXPECT_NEAR(k.Cl, value2("Cl", i, 4) + value1("Clda", i) * da + value1("Cldr", i) * dr + value1("Clp", i) * ph +
                              value1("Clr", i) * rh, 1e-12);
        EXPECT_NEAR(k.Cn, value2("Cn", i, 4) + value1("Cnda", i) * da + value1("Cndr", i) * dr + value1("Cnp", i) * ph +
                              value1("Cnr", i) * rh, 1e-12);
    }
}

TEST(F111a, MirrorAsymmetryEqualsWhatTheTablesContain) {
    // Mirror: (beta, p, r, delta_a, delta_r) -> negatives. Lateral coefficients of a
    // symmetric aircraft change sign, longitudinal ones stay. The control and rate terms
    // are exactly odd here, so the residuals are the tables' own: Cy(a,-b) + Cy(a,b) and
    // Cm(a,-b) - Cm(a,b), computed from the CSV files directly.
    const AircraftData a = load(Interpolation::Linear);
    double largest = 0.0;
    for (int i = 0; i < 21; ++i) {
        for (int j = 0; j < 9; ++j) {
            AeroState s;
            s.alpha_rad = (-10 + 5 * i) * kDeg;
            s.beta_rad = (-40 + 10 * j) * kDeg;
            s.V_mps = 150;
            s.p_radps = 0.2;
            s.r_radps = -0.15;
            s.q_radps = 0.05;
            Controls u;
            u.delta_a_rad = 5 * kDeg;
            u.delta_r_rad = -8 * kDeg;
            u.delta_e_rad = -3 * kDeg;
            AeroState m = s;
            m.beta_rad = -s.beta_rad;
            m.p_radps = -s.p_radps;
            m.r_radps = -s.r_radps;
            Controls um = u;
            um.delta_a_rad = -u.delta_a_rad;
            um.delta_r_rad = -u.delta_r_rad;
            const AeroCoefficients c = a.aerodynamics->coefficients(s, u, a.geometry);
            const AeroCoefficients cm = a.aerodynamics->coefficients(m, um, a.geometry);
            const int jm = 8 - j;
            EXPECT_NEAR(c.Cy + cm.Cy, value2("Cy", i, j) + value2("Cy", i, jm), 1e-12);
            EXPECT_NEAR(c.Cl + cm.Cl, value2("Cl", i, j) + value2("Cl", i, jm), 1e-12);
            EXPECT_NEAR(c.Cn + cm.Cn, value2("Cn", i, j) + value2("Cn", i, jm), 1e-12);
            EXPECT_NEAR(cm.Cm - c.Cm, value2("Cm", i, jm) - value2("Cm", i, j), 1e-12);
            EXPECT_NEAR(cm.Cx - c.Cx, 0.0, 1e-15);
            EXPECT_NEAR(cm.Cz - c.Cz, 0.0, 1e-15);
            largest = std::max(largest, std::abs(cm.Cm - c.Cm));
        }
    }
    // The data README names Cm at alpha 45 (beta -+10: -0.1150 vs -0.5500) as the worst.
    EXPECT_NEAR(largest, 0.5500 - 0.1150, 1e-12);
}

TEST(F111a, AnalyticGradientsAgreeWithFiniteDifferences) {
    std::mt19937 rng(11);
    for (Interpolation interp : kAll) {
        const AircraftData a = load(interp);
        const auto& model = *a.aerodynamics;
        ASSERT_TRUE(model.hasExactGradient());
        for (int trial = 0; trial < 100; ++trial) {
            const auto [s, u] = randomCondition(rng, -9, 89, -39, 39, 80, 250);
            AeroCoefficientGradient exact, fd;
            model.coefficientsWithGradient(s, u, a.geometry, exact);
            model.AerodynamicModel::coefficientsWithGradient(s, u, a.geometry, fd);  // central differences
            for (int r = 0; r < 6; ++r)
                for (int k = 0; k < kAeroVariableCount; ++k)
                    EXPECT_NEAR(exact.d(r, k), fd.d(r, k), 2e-6 * (1 + std::abs(fd.d(r, k))))
                        << interpolationName(interp) << " row " << r << " column " << k;
        }
    }
}

TEST(F111a, PackedTermGroupsEqualTheTermByTermSum) {
    // coefficients() runs the tables that share axes together from packed cells;
    // contributions() evaluates every term through its own Table. Off the nodes, inside and
    // beyond the data (clamped), the two must agree to rounding.
    std::mt19937 rng(5);
    for (Interpolation interp : kAll) {
        const AircraftData a = load(interp);
        const auto& model = dynamic_cast<const TableAerodynamicModel&>(*a.aerodynamics);
        for (int trial = 0; trial < 200; ++trial) {
            const auto [s, u] = randomCondition(rng, -20, 100, -50, 50, 150, 150);
            const AeroCoefficients c = model.coefficients(s, u, a.geometry);
            double sum[6] = {0, 0, 0, 0, 0, 0};
            for (const auto& term : model.contributions(s, u, a.geometry)) sum[term.coefficient] += term.value;
            const double packed[6] = {c.Cx, c.Cy, c.Cz, c.Cl, c.Cm, c.Cn};
            for (int k = 0; k < 6; ++k)
                EXPECT_NEAR(packed[k], sum[k], 1e-13) << interpolationName(interp) << " coefficient " << k;
        }
    }
}

TEST(F111a, FlagsNameTheTableAndVariableOutsideTheData) {
    const AircraftData a = load();
    AeroState s;
    s.V_mps = 150;
    s.alpha_rad = 30 * kDeg;
    EXPECT_FALSE(a.aerodynamics->flags(s, Controls{}).outside_table);
    s.beta_rad = 45 * kDeg;
    const EvaluationFlags f = a.aerodynamics->flags(s, Controls{});
    EXPECT_TRUE(f.outside_table);
    EXPECT_NE(f.detail.find("table Cn: beta = 45 deg outside [-40, 40] deg"), std::string::npos) << f.detail;
    s.beta_rad = 0;
    s.alpha_rad = 95 * kDeg;
    const EvaluationFlags g = a.aerodynamics->flags(s, Controls{});
    EXPECT_NE(g.detail.find("table Cx: alpha = 95 deg"), std::string::npos) << g.detail;
    // Clamped: the value at 95 deg is the value at 90 deg.
    AeroState edge = s;
    edge.alpha_rad = 90 * kDeg;
    EXPECT_DOUBLE_EQ(a.aerodynamics->coefficients(s, {}, a.geometry).Cm,
                     a.aerodynamics->coefficients(edge, {}, a.geometry).Cm);
}
