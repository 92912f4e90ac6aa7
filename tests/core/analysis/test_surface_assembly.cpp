// Surface assembly from given branches (no equations solved): the cusp sheet
// x^3 + a x + b = 0 written as branches b(x) = -(x^3 + a x) at fixed a, which fold for a < 0.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "spinscape/core/analysis/EquilibriumSurface.h"

namespace spinscape::core::analysis {
namespace {

using continuation::Branch;
using continuation::BranchPoint;
using continuation::SpecialPoint;
using continuation::SpecialPointType;

/// Branch in b at fixed a, points at x = -1.5 .. 1.5 (n points), LPs where 3x^2 + a = 0.
Branch cuspRow(double a, int n, bool reversed = false) {
    Branch b;
    b.free_parameter = 1;
    b.parameters = Vector(2);
    b.parameters << a, 0.0;
    for (int k = 0; k < n; ++k) {
        const double x = -1.5 + 3.0 * k / (n - 1);
        BranchPoint p;
        p.state = Vector::Constant(1, x);
        p.parameter = -(x * x * x + a * x);
        p.stability.label = (3 * x * x + a > 0) ? "S" : "U";
        b.points.push_back(p);
    }
    if (reversed) std::reverse(b.points.begin(), b.points.end());
    if (a < 0) {
        for (double s : {-1.0, 1.0}) {
            SpecialPoint sp;
            sp.type = SpecialPointType::LP;
            sp.converged = true;
            sp.state = Vector::Constant(1, s * std::sqrt(-a / 3));
            const double x = sp.state[0];
            sp.parameters = Vector(2);
            sp.parameters << a, -(x * x * x + a * x);
            b.special_points.push_back(sp);
        }
    }
    return b;
}

EquilibriumSurface cuspSurface(const std::vector<double>& rows, int n) {
    EquilibriumSurface s;
    s.parameter1 = 1;  // b along the branches
    s.parameter2 = 0;  // a over the rows
    s.lifted_state = 0;
    s.parameters = Vector::Zero(2);
    s.parameter2_values = rows;
    for (std::size_t r = 0; r < rows.size(); ++r) {
        s.branches.push_back(cuspRow(rows[r], n, r % 2 == 1));  // orientation must not matter
        s.branch_row.push_back(static_cast<int>(r));
    }
    assembleSurface(s, Vector::Ones(1), 1.0);
    return s;
}

TEST(SurfaceAssembly, ZipperMakesOneTrianglePerAdvance) {
    const auto s = cuspSurface({-2.0, -1.5, -1.0}, 31);
    EXPECT_EQ(s.vertices.size(), 3u * 31u);
    // Each pair of 31-point rows: 30 + 30 advances of the zipper, one triangle each.
    EXPECT_EQ(s.triangles.size(), 2u * 60u);
    for (const auto& t : s.triangles) {
        std::set<int> rows;
        for (auto v : t) rows.insert(s.vertices[v].row);
        EXPECT_EQ(rows.size(), 2u);  // every triangle spans two neighbouring rows
        EXPECT_LE(std::abs(*rows.begin() - *rows.rbegin()), 1);
    }
}

TEST(SurfaceAssembly, VerticesCarryParametersStabilityAndLift) {
    const auto s = cuspSurface({-1.0, 0.5}, 11);
    for (std::size_t i = 0; i < s.vertices.size(); ++i) {
        const auto& v = s.vertices[i];
        const double x = s.lifted(i), a = v.parameter2, b = v.parameter1;
        EXPECT_NEAR(x * x * x + a * x + b, 0.0, 1e-12);
        EXPECT_EQ(v.stability.label, (3 * x * x + a > 0) ? "S" : "U");
    }
}

TEST(SurfaceAssembly, FoldLinesAreStitchedToFoldLines) {
    // Rows with two folds each: the vertex nearest each fold of one row must share a
    // triangle with the vertex nearest the same fold of the next row (fold-aware fractions).
    const auto s = cuspSurface({-2.4, -2.2}, 61);
    auto nearestTo = [&](int row, double x) {
        std::uint32_t best = 0;
        double d = 1e300;
        for (std::uint32_t i = 0; i < s.vertices.size(); ++i)
            if (s.vertices[i].row == row && std::abs(s.vertices[i].state[0] - x) < d) {
                d = std::abs(s.vertices[i].state[0] - x);
                best = i;
            }
        return best;
    };
    for (double sign : {-1.0, 1.0}) {
        const auto u = nearestTo(0, sign * std::sqrt(2.4 / 3));
        const auto w = nearestTo(1, sign * std::sqrt(2.2 / 3));
        bool linked = false;
        for (const auto& t : s.triangles) {
            const std::set<std::uint32_t> ts(t.begin(), t.end());
            if (ts.count(u) && ts.count(w)) linked = true;
        }
        EXPECT_TRUE(linked) << "fold at sign " << sign;
    }
}

TEST(SurfaceAssembly, LocatedFoldsChainAlongRowsAndStopAtTheCusp) {
    auto s = cuspSurface({-2.0, -1.5, -1.0, -0.5, 0.5, 1.0}, 21);
    const auto curves = chainLocatedPoints(s, Vector::Ones(1), 1.0);
    // Two fold lines (x > 0 and x < 0), each through the four rows with a < 0; a > 0 has none.
    ASSERT_EQ(curves.size(), 2u);
    for (const auto& c : curves) {
        EXPECT_EQ(c.type, SpecialPointType::LP);
        ASSERT_EQ(c.points.size(), 4u);
        const double sign = c.points[0].state[0] > 0 ? 1.0 : -1.0;
        for (const auto& p : c.points) {
            EXPECT_EQ(p.state[0] > 0 ? 1.0 : -1.0, sign);  // never jumps between the two lines
            const double a = p.parameter2, b = p.parameter1;
            EXPECT_NEAR(4 * a * a * a + 27 * b * b, 0.0, 1e-12);
        }
    }
}

TEST(SurfaceAssembly, BranchesOfDifferentSheetsAreNotStitched) {
    // Two far-apart copies of each row (a second sheet shifted by +10 in x): stitching pairs
    // sheet with sheet, never across.
    EquilibriumSurface s;
    s.parameter1 = 1;
    s.parameter2 = 0;
    s.parameters = Vector::Zero(2);
    s.parameter2_values = {1.0, 2.0};
    for (int r = 0; r < 2; ++r)
        for (double shift : {0.0, 10.0}) {
            Branch b = cuspRow(s.parameter2_values[static_cast<std::size_t>(r)], 11);
            for (auto& p : b.points) p.state[0] += shift;
            s.branches.push_back(b);
            s.branch_row.push_back(r);
        }
    assembleSurface(s, Vector::Ones(1), 1.0);
    EXPECT_EQ(s.triangles.size(), 2u * 20u);
    for (const auto& t : s.triangles) {
        const bool far0 = s.vertices[t[0]].state[0] > 5;
        for (auto v : t) EXPECT_EQ(s.vertices[v].state[0] > 5, far0);
    }
}

}  // namespace
}  // namespace spinscape::core::analysis
