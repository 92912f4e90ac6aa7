// Simulator: sampling, schedules, feedback, actuators, events, and the dynamics cross-checks
// (stable equilibrium attracts; unstable one is left along its unstable eigenvector; a slow
// ramp past a hand-located fold jumps to the other branch).
#include <gtest/gtest.h>

#include <cmath>

#include "TestSystems.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/simulation/Simulator.h"

using namespace spinscape::core;
using namespace spinscape::core::test;

namespace {
SimulationOptions rk4Options(double duration, double dt = 0.01) {
    SimulationOptions o;
    o.duration = duration;
    o.integrator.dt = dt;
    return o;
}
SignalTerm step(double start, double amplitude) {
    SignalTerm s;
    s.kind = SignalTerm::Kind::Step;
    s.start = start;
    s.amplitude = amplitude;
    return s;
}
}  // namespace

TEST(Simulator, SamplesAtTheOutputIntervalIndependentOfTheStep) {
    HarmonicOscillator osc;
    ControlledSystem rhs(osc, osc.defaultParameters(), {});
    SimulationOptions o;
    o.duration = 10.0;
    o.integrator.kind = IntegratorKind::DormandPrince54;
    o.integrator.rtol = o.integrator.atol = 1e-9;
    o.output_interval = 0.05;
    auto result = Simulator(rhs, o).run(osc.defaultState());
    ASSERT_EQ(result.end_reason, EndReason::TimeLimit);
    ASSERT_EQ(result.sampleCount(), 201u);
    EXPECT_LT(result.steps, 200);  // the adaptive step is longer than the sampling interval
    const int cx = result.column("x");
    for (size_t i = 0; i < result.sampleCount(); ++i) {
        EXPECT_NEAR(result.times[i], 0.05 * static_cast<double>(i), 1e-12);
        EXPECT_NEAR(result.at(i, cx), std::cos(result.times[i]), 1e-8);  // dense output
    }
}

TEST(Simulator, ThresholdEventIsLocatedByBisection) {
    HarmonicOscillator osc;
    ControlledSystem rhs(osc, osc.defaultParameters(), {});
    auto o = rk4Options(5.0, 0.05);
    o.events.thresholds.push_back({"x_low", "x", false, false, 0.5, true});
    auto result = Simulator(rhs, o).run(osc.defaultState());
    ASSERT_EQ(result.end_reason, EndReason::Event);
    ASSERT_EQ(result.events.size(), 1u);
    // x = cos t falls through 0.5 at pi/3; RK4 at dt = 0.05 plus Hermite output is ~1e-7.
    EXPECT_NEAR(result.events[0].time, std::acos(0.5), 1e-6);
    EXPECT_NEAR(result.t_end, std::acos(0.5), 1e-6);
    EXPECT_NEAR(result.times.back(), result.t_end, 1e-12);
    EXPECT_NEAR(result.events[0].row[result.column("x")], 0.5, 1e-6);
}

TEST(Simulator, StepRampAndRateLimitedActuator) {
    PureIntegrator sys;
    ControlSchedule schedule;
    ControlChannel c;
    c.parameter = "u";
    c.command.terms = {step(1.0, 2.0)};
    c.rate_limit = 4.0;     // per second
    c.time_constant = 0.01;
    schedule.channels.push_back(c);
    ControlledSystem rhs(sys, sys.defaultParameters(), schedule);
    ASSERT_EQ(rhs.actuatorCount(), 1);
    auto result = Simulator(rhs, rk4Options(3.0, 0.001)).run(sys.defaultState());
    const int cu = result.column("u"), ccmd = result.column("u_cmd");
    ASSERT_GE(cu, 0);
    ASSERT_GE(ccmd, 0);
    // At 1.25 s the actuator has slewed for 0.25 s at 4/s: u = 1.0 (commanded 2.0).
    const size_t i = 1250;
    EXPECT_NEAR(result.times[i], 1.25, 1e-12);
    EXPECT_NEAR(result.at(i, ccmd), 2.0, 1e-12);
    EXPECT_NEAR(result.at(i, cu), 1.0, 1e-6);
    EXPECT_NEAR(result.at(result.sampleCount() - 1, cu), 2.0, 1e-9);
}

TEST(Simulator, FeedbackWithScheduledReference) {
    // x' = u with u = -k (x - x_ref(t)), x_ref a step to 3 at t = 0: x -> 3 exponentially.
    PureIntegrator sys;
    ControlSchedule schedule;
    ControlChannel c;
    c.parameter = "u";
    FeedbackTerm term;
    term.of = "x";
    term.gain = -2.0;
    term.reference.terms = {step(0.0, 3.0)};
    c.feedback.push_back(term);
    schedule.channels.push_back(c);
    ControlledSystem rhs(sys, sys.defaultParameters(), schedule);
    auto result = Simulator(rhs, rk4Options(2.0)).run(sys.defaultState());
    const double exact = 3.0 - 2.0 * std::exp(-2.0 * 2.0);
    EXPECT_NEAR(result.x_end[0], exact, 1e-9);
}

