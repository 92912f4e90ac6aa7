// Catastrophe-map counts by direct solves, against theory derived independently: the cusp's
// discriminant 4a^3 + 27b^2 (BACTM fig. 5.6) and the butterfly's real-root counts from a
// polynomial root finder (companion matrix), not from the code under test.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "AnalysisTestSystems.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/analysis/CatastropheMap.h"

namespace spinscape::core::analysis {
namespace {

using test::countRealRoots;
using test::normalForm;

DiscoveryOptions oneDimensionalDiscovery(double half_width) {
    DiscoveryOptions d;
    d.sampling = Sampling::Grid;
    d.grid_points_per_state = 9;
    d.box_min = Vector::Constant(1, -half_width);
    d.box_max = Vector::Constant(1, half_width);
    return d;
}

/// The cusp's count grid over a in [-2, 1.1] (no node on the cusp point (0, 0), where the
/// triple root makes Newton linear and the count ambiguous), b in [-1, 1].
CountGridOptions cuspGrid(const DynamicalSystem& cusp, int steps1, int steps2) {
    CountGridOptions o;
    o.parameter1 = cusp.requireParameterIndex("a");
    o.parameter2 = cusp.requireParameterIndex("b");
    o.parameter1_min = -2.0;
    o.parameter1_max = 1.1;
    o.parameter2_min = -1.0;
    o.parameter2_max = 1.0;
    o.steps1 = steps1;
    o.steps2 = steps2;
    o.parameters = cusp.defaultParameters();
    o.discovery = oneDimensionalDiscovery(4.0);
    return o;
}

TEST(CatastropheMap, CuspCountsAreOneAndThreeAcrossTheDiscriminant) {
    auto cusp = normalForm("cusp");
    const CountGridOptions o = cuspGrid(*cusp, 41, 41);
    const CountGrid g = countEquilibriaGrid(*cusp, o);
    int checked = 0;
    for (int j = 0; j < 41; ++j) {
        for (int i = 0; i < 41; ++i) {
            const double a = g.parameter1_values[i], b = g.parameter2_values[j];
            const double disc = 4 * a * a * a + 27 * b * b;
            if (std::abs(disc) < 1e-3) continue;  // on the fold curve: a double root
            ++checked;
            EXPECT_EQ(g.counts(j, i), disc < 0 ? 3 : 1) << "a=" << a << " b=" << b;
            // Inside the cusp two are stable (x' = -(...)), one unstable; outside the one is stable.
            EXPECT_EQ(g.stable_counts(j, i), disc < 0 ? 2 : 1) << "a=" << a << " b=" << b;
        }
    }
    EXPECT_GT(checked, 1600);
    // Regions: the wedge inside the cusp (3) and the connected outside (1).
    const auto regions = labelRegions(g);
    std::map<int, int> regions_per_count;
    for (const auto& r : regions) ++regions_per_count[r.count];
    EXPECT_EQ(regions_per_count[3], 1);
    EXPECT_EQ(regions_per_count[1], 1);
    for (const auto& r : regions)
        if (r.count == 3) {
            EXPECT_LT(r.parameter1_centroid, 0.0);
            EXPECT_NEAR(r.parameter2_centroid, 0.0, 1e-12);  // the wedge is symmetric in b
        }
}

TEST(CatastropheMap, ButterflyCountsMatchRealRootsOfTheQuintic) {
    auto bf = normalForm("butterfly");
    CountGridOptions o;
    o.parameter1 = bf->requireParameterIndex("c");
    o.parameter2 = bf->requireParameterIndex("d");
    o.parameter1_min = -2.0;
    o.parameter1_max = 4.0;
    o.parameter2_min = -7.0;  // |d| > ~5.6 leaves one root for c near 0
    o.parameter2_max = 7.0;
    o.steps1 = 41;
    o.steps2 = 41;
    o.parameters = bf->defaultParameters();
    o.parameters[bf->requireParameterIndex("a")] = -4.0;  // a < 0, b = 0: the butterfly pocket
    o.parameters[bf->requireParameterIndex("b")] = 0.0;
    o.discovery = oneDimensionalDiscovery(4.0);
    const CountGrid g = countEquilibriaGrid(*bf, o);
    std::set<int> seen;
    int checked = 0;
    for (int j = 0; j < o.steps2; ++j) {
        for (int i = 0; i < o.steps1; ++i) {
            const double c = g.parameter1_values[i], d = g.parameter2_values[j];
            Eigen::VectorXd poly(6);
            poly << d, c, 0.0, -4.0, 0.0, 1.0;  // x^5 + a x^3 + b x^2 + c x + d, ascending
            const auto rc = countRealRoots(poly);
            if (!rc.clear) continue;
            ++checked;
            seen.insert(rc.real);
            EXPECT_EQ(g.counts(j, i), rc.real) << "c=" << c << " d=" << d;
        }
    }
    EXPECT_GT(checked, 1500);
    EXPECT_EQ(seen, (std::set<int>{1, 3, 5}));  // all three region kinds are on the grid
}

TEST(CatastropheMap, FoldCrossingsExplainCountChanges) {
    // The cusp's fold curve from its parametrisation a = -3 s^2, b = 2 s^3 (the file's notes,
    // derived from f = 0 = f_x): every change of count between grid neighbours crosses it.
    auto cusp = normalForm("cusp");
    CountGridOptions o;
    o.parameter1 = 0;
    o.parameter2 = 1;
    o.parameter1_min = -2.0;
    o.parameter1_max = 1.1;
    o.parameter2_min = -1.0;
    o.parameter2_max = 1.0;
    o.steps1 = 21;
    o.steps2 = 21;
    o.parameters = cusp->defaultParameters();
    o.discovery = oneDimensionalDiscovery(4.0);
    CatastropheMap map;
    map.grid = countEquilibriaGrid(*cusp, o);
    SurfaceCurve fold;
    for (int k = -200; k <= 200; ++k) {
        const double s = k / 200.0 * 0.9;
        fold.points.push_back({Vector::Constant(1, s), -3 * s * s, 2 * s * s * s});
    }
    map.curves.push_back(fold);
    crossCheckCurves(map);
    EXPECT_GT(map.count_changes, 10);
    EXPECT_EQ(map.count_changes_on_folds, map.count_changes);
    // Without the curve none is explained: the check can fail.
    map.curves.clear();
    crossCheckCurves(map);
    EXPECT_EQ(map.count_changes_on_folds, 0);
}

TEST(CatastropheMap, BadGridOptionsNameTheProblem) {
    auto cusp = normalForm("cusp");
    CountGridOptions o;
    o.parameters = cusp->defaultParameters();
    o.steps1 = 1;
    EXPECT_THROW(countEquilibriaGrid(*cusp, o), InputError);
    o.steps1 = 5;
    o.parameter2 = 0;
    EXPECT_THROW(countEquilibriaGrid(*cusp, o), InputError);
}

TEST(CatastropheMap, RowsComputedApartInAnyOrderGiveTheCuspCounts) {
    // countEquilibriaRow (issue 16): each row its own warm-start chain, so rows computed in
    // reverse order into one grid equal rows computed forward, and match the discriminant.
    auto cusp = normalForm("cusp");
    const CountGridOptions o = cuspGrid(*cusp, 21, 11);
    CountGrid forward = emptyCountGrid(o), backward = emptyCountGrid(o);
    EXPECT_EQ(forward.counts.minCoeff(), -1);
    for (int j = 0; j < o.steps2; ++j) EXPECT_GT(countEquilibriaRow(*cusp, o, j, forward), 0);
    for (int j = o.steps2 - 1; j >= 0; --j) countEquilibriaRow(*cusp, o, j, backward);
    EXPECT_EQ(forward.counts, backward.counts);
    EXPECT_EQ(forward.stable_counts, backward.stable_counts);
    int checked = 0;
    for (int j = 0; j < o.steps2; ++j)
        for (int i = 0; i < o.steps1; ++i) {
            const double a = forward.parameter1_values[i], b = forward.parameter2_values[j];
            const double disc = 4 * a * a * a + 27 * b * b;
            if (std::abs(disc) < 1e-3) continue;
            ++checked;
            EXPECT_EQ(forward.counts(j, i), disc < 0 ? 3 : 1) << "a=" << a << " b=" << b;
        }
    EXPECT_GT(checked, 200);
    EXPECT_THROW(countEquilibriaRow(*cusp, o, o.steps2, forward), InputError);
}

}  // namespace
}  // namespace spinscape::core::analysis
