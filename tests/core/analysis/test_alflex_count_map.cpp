// The ALFLEX catastrophe map's corners (issue 12): at delta_a near -/+20 deg and delta_e = -7
// deg the map showed "0 equilibria". The continuation branch at delta_e = -7 deg passes there:
// a stable steady spin with alpha ~ 78 deg and |r| > 200 deg/s, outside discovery's default
// box of -/+200 deg/s, so discovery converged to it and then threw it away. The independent
// solve here is plain Newton from a point of that branch; the count grid must count the root
// it finds at every node.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "spinscape/core/analysis/CatastropheMap.h"
#include "spinscape/core/analysis/EquilibriumSolver.h"
#include "spinscape/core/models/ModelRegistry.h"

namespace spinscape::core::analysis {
namespace {

constexpr double kDeg = kPi / 180.0;

struct Corner {
    std::shared_ptr<const DynamicalSystem> sys = std::shared_ptr<const DynamicalSystem>(loadModel("alflex"));
    Eigen::Index da = sys->requireParameterIndex("delta_a"), de = sys->requireParameterIndex("delta_e");
    Vector p = sys->defaultParameters();
    /// The spin of the delta_e = -7 deg branch at delta_a = -18.65 deg (display: beta, alpha,
    /// p, q, r = -16.0, 78.5, 36.3, 63.8, 207.8), rounded so Newton has work to do.
    Vector spin() const {
        Vector x(5);
        const double d[5] = {-16, 78, 36, 64, 208};
        for (Eigen::Index i = 0; i < 5; ++i) x[i] = sys->states()[static_cast<std::size_t>(i)].fromDisplay(d[i]);
        return x;
    }
    Vector at(double delta_a_deg, double delta_e_deg) const {
        Vector q = p;
        q[da] = delta_a_deg * kDeg;
        q[de] = delta_e_deg * kDeg;
        return q;
    }
};

/// The CLI's count grid settings (map --counts: 16 random starts, deflation from 4).
CountGridOptions cornerGrid(const Corner& c) {
    CountGridOptions o;
    o.parameter1 = c.da;
    o.parameter2 = c.de;
    o.parameter1_min = -20 * kDeg;
    o.parameter1_max = -16 * kDeg;
    o.parameter2_min = -7 * kDeg;
    o.parameter2_max = -6 * kDeg;
    o.steps1 = 4;
    o.steps2 = 2;
    o.parameters = c.p;
    o.discovery.random_starts = 16;
    o.discovery.deflation_start_limit = 4;
    return o;
}

TEST(AlflexCountMap, TheSpinOutsideTheDefaultBoxIsARootThereAndDiscoveryDroppedIt) {
    const Corner c;
    const Vector q = c.at(-18.67, -7);
    const NewtonResult spin = equilibriumFrom(*c.sys, c.spin(), q);
    ASSERT_TRUE(spin.converged);
    const double r_deg = c.sys->states()[4].toDisplay(spin.state[4]);
    EXPECT_GT(r_deg, 200.0);  // outside the default box: the cause of the 0 count
    // Offered as a start, the root is reached but lies outside the box: without
    // accept_outside_box it is dropped, with it kept.
    DiscoveryOptions d;
    d.random_starts = 0;
    d.deflation = false;
    d.extra_starts = {c.spin()};
    EXPECT_TRUE(findEquilibria(*c.sys, q, d).equilibria.empty());
    d.accept_outside_box = true;
    ASSERT_EQ(findEquilibria(*c.sys, q, d).equilibria.size(), 1u);
}

TEST(AlflexCountMap, NoZeroCountWhereAnIndependentSolveFindsAnEquilibrium) {
    const Corner c;
    const CountGridOptions o = cornerGrid(c);
    const CountGrid g = countEquilibriaGrid(*c.sys, o);
    Matrix J(5, 5);
    int checked = 0;
    for (int j = 0; j < o.steps2; ++j)
        for (int i = 0; i < o.steps1; ++i) {
            Vector q = o.parameters;
            q[o.parameter1] = g.parameter1_values[static_cast<std::size_t>(i)];
            q[o.parameter2] = g.parameter2_values[static_cast<std::size_t>(j)];
            const NewtonResult spin = equilibriumFrom(*c.sys, c.spin(), q);
            if (!spin.converged) continue;
            ++checked;
            c.sys->jacobianState(spin.state, q, J);
            const bool stable = (Eigen::EigenSolver<Matrix>(J, false).eigenvalues().real().array() < 0.0).all();
            const std::string where = "delta_a = " + std::to_string(q[c.da] / kDeg) +
                                      " deg, delta_e = " + std::to_string(q[c.de] / kDeg) + " deg";
            EXPECT_GE(g.counts(j, i), 1) << where;
            if (stable) {
                EXPECT_GE(g.stable_counts(j, i), 1) << where;
            }
        }
    EXPECT_EQ(checked, o.steps1 * o.steps2);
    // The old behaviour, for contrast: the box-limited count misses it somewhere here.
    CountGridOptions boxed = o;
    boxed.count_outside_box = false;
    const CountGrid old = countEquilibriaGrid(*c.sys, boxed);
    EXPECT_LT(old.counts.minCoeff(), g.counts.minCoeff());
}

}  // namespace
}  // namespace spinscape::core::analysis