TEST(Simulator, PositionLimitClampsTheCommand) {
    PureIntegrator sys;
    ControlSchedule schedule;
    ControlChannel c;
    c.parameter = "u";
    c.command.terms = {step(0.0, 5.0)};
    c.max = 1.5;
    schedule.channels.push_back(c);
    ControlledSystem rhs(sys, sys.defaultParameters(), schedule);
    auto result = Simulator(rhs, rk4Options(1.0)).run(sys.defaultState());
    EXPECT_NEAR(result.x_end[0], 1.0 + 1.5, 1e-12);
}

TEST(Simulator, LeavingTheTableIsReportedWhereItHappens) {
    PureIntegrator sys;
    Vector p = sys.defaultParameters();
    p[0] = 0.5;  // x = 1 + 0.5 t leaves at x = 2, t = 2
    ControlledSystem rhs(sys, p, {});
    auto o = rk4Options(4.0, 0.1);
    o.events.stop_on_outside_table = true;
    auto result = Simulator(rhs, o).run(sys.defaultState());
    ASSERT_EQ(result.end_reason, EndReason::Event);
    ASSERT_EQ(result.events.size(), 1u);
    EXPECT_EQ(result.events[0].type, "outside_table");
    EXPECT_EQ(result.events[0].detail, "x above its table");
    EXPECT_NEAR(result.events[0].time, 2.0, 1e-8);
}

TEST(Simulator, NonFiniteStateStopsWithAMessage) {
    BlowUp sys;
    ControlledSystem rhs(sys, sys.defaultParameters(), {});
    auto result = Simulator(rhs, rk4Options(2.0)).run(sys.defaultState());
    EXPECT_EQ(result.end_reason, EndReason::NonFinite);
    EXPECT_NE(result.end_message.find("NaN/inf in step"), std::string::npos);
    EXPECT_TRUE(result.x_end.allFinite());
}

TEST(Simulator, UnknownChannelOrFeedbackQuantityIsAnInputError) {
    PureIntegrator sys;
    ControlSchedule schedule;
    schedule.channels.push_back({"delta_q"});
    EXPECT_THROW(ControlledSystem(sys, sys.defaultParameters(), schedule), InputError);
    schedule.channels[0].parameter = "u";
    FeedbackTerm term;
    term.of = "nope";
    schedule.channels[0].feedback.push_back(term);
    EXPECT_THROW(ControlledSystem(sys, sys.defaultParameters(), schedule), InputError);
}

TEST(CrossCheck, StableEquilibriumAttracts) {
    Bistable sys;
    ControlledSystem rhs(sys, sys.defaultParameters(), {});
    Vector x0(2);
    x0 << 0.4, 0.7;
    auto result = Simulator(rhs, rk4Options(20.0)).run(x0);
    EXPECT_NEAR(result.x_end[0], 1.0, 1e-7);
    EXPECT_NEAR(result.x_end[1], 0.0, 1e-7);
}

TEST(CrossCheck, UnstableEquilibriumIsLeftAlongItsUnstableEigenvector) {
    // Saddle at the origin: eigenvalues +1 (eigenvector (1, 0)) and -1 (eigenvector (0, 1)).
    Bistable sys;
    ControlledSystem rhs(sys, sys.defaultParameters(), {});
    Vector x0(2);
    x0 << 1e-6, 1e-6;
    auto o = rk4Options(30.0);
    o.events.thresholds.push_back({"left", "x", true, true, 0.05, true});
    auto result = Simulator(rhs, o).run(x0);
    ASSERT_EQ(result.end_reason, EndReason::Event);
    const auto& row = result.events[0].row;
    EXPECT_NEAR(row[0], 0.05, 1e-9);
    EXPECT_LT(std::abs(row[1]) / std::abs(row[0]), 1e-6);  // direction (1, 0)
    EXPECT_NEAR(result.events[0].time, std::log(0.05 / 1e-6), 0.01);  // e^t growth
}

