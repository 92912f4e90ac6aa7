// Rotary-balance blending (BACTM app. B, D.1) on a small synthetic model.
#include <gtest/gtest.h>

#include <cmath>

#include "spinscape/core/aircraft/RotaryBalance.h"
#include "spinscape/core/aircraft/TableAerodynamicModel.h"

using namespace spinscape::core;

namespace {

constexpr double kDeg = 1.0 / kDegPerRad;

/// Cn = Cnr(alpha) r_hat + Cnp p_hat, plus an RB table dCn(alpha, omega_hat) = 0.1 +
/// (0.02 + 0.001 alpha_deg) omega_hat^2 ... with a static part 0.1 that subtract_zero_rate removes.
TableAerodynamicModel makeModel(bool substitute) {
    const std::vector<double> alpha{0, 30 * kDeg, 60 * kDeg, 90 * kDeg};
    const std::vector<double> omega{-0.4, -0.2, 0.0, 0.2, 0.4};
    std::vector<double> rb;
    for (double a : alpha)
        for (double w : omega) rb.push_back(0.1 + (0.02 + 0.001 * a * kDegPerRad) * w * std::abs(w) * 10);
    std::vector<Table> tables;
    tables.emplace_back("Cnr", std::vector<TableAxis>{{"alpha", alpha}}, std::vector<double>{-0.3, -0.3, -0.3, -0.3},
                        Interpolation::Linear);
    tables.emplace_back("Cnp", std::vector<TableAxis>{{"alpha", alpha}}, std::vector<double>{0.05, 0.05, 0.05, 0.05},
                        Interpolation::Linear);
    tables.emplace_back("Cn_rb", std::vector<TableAxis>{{"alpha", alpha}, {"omega_hat", omega}}, rb, Interpolation::Spline);
    std::vector<AeroTerm> terms{{5, 0, TermFactor::RHat, 1.0, false}, {5, 1, TermFactor::PHat, 1.0, false}};
    RotaryBalanceTerms rbt;
    rbt.terms = {{5, 2, TermFactor::One, 1.0, true}};
    rbt.substitute_rates = substitute;
    return TableAerodynamicModel(std::move(tables), std::move(terms), rbt);
}

}  // namespace

TEST(RotaryBalance, HysteresisSwitchOnAbove55OffBelow30) {
    const double on = 55 * kDeg, off = 30 * kDeg;
    bool state = false;
    state = updateRotarySwitch(state, 50 * kDeg, on, off);
    EXPECT_FALSE(state);  // rising through 50: still off
    state = updateRotarySwitch(state, 56 * kDeg, on, off);
    EXPECT_TRUE(state);
    state = updateRotarySwitch(state, 40 * kDeg, on, off);
    EXPECT_TRUE(state);  // falling through 40: stays on
    state = updateRotarySwitch(state, 29 * kDeg, on, off);
    EXPECT_FALSE(state);
    AircraftData none;
    EXPECT_FALSE(updateRotarySwitch(true, 80 * kDeg, none));
}

TEST(RotaryBalance, BlendsIncrementAndSubstitutesRates) {
    const TableAerodynamicModel model = makeModel(true);
    const ReferenceGeometry g{50.0, 20.0, 3.0};
    AeroState s;
    s.alpha_rad = 60 * kDeg;
    s.V_mps = 100;
    s.p_radps = 0.5;
    s.r_radps = 1.0;
    const double kb = g.b_m / (2 * s.V_mps);
    // Off: plain rate terms.
    const double off = model.coefficients(s, {}, g).Cn;
    EXPECT_NEAR(off, -0.3 * s.r_radps * kb + 0.05 * s.p_radps * kb, 1e-14);
    // On: RB increment at omega_hat = (p cos a + r sin a) b/2V (B.4.1), minus its static part,
    // and the rate terms with p sin a, r cos a (B.4.2-3).
    s.rotary_on = true;
    const double w = rotaryRate(s.p_radps, s.r_radps, s.alpha_rad) * kb;
    ASSERT_LT(std::abs(w), 0.4);
    const Table& rb = model.tables()[2];
    const double x[2] = {s.alpha_rad, w}, x0[2] = {s.alpha_rad, 0.0};
    const double expected = -0.3 * s.r_radps * std::cos(s.alpha_rad) * kb +
                            0.05 * s.p_radps * std::sin(s.alpha_rad) * kb + rb.evaluate(x) - rb.evaluate(x0);
    EXPECT_NEAR(model.coefficients(s, {}, g).Cn, expected, 1e-14);
    // At alpha = 60 (a node) the synthetic increment is (0.02 + 0.06) * 10 w |w| exactly on nodes of w.
    EXPECT_GT(std::abs(model.coefficients(s, {}, g).Cn - off), 1e-3);
    // Without substitution only the increment is added.
    const TableAerodynamicModel plain = makeModel(false);
    EXPECT_NEAR(plain.coefficients(s, {}, g).Cn, off + rb.evaluate(x) - rb.evaluate(x0), 1e-14);
}

TEST(RotaryBalance, GradientWithSwitchOnAgreesWithFiniteDifferences) {
    const TableAerodynamicModel model = makeModel(true);
    const ReferenceGeometry g{50.0, 20.0, 3.0};
    AeroState s;
    s.alpha_rad = 47 * kDeg;
    s.V_mps = 90;
    s.p_radps = 0.4;
    s.r_radps = 0.7;
    s.rotary_on = true;
    AeroCoefficientGradient exact, fd;
    model.coefficientsWithGradient(s, {}, g, exact);
    model.AerodynamicModel::coefficientsWithGradient(s, {}, g, fd);
    for (int k = 0; k < kAeroVariableCount; ++k) EXPECT_NEAR(exact.d(5, k), fd.d(5, k), 1e-7) << k;
    EXPECT_NE(exact.d(5, kAeroAlpha), 0.0);
}
