// Limit cycles of the Rossler system (resources/models/normal_forms/rossler.json) started
// from a simulation: a stable cycle reproduced by RK4, the period doubling located and
// checked against an independent monodromy matrix (RK4 of the variational equations) and
// against simulations (Poincare maxima), and the doubled branch.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <iostream>
#include <vector>

#include "CycleTestSupport.h"
#include "spinscape/core/cycles/CycleIterator.h"

namespace spinscape::core::cycles {
namespace {

using test::model;
using test::problemFor;

// dx/dt = f, dPhi/dt = J(x) Phi: the monodromy matrix by simulation, independent of the
// collocation factors.
class VariationalRhs final : public OdeRhs {
  public:
    VariationalRhs(const DynamicalSystem& s, Vector p) : s_(s), p_(std::move(p)), j_(3, 3) {}
    Eigen::Index dimension() const override { return 12; }
    void operator()(double, ConstVectorRef z, VectorRef dz) const override {
        s_.evaluate(z.head(3), p_, dz.head(3));
        s_.jacobianState(z.head(3), p_, j_);
        Eigen::Map<Matrix>(dz.data() + 3, 3, 3) = j_ * Eigen::Map<const Matrix>(z.data() + 3, 3, 3);
    }

  private:
    const DynamicalSystem& s_;
    Vector p_;
    mutable Matrix j_;
};

Vector rosslerParameters(const DynamicalSystem& sys, double c) {
    Vector p = sys.defaultParameters();
    p[sys.requireParameterIndex("c")] = c;
    return p;
}

// Successive maxima of x after a transient (parabolic refinement between samples).
std::vector<double> xMaxima(const DynamicalSystem& sys, double c, double transient, double span) {
    const Vector p = rosslerParameters(sys, c);
    test::FixedParameterRhs rhs(sys, p);
    IntegratorOptions o;
    o.dt = 0.002;
    auto integrator = makeIntegrator(o);
    integrator->reset(rhs, 0.0, test::rk4(sys, p, Vector::Ones(3), transient, 0.005));
    std::vector<double> maxima;
    double x2 = NAN, x1 = NAN;
    while (integrator->t() < span) {
        integrator->step(span);
        const double x0 = integrator->state()[0];
        if (x1 > x2 && x1 >= x0) {
            const double curvature = x2 - 2.0 * x1 + x0;
            maxima.push_back(x1 - 0.125 * (x0 - x2) * (x0 - x2) / curvature);
        }
        x2 = x1;
        x1 = x0;
    }
    return maxima;
}

double spread(const std::vector<double>& v) {
    double lo = v.front(), hi = v.front();
    for (double x : v) lo = std::min(lo, x), hi = std::max(hi, x);
    return hi - lo;
}

CycleStart startAt(const CycleProblem& problem, const CycleOptions& options) {
    // A history on the attracting cycle: 300 time units of transient, 40 recorded.
    const auto& sys = *problem.system;
    Vector x = test::rk4(sys, problem.parameters, Vector::Ones(3), 300.0, 0.005);
    const int k = 4001;
    Vector times(k);
    Matrix states(3, k);
    for (int i = 0; i < k; ++i) {
        times[i] = 0.01 * i;
        states.col(i) = x;
        x = test::rk4(sys, problem.parameters, x, 0.01, 0.005);
    }
    return startFromHistory(problem, options, times, states);
}

CycleOptions rosslerOptions() {
    CycleOptions o;
    o.ntst = 60;
    o.ncol = 4;
    o.ds = 0.05;
    o.ds_max = 0.2;
    o.scaling = continuation::ScalingMode::Internal;
    return o;
}

TEST(RosslerCycles, StableCycleFromASimulationClosesUnderRK4) {
    auto sys = model("rossler");
    const CycleProblem problem = problemFor(sys, "c", rosslerParameters(*sys, 2.5), 2.0, 3.0);
    CycleOptions options = rosslerOptions();
    options.max_steps = 1;
    const CycleFamily f = continueCycles(problem, options, startAt(problem, options));
    ASSERT_EQ(f.orbits.size(), 1u) << toString(f.stop) << " " << f.stop_detail;
    const CycleOrbit& o = f.orbits[0];
    EXPECT_NEAR(o.parameter(), 2.5, 1e-14);
    EXPECT_EQ(o.stability.label, "S");
    EXPECT_LT(o.trivial_error, 1e-8);
    const Vector x0 = o.orbit.nodes.col(0);
    const double dt = o.period() / 20000.0;
    const Vector x1 = test::rk4(*sys, problem.parameters, x0, o.period(), dt);
    std::cout << "Rossler c = 2.5: T = " << o.period() << ", |x(T) - x(0)| = " << (x1 - x0).norm()
              << "\n";
    EXPECT_LT((x1 - x0).lpNorm<Eigen::Infinity>(), 1e-6);
    // Ten periods: the orbit attracts, so the error does not grow.
    const Vector x10 = test::rk4(*sys, problem.parameters, x0, 10.0 * o.period(), dt);
    EXPECT_LT((x10 - x0).lpNorm<Eigen::Infinity>(), 1e-6);
}

TEST(RosslerCycles, PeriodDoublingAgreesWithVariationalEquationsAndSimulation) {
    auto sys = model("rossler");
    const CycleProblem problem = problemFor(sys, "c", rosslerParameters(*sys, 2.5), 2.4, 3.0);
    const CycleOptions options = rosslerOptions();
    const CycleFamily f = continueCycles(problem, options, startAt(problem, options));
    const CycleSpecialPoint* pd = nullptr;
    for (const auto& sp : f.special_points)
        if (sp.type == CycleEventType::PD) pd = &sp;
    ASSERT_NE(pd, nullptr) << "no PD in c in [2.5, 3]; stop " << toString(f.stop);
    EXPECT_TRUE(pd->converged);
    for (const CycleOrbit& o : f.orbits) EXPECT_LT(o.trivial_error, 1e-7);
    const double c_pd = pd->orbit.parameter();
    // Independent monodromy: RK4 of the variational equations over one period.
    Vector z(12);
    z.head(3) = pd->orbit.orbit.nodes.col(0);
    Eigen::Map<Matrix>(z.data() + 3, 3, 3).setIdentity();
    VariationalRhs rhs(*sys, rosslerParameters(*sys, c_pd));
    IntegratorOptions io;
    io.dt = pd->orbit.period() / 20000.0;
    Vector zt;
    integrateTo(rhs, io, 0.0, z, pd->orbit.period(), zt);
    const Eigen::VectorXcd mu =
        Eigen::EigenSolver<Matrix>(Eigen::Map<const Matrix>(zt.data() + 3, 3, 3)).eigenvalues();
    double nearest = 1e9;
    for (Eigen::Index i = 0; i < 3; ++i) nearest = std::min(nearest, std::abs(mu[i] + 1.0));
    std::cout << "Rossler PD at c = " << c_pd << " (T = " << pd->orbit.period()
              << "); RK4 monodromy |mu + 1| = " << nearest << "\n";
    EXPECT_LT(nearest, 1e-5);
    // Simulations: one maximum of x below the PD, two distinct ones above.
    const double below = spread(xMaxima(*sys, c_pd - 0.02, 3000.0, 200.0));
    const double above = spread(xMaxima(*sys, c_pd + 0.02, 3000.0, 200.0));
    std::cout << "spread of the x maxima: " << below << " at c_PD - 0.02, " << above
              << " at c_PD + 0.02\n";
    EXPECT_LT(below, 1e-3);
    EXPECT_GT(above, 1e-2);

    // The doubled branch: continue to c = 3, compare its two x maxima with a simulation.
    CycleProblem doubled = problem;
    doubled.parameter_min = c_pd - 0.05;
    const CycleFamily g =
        continueCycles(doubled, options, startAtPeriodDoubling(doubled, options, pd->orbit));
    ASSERT_EQ(g.stop, CycleStopReason::BoundReached) << g.stop_detail;
    const CycleOrbit& end = g.orbits.back();
    EXPECT_NEAR(end.parameter(), 3.0, 1e-12);
    EXPECT_GT(end.parameter(), c_pd);
    EXPECT_EQ(end.stability.label, "S");
    const CollocationBasis basis(options.ncol);
    std::vector<double> computed;
    double x2 = NAN, x1 = NAN;
    const int samples = 40000;
    for (int i = 0; i <= samples + 1; ++i) {
        const double x0 = end.orbit.at(basis, static_cast<double>(i) / samples)[0];
        if (x1 > x2 && x1 >= x0) computed.push_back(x1);
        x2 = x1;
        x1 = x0;
    }
    ASSERT_EQ(computed.size(), 2u);
    const std::vector<double> simulated = xMaxima(*sys, 3.0, 1000.0, 200.0);
    for (double m : simulated) {
        EXPECT_LT(std::min(std::abs(m - computed[0]), std::abs(m - computed[1])), 1e-4) << m;
    }
}

}  // namespace
}  // namespace spinscape::core::cycles
