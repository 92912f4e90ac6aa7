// The collocation basis, the mesh tools and the convergence of the collocation solution at
// the method's order: the period superconverges as h^(2 NCOL) (Gauss points; de Boor &
// Swartz 1973), node values as h^(NCOL+1).

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "CycleTestSupport.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/cycles/CollocationBasis.h"
#include "spinscape/core/cycles/CycleIterator.h"

namespace spinscape::core::cycles {
namespace {

TEST(CollocationBasis, GaussRuleAndLagrangeBasisAreExact) {
    for (int m = 1; m <= 7; ++m) {
        const CollocationBasis b(m);
        EXPECT_NEAR(b.gaussWeights().sum(), 1.0, 1e-14);
        // The m-point Gauss rule integrates s^k exactly for k <= 2m - 1.
        for (int k = 0; k <= 2 * m - 1; ++k) {
            double q = 0.0;
            for (int i = 0; i < m; ++i) q += b.gaussWeights()[i] * std::pow(b.gaussPoints()[i], k);
            EXPECT_NEAR(q, 1.0 / (k + 1), 1e-14) << "m " << m << " k " << k;
        }
        // Interpolation of s^m at the nodes i/m reproduces it and its derivative.
        Vector nodes(m + 1);
        for (int i = 0; i <= m; ++i) nodes[i] = std::pow(static_cast<double>(i) / m, m);
        for (int k = 0; k < m; ++k) {
            const double z = b.gaussPoints()[k];
            EXPECT_NEAR(b.values().row(k).dot(nodes), std::pow(z, m), 1e-12);
            EXPECT_NEAR(b.derivatives().row(k).dot(nodes), m * std::pow(z, m - 1), 1e-10);
        }
        EXPECT_NEAR(b.highestDerivative().dot(nodes), std::tgamma(m + 1.0),
                    1e-8 * std::tgamma(m + 1.0));
    }
    EXPECT_THROW(CollocationBasis(0), InputError);
    EXPECT_THROW(CollocationBasis(8), InputError);
}

TEST(PeriodicOrbitMesh, RemeshKeepsThePolynomialsAndAdaptationEquidistributes) {
    const CollocationBasis basis(3);
    PeriodicOrbit o;
    o.mesh = uniformMesh(40);
    o.nodes.resize(1, 121);
    const Vector t = o.nodeTimes();
    // A sharp pulse near t = 0.5: the adapted mesh must crowd there.
    for (Eigen::Index c = 0; c < t.size(); ++c)
        o.nodes(0, c) = std::exp(-200.0 * (t[c] - 0.5) * (t[c] - 0.5));
    const Vector mesh = adaptedMesh(o, basis, Vector::Ones(1), 40);
    ASSERT_EQ(mesh.size(), 41);
    for (int j = 0; j < 40; ++j) ASSERT_GT(mesh[j + 1], mesh[j]);
    const double near_pulse = mesh[21] - mesh[20];
    const double far_away = mesh[1] - mesh[0];
    EXPECT_LT(near_pulse, 0.5 * far_away);
    const PeriodicOrbit r = remesh(o, basis, mesh);
    for (double s : {0.1, 0.37, 0.5, 0.77}) {
        EXPECT_NEAR(r.at(basis, s)[0], std::exp(-200.0 * (s - 0.5) * (s - 0.5)), 2e-3);
    }
}

struct Errors {
    double period, radius;
};

// Hopf normal form at mu = 0.25, omega = 1, s = -1: the circle r = 0.5, T = 2 pi.
Errors hopfErrors(int ntst, int ncol) {
    auto sys = test::model("hopf");
    Vector p = sys->defaultParameters();
    p[sys->requireParameterIndex("mu")] = 0.25;
    p[sys->requireParameterIndex("omega")] = 1.0;
    p[sys->requireParameterIndex("s")] = -1.0;
    const CycleProblem problem = test::problemFor(sys, "mu", p, 0.0, 1.0);
    CycleOptions o;
    o.ntst = ntst;
    o.ncol = ncol;
    o.max_steps = 1;
    o.adapt_every = 0;
    CycleStart start;
    start.orbit.mesh = uniformMesh(ntst);
    start.orbit.nodes.resize(2, ntst * ncol + 1);
    const Vector t = start.orbit.nodeTimes();
    for (Eigen::Index c = 0; c < t.size(); ++c) {
        start.orbit.nodes.col(c) << 0.5 * std::cos(2 * std::numbers::pi * t[c]),
            0.5 * std::sin(2 * std::numbers::pi * t[c]);
    }
    start.orbit.period = 6.0;  // deliberately off
    start.orbit.parameter = 0.25;
    const CycleFamily f = continueCycles(problem, o, start);
    EXPECT_EQ(f.orbits.size(), 1u);
    const CycleOrbit& c = f.orbits.at(0);
    return {std::abs(c.period() - 2 * std::numbers::pi),
            (c.orbit.nodes.colwise().norm().array() - 0.5).abs().maxCoeff()};
}

TEST(CollocationConvergence, PeriodAndNodesConvergeAtTheCollocationOrder) {
    for (int m : {2, 3}) {
        Errors prev = hopfErrors(6, m);
        for (int ntst : {12, 24}) {
            const Errors e = hopfErrors(ntst, m);
            const double period_order = std::log2(prev.period / e.period);
            const double radius_order = std::log2(prev.radius / e.radius);
            std::cout << "ncol " << m << " ntst " << ntst << ": period error " << e.period
                      << " (order " << period_order << "), radius error " << e.radius << " (order "
                      << radius_order << ")\n";
            if (e.period > 1e-12) {
                EXPECT_GT(period_order, 2 * m - 0.3);
            }
            if (e.radius > 1e-12) {
                EXPECT_GT(radius_order, m + 1 - 0.3);
            }
            prev = e;
        }
    }
}

}  // namespace
}  // namespace spinscape::core::cycles
