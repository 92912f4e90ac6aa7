// Integrator accuracy: convergence order, tolerance, dense output, conservation, failure.
#include <gtest/gtest.h>

#include <cmath>

#include "TestSystems.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/simulation/Integrator.h"

using namespace spinscape::core;
using namespace spinscape::core::test;

namespace {

double oscillatorError(const IntegratorOptions& options, double T, long* evals = nullptr) {
    HarmonicOscillator osc;
    FixedRhs rhs(osc, osc.defaultParameters());
    Vector z1;
    EXPECT_EQ(integrateTo(rhs, options, 0.0, osc.defaultState(), T, z1, evals), StepStatus::Ok);
    Vector exact(2);
    exact << std::cos(T), -std::sin(T);
    return (z1 - exact).norm();
}

IntegratorOptions fixedDp(double h) {
    // Huge tolerances accept every step, so max_step fixes h: measures the 5th-order formula.
    IntegratorOptions o;
    o.kind = IntegratorKind::DormandPrince54;
    o.rtol = o.atol = 1e6;
    o.initial_step = o.max_step = h;
    return o;
}

}  // namespace

TEST(RungeKutta4, ShowsFourthOrderOnHarmonicOscillator) {
    IntegratorOptions o;
    double previous = 0.0;
    for (double dt : {0.1, 0.05, 0.025, 0.0125}) {
        o.dt = dt;
        const double err = oscillatorError(o, 10.0);
        if (previous > 0.0) {
            const double order = std::log2(previous / err);
            EXPECT_NEAR(order, 4.0, 0.1) << "dt = " << dt;
        }
        previous = err;
    }
}

TEST(RungeKutta4, LandsExactlyOnTheEndTime) {
    HarmonicOscillator osc;
    FixedRhs rhs(osc, osc.defaultParameters());
    IntegratorOptions o;
    o.dt = 0.3;
    auto integrator = makeIntegrator(o);
    integrator->reset(rhs, 0.0, osc.defaultState());
    while (integrator->t() < 1.0) ASSERT_EQ(integrator->step(1.0), StepStatus::Ok);
    EXPECT_DOUBLE_EQ(integrator->t(), 1.0);
    EXPECT_EQ(integrator->acceptedSteps(), 4);  // 0.3, 0.6, 0.9, 1.0
    EXPECT_EQ(integrator->evaluations(), 1 + 4 * 4);  // k1 reused: 4 evaluations per step
}

TEST(DormandPrince54, ShowsFifthOrderAtFixedStep) {
    double previous = 0.0;
    for (double h : {0.2, 0.1, 0.05}) {
        const double err = oscillatorError(fixedDp(h), 10.0);
        if (previous > 0.0) {
            EXPECT_NEAR(std::log2(previous / err), 5.0, 0.25) << "h = " << h;
        }
        previous = err;
    }
}

TEST(DormandPrince54, DenseOutputIsFourthOrderOrBetter) {
    HarmonicOscillator osc;
    FixedRhs rhs(osc, osc.defaultParameters());
    double previous = 0.0;
    for (double h : {0.2, 0.1, 0.05}) {
        auto integrator = makeIntegrator(fixedDp(h));
        integrator->reset(rhs, 0.0, osc.defaultState());
        double worst = 0.0;
        Vector z(2);
        while (integrator->t() < 5.0) {
            ASSERT_EQ(integrator->step(5.0), StepStatus::Ok);
            const double t = integrator->tPrevious() + 0.37 * integrator->lastStep();
            integrator->interpolate(t, z);
            worst = std::max(worst, std::hypot(z[0] - std::cos(t), z[1] + std::sin(t)));
        }
        if (previous > 0.0) {
            EXPECT_GT(std::log2(previous / worst), 3.8) << "h = " << h;
        }
        previous = worst;
    }
}

TEST(DormandPrince54, MeetsItsToleranceAndErrorFallsWithIt) {
    IntegratorOptions o;
    o.kind = IntegratorKind::DormandPrince54;
    double previous = 1.0;
    long previous_evals = 0;
    for (double tol : {1e-4, 1e-6, 1e-8, 1e-10}) {
        o.rtol = tol;
        o.atol = tol;
        long evals = 0;
        const double err = oscillatorError(o, 10.0, &evals);
        // Global error over ~1.6 periods stays within a small multiple of the local tolerance.
        EXPECT_LT(err, 10.0 * tol) << "tol = " << tol;
        EXPECT_LT(err, previous);
        EXPECT_GT(evals, previous_evals);
        previous = err;
        previous_evals = evals;
    }
}

TEST(Conservation, TorqueFreeRigidBodyKeepsMomentumAndEnergy) {
    TorqueFreeBody body(1.0, 2.0, 3.0);  // intermediate-axis spin: tumbling, a hard case
    FixedRhs rhs(body, body.defaultParameters());
    const Vector w0 = body.defaultState();
    const double H0 = body.momentum(w0), E0 = body.energy(w0);
    IntegratorOptions rk4;
    rk4.dt = 0.01;
    IntegratorOptions dp;
    dp.kind = IntegratorKind::DormandPrince54;
    dp.rtol = dp.atol = 1e-11;
    for (const auto& [options, tolerance] : {std::pair{rk4, 1e-8}, std::pair{dp, 1e-9}}) {
        Vector w1;
        ASSERT_EQ(integrateTo(rhs, options, 0.0, w0, 100.0, w1), StepStatus::Ok);
        EXPECT_LT(std::abs(body.momentum(w1) / H0 - 1.0), tolerance) << toString(options.kind);
        EXPECT_LT(std::abs(body.energy(w1) / E0 - 1.0), tolerance) << toString(options.kind);
        EXPECT_GT((w1 - w0).norm(), 0.1);  // it really moved
    }
}

TEST(Integrators, BlowUpIsAStatusNotACrash) {
    BlowUp system;
    FixedRhs rhs(system, system.defaultParameters());
    for (IntegratorKind kind : {IntegratorKind::RungeKutta4, IntegratorKind::DormandPrince54}) {
        IntegratorOptions o;
        o.kind = kind;
        auto integrator = makeIntegrator(o);
        integrator->reset(rhs, 0.0, system.defaultState());
        StepStatus status = StepStatus::Ok;
        while (status == StepStatus::Ok && integrator->t() < 2.0) status = integrator->step(2.0);
        EXPECT_NE(status, StepStatus::Ok) << toString(kind);
        EXPECT_LT(integrator->t(), 1.05) << toString(kind);  // exact blow-up at t = 1
        EXPECT_TRUE(integrator->state().allFinite());
    }
}

TEST(Integrators, RejectsBadOptions) {
    IntegratorOptions o;
    o.dt = 0.0;
    EXPECT_THROW(o.validate("test"), InputError);
    o.kind = IntegratorKind::DormandPrince54;
    o.rtol = std::nan("");
    EXPECT_THROW(o.validate("test"), InputError);
    EXPECT_THROW(parseIntegratorKind("euler", "--integrator"), InputError);
}
