// Newton multi-start, deflation (Farrell et al. 2015), duplicate merging and symmetric images.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "AnalysisTestSystems.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/analysis/Discovery.h"
#include "spinscape/core/analysis/EquilibriumSet.h"
#include "spinscape/core/analysis/EquilibriumSolver.h"

namespace spinscape::core::analysis {
namespace {

using test::normalForm;

Vector params(std::initializer_list<double> v) {
    Vector p(static_cast<Eigen::Index>(v.size()));
    Eigen::Index i = 0;
    for (double x : v) p[i++] = x;
    return p;
}

std::vector<double> sortedRoots(const std::vector<Vector>& eq) {
    std::vector<double> r;
    for (const auto& x : eq) r.push_back(x[0]);
    std::sort(r.begin(), r.end());
    return r;
}

TEST(EquilibriumSolver, ConvergesQuadraticallyToCuspRoot) {
    auto cusp = normalForm("cusp");
    EquilibriumSolver solver(*cusp, displayScale(*cusp));
    const NewtonResult r = solver.solve(params({2.0}), params({-1.0, 0.0}));
    ASSERT_TRUE(r.converged);
    EXPECT_NEAR(r.state[0], 1.0, 1e-12);
    EXPECT_LT(r.iterations, 10);
    EXPECT_LT(r.residual_norm, 1e-10);
}

TEST(EquilibriumSolver, SingularStartIsNotConvergedNotThrown) {
    auto cusp = normalForm("cusp");
    EquilibriumSolver solver(*cusp, displayScale(*cusp));
    // f'(x) = -(3x^2 + a) = 0 at x = 0 for a = 0: the first Newton system is singular.
    const NewtonResult r = solver.solve(params({0.0}), params({0.0, 1.0}));
    EXPECT_FALSE(r.converged);
}

TEST(Deflation, FindsAllFiveButterflyRootsFromOneStart) {
    // x^5 - 3x^3 + x = x (x^4 - 3x^2 + 1): roots 0, +-sqrt((3 +- sqrt 5)/2).
    auto bf = normalForm("butterfly");
    const Vector p = params({-3.0, 0.0, 1.0, 0.0});
    DiscoveryOptions o;
    o.sampling = Sampling::Random;
    o.random_starts = 0;
    o.extra_starts = {params({0.1})};
    o.add_symmetric_images = false;  // deflation alone must find them
    o.deflation_start_limit = 1;
    o.max_deflations_per_start = 8;
    o.box_min = params({-5.0});
    o.box_max = params({5.0});
    const DiscoveryResult r = findEquilibria(*bf, p, o);
    ASSERT_EQ(r.equilibria.size(), 5u);
    const double big = std::sqrt((3.0 + std::sqrt(5.0)) / 2.0), small = std::sqrt((3.0 - std::sqrt(5.0)) / 2.0);
    const std::vector<double> expected{-big, -small, 0.0, small, big};
    const auto got = sortedRoots(r.equilibria);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(got[i], expected[i], 1e-10);
    EXPECT_EQ(r.newton_solves, 1);  // one plain solve; the other four roots came by deflation
}

TEST(Discovery, SymmetricImageAddedWhenSymmetryFixesParameters) {
    auto cusp = normalForm("cusp");
    DiscoveryOptions o;
    o.random_starts = 0;
    o.deflation = false;
    o.extra_starts = {params({1.3})};
    o.box_min = params({-3.0});
    o.box_max = params({3.0});
    // b = 0: the mirror (x, b) -> (-x, -b) fixes p, so -1 is an equilibrium too.
    const DiscoveryResult at_b0 = findEquilibria(*cusp, params({-1.0, 0.0}), o);
    EXPECT_EQ(at_b0.images_added, 1);
    EXPECT_EQ(sortedRoots(at_b0.equilibria), (std::vector<double>{-1.0, 1.0}));
    // b != 0: the mirror maps to another parameter point; no image is added.
    const DiscoveryResult at_b1 = findEquilibria(*cusp, params({-1.0, 0.1}), o);
    EXPECT_EQ(at_b1.images_added, 0);
    EXPECT_EQ(at_b1.equilibria.size(), 1u);
}

TEST(Discovery, DuplicatesMergedFromManyStarts) {
    auto cusp = normalForm("cusp");
    DiscoveryOptions o;
    o.sampling = Sampling::Grid;
    o.grid_points_per_state = 50;
    o.box_min = params({-3.0});
    o.box_max = params({3.0});
    const DiscoveryResult one = findEquilibria(*cusp, params({1.0, 0.5}), o);  // a > 0: one root
    EXPECT_EQ(one.equilibria.size(), 1u);
    EXPECT_GE(one.newton_solves, 50);
    const DiscoveryResult three = findEquilibria(*cusp, params({-3.0, 0.5}), o);
    EXPECT_EQ(three.equilibria.size(), 3u);
    for (const Vector& x : three.equilibria)
        EXPECT_NEAR(x[0] * x[0] * x[0] - 3.0 * x[0] + 0.5, 0.0, 1e-12);
}

TEST(Discovery, RejectsBadOptionsWithNamedMessage) {
    auto cusp = normalForm("cusp");
    DiscoveryOptions o;
    o.box_min = params({1.0});
    o.box_max = params({-1.0});
    try {
        findEquilibria(*cusp, params({-1.0, 0.0}), o);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'x'"), std::string::npos) << e.what();
    }
    EXPECT_THROW(findEquilibria(*cusp, params({-1.0}), DiscoveryOptions{}), InputError);
    EXPECT_THROW(EquilibriumSolver(*cusp, params({0.0})), InputError);
}

TEST(Discovery, EquilibriumFromPlainStateCorrects) {
    auto cusp = normalForm("cusp");
    const NewtonResult r = equilibriumFrom(*cusp, params({-0.9}), params({-1.0, 0.0}));
    ASSERT_TRUE(r.converged);
    EXPECT_NEAR(r.state[0], -1.0, 1e-12);
    EXPECT_THROW(equilibriumFrom(*cusp, params({0.0, 1.0}), params({-1.0, 0.0})), InputError);
}

}  // namespace
}  // namespace spinscape::core::analysis
