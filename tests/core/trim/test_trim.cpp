// Trim conditions: convergence to |residual| < 1e-10 with the condition satisfied, clear
// failures, the same equilibria in wind8 and body12, and the multi-start search.

#include <gtest/gtest.h>

#include "../models/SyntheticAircraft.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/aircraft/AircraftLoader.h"
#include "spinscape/core/models/AircraftFormulations.h"
#include "spinscape/core/models/ModelRegistry.h"
#include "spinscape/core/models/StateConversion.h"
#include "spinscape/core/trim/TrimConditions.h"

namespace spinscape::core {
namespace {

constexpr double kDeg = 1.0 / kDegPerRad;

double stateOf(const DynamicalSystem& s, const TrimResult& r, const char* n) { return r.x[s.requireStateIndex(n)]; }
double paramOf(const DynamicalSystem& s, const TrimResult& r, const char* n) { return r.p[s.requireParameterIndex(n)]; }

TEST(Trim, LevelFlightOfASymmetricAircraft) {
    auto sys = makeAircraftSystem(testing::syntheticAircraft(), "wind8");
    TrimSpec spec{TrimCondition::Level};
    spec.V_mps = 140.0;
    const TrimResult r = trim(*sys, sys->defaultState(), sys->defaultParameters(), spec);
    ASSERT_EQ(r.status, TrimStatus::Converged) << r.reason;
    EXPECT_LT(r.residual_norm, 1e-10);
    EXPECT_LT((*sys)(r.x, r.p).norm(), 1e-10);
    EXPECT_NEAR(stateOf(*sys, r, "V"), 140.0, 1e-10);
    EXPECT_NEAR(stateOf(*sys, r, "theta"), stateOf(*sys, r, "alpha"), 1e-10);  // gamma = 0, wings level
    EXPECT_NEAR(stateOf(*sys, r, "beta"), 0.0, 1e-10);                          // symmetric aircraft
    EXPECT_NEAR(paramOf(*sys, r, "delta_a"), 0.0, 1e-10);
    EXPECT_GT(paramOf(*sys, r, "thrust"), 0.0);
    EXPECT_TRUE(std::isfinite(r.condition_number));
    EXPECT_EQ(r.eigenvalues.size(), 8u);
}

TEST(Trim, ClimbAndTurn) {
    auto sys = makeAircraftSystem(testing::syntheticAircraft(), "wind8");
    TrimSpec climb{TrimCondition::Climb};
    climb.V_mps = 150.0;
    climb.gamma_rad = 5 * kDeg;
    const TrimResult c = trim(*sys, sys->defaultState(), sys->defaultParameters(), climb);
    ASSERT_EQ(c.status, TrimStatus::Converged) << c.reason;
    Vector y(sys->outputs().size());
    sys->evaluateOutputs(c.x, c.p, y);
    EXPECT_NEAR(y[1], 5 * kDeg, 1e-10);  // gamma output
    TrimSpec turn{TrimCondition::Turn};
    turn.V_mps = 150.0;
    turn.bank_rad = 30 * kDeg;
    const TrimResult t = trim(*sys, sys->defaultState(), sys->defaultParameters(), turn);
    ASSERT_EQ(t.status, TrimStatus::Converged) << t.reason;
    EXPECT_LT(t.residual_norm, 1e-10);
    sys->evaluateOutputs(t.x, t.p, y);
    EXPECT_NEAR(stateOf(*sys, t, "phi"), 30 * kDeg, 1e-10);
    EXPECT_NEAR(stateOf(*sys, t, "beta"), 0.0, 1e-10);
    EXPECT_NEAR(y[1], 0.0, 1e-10);  // level
    // A coordinated turn at beta = 0: heading rate close to g tan(phi)/V (exact only at alpha = 0).
    EXPECT_NEAR(y[0], 9.80665 * std::tan(30 * kDeg) / 150.0, 0.05 * y[0]);
    TrimSpec byload = turn;
    byload.bank_rad = std::numeric_limits<double>::quiet_NaN();
    byload.load_factor = 1.0 / std::cos(30 * kDeg);
    const TrimResult t2 = trim(*sys, sys->defaultState(), sys->defaultParameters(), byload);
    ASSERT_EQ(t2.status, TrimStatus::Converged);
    EXPECT_LT((t2.x - t.x).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(Trim, Wind8AndBody12HaveTheSameEquilibrium) {
    auto data = testing::syntheticAircraft();
    auto w8 = makeAircraftSystem(data, "wind8");
    auto b12 = makeAircraftSystem(data, "body12");
    TrimSpec spec{TrimCondition::Climb};
    spec.V_mps = 130.0;
    spec.gamma_rad = -3 * kDeg;
    const TrimResult r = trim(*w8, w8->defaultState(), w8->defaultParameters(), spec);
    ASSERT_TRUE(r.converged()) << r.reason;
    const double h = r.p[7];
    const Vector xb = windToBodyState(r.x, 0.4, 0, 0, h);
    Vector pb = b12->defaultParameters();
    pb.head<7>() = r.p.head<7>();
    const Vector fb = (*b12)(xb, pb);
    EXPECT_LT(fb.head<8>().cwiseAbs().maxCoeff(), 1e-9);  // u..theta steady
    EXPECT_NEAR(fb[11], 130.0 * std::sin(-3 * kDeg), 1e-9);  // h_dot = V sin(gamma)
}

TEST(Trim, LevelFlightBeyondTheElevatorLimitSaysSo) {
    auto sys = loadModel("f111a");
    Vector p = sys->defaultParameters();
    p[sys->requireParameterIndex("h")] = 20000 * kMetresPerFoot;
    TrimSpec spec{TrimCondition::Level};
    spec.V_mps = 500 * kMetresPerFoot;
    const TrimResult ok = trim(*sys, sys->defaultState(), p, spec);
    EXPECT_EQ(ok.status, TrimStatus::Converged) << ok.reason;
    EXPECT_LT(ok.residual_norm, 1e-10);
    // Too slow for the F-111A: the lift needed is beyond the tables' CL max (no trim).
    spec.V_mps = 150 * kMetresPerFoot;
    const TrimResult slow = trim(*sys, sys->defaultState(), p, spec);
    EXPECT_NE(slow.status, TrimStatus::Converged);
    EXPECT_GT(slow.residual_norm, 1e-6);
    EXPECT_NE(slow.reason.find("largest residual"), std::string::npos) << slow.reason;
    // The synthetic aircraft at 30 m/s trims (alpha 57 deg), but only with the elevator
    // beyond its stop (-29.9 deg).
    auto syn = makeAircraftSystem(testing::syntheticAircraft(), "wind8");
    TrimSpec low{TrimCondition::Level};
    low.V_mps = 30.0;
    const TrimResult beyond = trim(*syn, syn->defaultState(), syn->defaultParameters(), low);
    EXPECT_LT(beyond.residual_norm, 1e-10);
    ASSERT_EQ(beyond.status, TrimStatus::OutOfLimits) << beyond.reason;
    EXPECT_LT(paramOf(*syn, beyond, "delta_e"), -25 * kDeg);
    EXPECT_EQ(beyond.reason.rfind("delta_e = -", 0), 0u) << beyond.reason;
    EXPECT_NE(beyond.reason.find("deg is beyond the limit -25 deg"), std::string::npos) << beyond.reason;
}

TEST(Trim, AlflexTrivialTrimAndConditionsItCannotDo) {
    auto sys = loadModel("alflex");
    Vector x = sys->defaultState();
    x[2] = 0.2, x[4] = -0.1;  // perturbed guess
    const TrimResult r = trim(*sys, x, sys->defaultParameters(), TrimSpec{});
    ASSERT_TRUE(r.converged()) << r.reason;
    EXPECT_LT((r.x - sys->defaultState()).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_THROW(trim(*sys, x, sys->defaultParameters(), TrimSpec{TrimCondition::Level}), InputError);
    auto w8 = makeAircraftSystem(testing::syntheticAircraft(), "wind8");
    EXPECT_THROW(trim(*w8, w8->defaultState(), w8->defaultParameters(), TrimSpec{TrimCondition::VelocityVectorRoll}),
                 InputError);
}

TEST(Trim, VelocityVectorRollInWind5) {
    auto sys = makeAircraftSystem(testing::syntheticAircraft(), "wind5");
    Vector x = sys->defaultState();
    x[3] = 5 * kDeg;
    TrimSpec spec{TrimCondition::VelocityVectorRoll};
    spec.roll_rate_radps = 60 * kDeg;
    Vector p = sys->defaultParameters();
    p[0] = -2 * kDeg;
    const TrimResult r = trim(*sys, x, p, spec);
    ASSERT_TRUE(r.converged()) << r.reason;
    Vector y(sys->outputs().size());
    sys->evaluateOutputs(r.x, r.p, y);
    EXPECT_NEAR(y[0], 60 * kDeg, 1e-10);
    EXPECT_NEAR(r.x[4], 0.0, 1e-10);
    EXPECT_GT(std::abs(paramOf(*sys, r, "delta_a")), 1e-4);
}

TEST(Trim, MultiStartMergesDuplicatesAndMirrorImages) {
    auto sys = loadModel("alflex");
    Vector p = sys->defaultParameters();
    p[0] = 7 * kDeg;  // Delta delta_e = 4 deg, delta_a = 0: symmetric parameters
    MultiStartOptions o;
    o.starts = 60;
    const auto found = multiStartEquilibria(*sys, p, o);
    ASSERT_FALSE(found.empty());
    int mirrored = 0;
    for (size_t i = 0; i < found.size(); ++i) {
        EXPECT_LT(found[i].result.residual_norm, 1e-10);
        mirrored += found[i].has_mirror;
        for (size_t j = 0; j < i; ++j) {
            EXPECT_GT((found[i].result.x - found[j].result.x).cwiseAbs().maxCoeff(), 1e-6);
            const Vector m = sys->symmetries()[0].applyToState(found[i].result.x);
            EXPECT_GT((m - found[j].result.x).cwiseAbs().maxCoeff(), 1e-6);
        }
    }
    EXPECT_GE(mirrored, 1);  // rolling solutions come in mirror pairs
}

}  // namespace
}  // namespace spinscape::core