TEST(CrossCheck, SlowRampPastAFoldJumpsToTheOtherBranch) {
    // x' = mu + x - x^3 from the lower branch x = -1 at mu = 0; the lower branch ends at the
    // fold mu* = 2 / (3 sqrt 3), x* = -1/sqrt 3 (f = 0, f_x = 0 by hand).
    FoldCubic sys;
    ControlSchedule schedule;
    ControlChannel c;
    c.parameter = "mu";
    SignalTerm ramp;
    ramp.kind = SignalTerm::Kind::Ramp;
    ramp.rate = 0.005;
    ramp.end = 200.0;
    c.command.terms = {ramp};
    schedule.channels.push_back(c);
    ControlledSystem rhs(sys, sys.defaultParameters(), schedule);
    auto o = rk4Options(200.0, 0.02);
    o.events.thresholds.push_back({"jump", "x", false, true, 0.0, false});
    auto result = Simulator(rhs, o).run(sys.defaultState());
    ASSERT_EQ(result.events.size(), 1u);
    const double mu_fold = 2.0 / (3.0 * std::sqrt(3.0));
    const double mu_jump = result.events[0].row[result.column("mu")];
    // Slow passage through a fold: near it xi' = dmu + b xi^2 (b = f_xx / 2 = sqrt 3) with
    // dmu = eps t; rescaled to eta' = tau + eta^2 (Riccati-Airy), which escapes at
    // tau = 2.338, so the jump lags the fold by dmu = 2.338 eps^(2/3) b^(-1/3) (+ the time to
    // reach x = 0, which is short).
    const double lag = 2.338 * std::pow(0.005, 2.0 / 3.0) * std::pow(std::sqrt(3.0), -1.0 / 3.0);
    EXPECT_GT(mu_jump - mu_fold, 0.7 * lag);
    EXPECT_LT(mu_jump - mu_fold, 1.3 * lag);
    // At mu = 1 the only equilibrium is the real root of x^3 - x - 1 = 0 (upper branch).
    EXPECT_NEAR(result.x_end[0], 1.324717957244746, 2e-3);
}

TEST(Simulator, SpinDistanceIsTheScaledDistanceToTheSpinState) {
    // BACTM E.13: DSPIN = sqrt(sum ((x_i - s_i) / scale_i)^2); here x = 1 + 0.5 t, s = 3, scale 0.5.
    PureIntegrator sys;
    Vector p = sys.defaultParameters();
    p[0] = 0.5;
    ControlledSystem rhs(sys, p, {});
    SimulationOptions o;
    o.duration = 4.0;
    o.output_interval = 1.0;
    o.events.outside_table = false;
    o.spin = SpinReference{{{"x", 3.0, 0.5}}};
    const auto r = Simulator(rhs, o).run(sys.defaultState());
    const int c = r.column("dspin");
    ASSERT_GE(c, 0);
    for (size_t i = 0; i < r.sampleCount(); ++i)
        EXPECT_NEAR(r.at(i, c), std::abs(1.0 + 0.5 * r.times[i] - 3.0) / 0.5, 1e-12);
}

namespace {
/// An "angles" flight system (alpha, beta, p, q, r states, V a parameter) whose sideslip
/// grows or decays exponentially: beta' = k beta; the rest is frozen.
class SideslipModel : public DynamicalSystem {
public:
    SideslipModel() {
        auto angle = [](const char* n, double v) { return Variable{n, "rad", "deg", kDegPerRad, v}; };
        auto rate = [](const char* n) { return Variable{n, "rad/s", "deg/s", kDegPerRad}; };
        states_ = {angle("alpha", 0.1), angle("beta", 0.01), rate("p"), rate("q"), rate("r")};
        parameters_ = {Variable{"k", "1/s", "1/s", 1.0}, Variable{"V", "m/s", "m/s", 1.0, 100.0}};
    }
    std::string name() const override { return "sideslip"; }
    void evaluate(ConstVectorRef x, ConstVectorRef p, VectorRef f) const override {
        f.setZero();
        f[1] = p[0] * x[1];
    }
};
}  // namespace

TEST(Departure, WarleyBetaDerivativeCriterionFiresOnDivergenceOnly) {
    SideslipModel sys;
    for (double k : {0.2, -0.2}) {
        Vector p = sys.defaultParameters();
        p[0] = k;
        ControlledSystem rhs(sys, p, {});
        SimulationOptions o;
        o.duration = 8.0;
        o.events.beta_derivatives.enabled = true;  // Warley: after 5 s, 0.1 s, 3 samples
        const auto r = Simulator(rhs, o).run(sys.defaultState());
        if (k > 0) {
            // betadot and betaddot both positive: samples 5.0, 5.1, 5.2 -> event at 5.2 s.
            ASSERT_EQ(r.events.size(), 1u);
            EXPECT_EQ(r.events[0].name, "beta_derivatives");
            EXPECT_NEAR(r.events[0].time, 5.2, 1e-9);
        } else {
            EXPECT_TRUE(r.events.empty());  // decaying: betadot < 0 < betaddot
        }
    }
}
