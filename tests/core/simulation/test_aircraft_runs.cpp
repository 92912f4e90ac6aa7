// Simulations of the shipped aircraft: a trimmed aircraft stays trimmed, body12 and wind8
// agree, derived outputs are consistent, ALFLEX gets its fixed V.
#include <gtest/gtest.h>

#include <cmath>

#include "spinscape/core/models/ModelRegistry.h"
#include "spinscape/core/models/StateConversion.h"
#include "spinscape/core/simulation/ModelContext.h"
#include "spinscape/core/simulation/Simulator.h"
#include "spinscape/core/trim/TrimConditions.h"

using namespace spinscape::core;

namespace {
struct Trimmed {
    std::unique_ptr<DynamicalSystem> wind;
    TrimResult trim;
};
Trimmed levelTrim() {
    Trimmed t;
    t.wind = loadModel("f111a", "wind8");
    Vector x = t.wind->defaultState(), p = t.wind->defaultParameters();
    x[*t.wind->stateIndex("V")] = 500.0 * kMetresPerFoot;
    p[*t.wind->parameterIndex("h")] = 20000.0 * kMetresPerFoot;
    TrimSpec spec;
    spec.condition = TrimCondition::Level;
    spec.V_mps = 500.0 * kMetresPerFoot;
    t.trim = trim(*t.wind, x, p, spec);
    return t;
}
SimulationOptions options(double duration) {
    SimulationOptions o;
    o.duration = duration;
    o.integrator.dt = 0.01;
    o.output_interval = 0.1;
    return o;
}
}  // namespace

TEST(AircraftRuns, TrimmedF111StaysTrimmedInWindAxes) {
    const Trimmed t = levelTrim();
    ASSERT_TRUE(t.trim.converged()) << t.trim.reason;
    ControlledSystem rhs(*t.wind, t.trim.p, {});
    const auto r = Simulator(rhs, options(10.0)).run(t.trim.x);
    ASSERT_EQ(r.end_reason, EndReason::TimeLimit) << r.end_message;
    const auto& s = t.wind->states();
    for (Eigen::Index i = 0; i < t.trim.x.size(); ++i) {
        const double drift = std::abs(s[i].toDisplay(r.x_end[i] - t.trim.x[i]));
        EXPECT_LT(drift, 1e-5) << s[i].name;  // deg, deg/s, ft/s after 10 s
    }
    // Level flight: gamma 0, h constant (the auxiliary altitude integrates hdot = 0), and the
    // body-axis specific force balances gravity's body-z component: nz = -az = cos(theta).
    const size_t last = r.sampleCount() - 1;
    EXPECT_NEAR(r.at(last, r.column("gamma")), 0.0, 1e-8);
    EXPECT_NEAR(r.at(last, r.column("n_z")), std::cos(r.at(last, r.column("theta"))), 1e-6);
    EXPECT_NEAR(r.at(last, r.column("h")), 20000.0 * kMetresPerFoot, 1e-3);
    EXPECT_NEAR(r.at(last, r.column("x")), 10.0 * 500.0 * kMetresPerFoot, 1e-2);
}

TEST(AircraftRuns, Body12AndWind8GiveTheSameTrajectory) {
    const Trimmed t = levelTrim();
    ASSERT_TRUE(t.trim.converged());
    auto body = loadModel("f111a", "body12");
    Vector x8 = t.trim.x;
    x8[*t.wind->stateIndex("p")] += 0.05;  // a roll disturbance, so lateral motion develops
    x8[*t.wind->stateIndex("q")] += 0.02;
    Vector x12 = windToBodyState(x8, 0.0, 0.0, 0.0, 20000.0 * kMetresPerFoot);
    Vector p12 = body->defaultParameters();
    for (Eigen::Index k = 0; k < p12.size(); ++k)
        if (auto i = t.wind->parameterIndex(body->parameters()[k].name)) p12[k] = t.trim.p[*i];
    ControlledSystem r8(*t.wind, t.trim.p, {}), r12(*body, p12, {});
    SimulationOptions o = options(5.0);
    o.integrator.kind = IntegratorKind::DormandPrince54;
    o.integrator.rtol = o.integrator.atol = 1e-10;
    const auto a = Simulator(r8, o).run(x8), b = Simulator(r12, o).run(x12);
    // The density of wind8 uses the parameter h, body12 its altitude state: allow for the
    // small altitude change in 5 s by comparing at modest tolerances.
    for (const char* name : {"alpha", "beta", "V", "p", "q", "r", "phi", "theta", "psi"}) {
        const double va = a.at(a.sampleCount() - 1, a.column(name));
        const double vb = b.at(b.sampleCount() - 1, b.column(name));
        EXPECT_NEAR(va, vb, 1e-3 * (1.0 + std::abs(va))) << name;
    }
}

TEST(AircraftRuns, EnergyRateMatchesTheEnergyHistory) {
    const Trimmed t = levelTrim();
    ASSERT_TRUE(t.trim.converged());
    ControlledSystem rhs(*t.wind, t.trim.p, {});
    SimulationOptions o = options(4.0);
    o.inertia = modelContext(*t.wind, "f111a").inertia;
    ASSERT_TRUE(o.inertia.has_value());
    o.integrator.kind = IntegratorKind::DormandPrince54;
    o.integrator.rtol = o.integrator.atol = 1e-11;
    o.output_interval = 0.001;
    Vector x = t.trim.x;
    x[*t.wind->stateIndex("q")] += 0.1;
    const auto r = Simulator(rhs, o).run(x);
    const int cE = r.column("KE"), cEdot = r.column("KEdot");
    ASSERT_GE(cE, 0);
    for (size_t i = 500; i + 1 < r.sampleCount(); i += 500) {
        const double central = (r.at(i + 1, cE) - r.at(i - 1, cE)) / 0.002;
        EXPECT_NEAR(central, r.at(i, cEdot), 1e-3 * std::abs(r.at(i, cEdot)) + 1.0) << i;
    }
}

TEST(AircraftRuns, AlflexFiveStateGetsItsFixedSpeedAndHeading) {
    auto sys = loadModel("alflex", "alflex5");
    const ModelContext ctx = modelContext(*sys, "alflex");
    ASSERT_TRUE(std::isfinite(ctx.reference_speed_mps));
    EXPECT_NEAR(ctx.reference_speed_mps, 73.84, 1e-9);
    ControlledSystem rhs(*sys, sys->defaultParameters(), {}, ctx.reference_speed_mps);
    EXPECT_EQ(rhs.kinematics().formulation(), "angles");
    Vector x = sys->defaultState();
    x[*sys->stateIndex("r")] = 0.1;  // yawing
    const auto r = Simulator(rhs, options(1.0)).run(x);
    EXPECT_NEAR(r.at(0, r.column("V")), 73.84, 1e-9);
    EXPECT_GE(r.column("turns"), 0);
    EXPECT_NE(r.at(r.sampleCount() - 1, r.column("psi")), 0.0);
}