namespace spinscape::core::analysis {
namespace {

/// The example session's map grid (resources/sessions/example.json: delta_a = -20:20 on 31
/// columns, delta_e = -7:13 on 21 rows) with the CLI's discovery settings (map --counts).
CountGridOptions exampleGrid(const Corner& c) {
    CountGridOptions o = cornerGrid(c);
    o.parameter1_min = -20 * kDeg;
    o.parameter1_max = 20 * kDeg;
    o.parameter2_min = -7 * kDeg;
    o.parameter2_max = 13 * kDeg;
    o.steps1 = 31;
    o.steps2 = 21;
    return o;
}

TEST(AlflexCountMap, CountsAreSymmetricUnderTheLateralMirror) {
    // The lateral mirror (beta, p, r, delta_a -> -beta, -p, -r, -delta_a) maps every
    // equilibrium at (delta_a, delta_e) onto one at (-delta_a, delta_e) with the same
    // eigenvalues, so the count and the stable count of mirror nodes must agree at every
    // node. Before the mirror pass a few right-edge nodes counted 2 where their mirror
    // nodes counted 3 (a far root the random starts missed). Rows are independent chunks
    // (countEquilibriaRow), so every row here is computed exactly as by the CLI.
    const Corner c;
    ASSERT_FALSE(c.sys->symmetries().empty());
    const CountGridOptions o = exampleGrid(c);
    CountGrid g = emptyCountGrid(o);
    int checked = 0, multiple = 0;
    for (int j = 0; j < o.steps2; ++j) {
        countEquilibriaRow(*c.sys, o, j, g);
        for (int i = 0; i < o.steps1; ++i) {
            const int m = o.steps1 - 1 - i;  // delta_a -> -delta_a
            const std::string where = "delta_a = " + std::to_string(g.parameter1_values[static_cast<std::size_t>(i)] / kDeg) +
                                      " deg, delta_e = " + std::to_string(g.parameter2_values[static_cast<std::size_t>(j)] / kDeg) + " deg";
            EXPECT_EQ(g.counts(j, i), g.counts(j, m)) << where;
            EXPECT_EQ(g.stable_counts(j, i), g.stable_counts(j, m)) << where;
            ++checked;
            multiple += g.counts(j, i) > 1;
        }
    }
    EXPECT_EQ(checked, 31 * 21);
    EXPECT_GT(multiple, 0);  // the folds' multiple equilibria are in these rows
}

}  // namespace
}  // namespace spinscape::core::analysis
