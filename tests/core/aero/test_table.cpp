// Table interpolation: nodes, linear, natural spline (against an independent global
// solve), bicubic C1 continuity, monotone no-overshoot, clamping, gradients.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "spinscape/core/Error.h"
#include "spinscape/core/aircraft/Table.h"

using namespace spinscape::core;

namespace {

constexpr double kExact = 1e-12;

Table table1(const std::vector<double>& x, const std::vector<double>& y, Interpolation i) {
    return Table("t", {{"alpha", x}}, y, i);
}

Table table2(const std::vector<double>& x, const std::vector<double>& y, double (*f)(double, double),
             Interpolation i) {
    std::vector<double> v;
    for (double a : x)
        for (double b : y) v.push_back(f(a, b));
    return Table("t2", {{"alpha", x}, {"beta", y}}, v, i);
}

double eval1(const Table& t, double x) { return t.evaluate(&x); }
double eval2(const Table& t, double x, double y) {
    const double a[2] = {x, y};
    return t.evaluate(a);
}

const Interpolation kAll[] = {Interpolation::Linear, Interpolation::Spline, Interpolation::Monotone};

/// The natural cubic spline from its defining conditions, solved as one dense system
/// (interpolation, C1 and C2 at interior nodes, s'' = 0 at both ends): an independent
/// construction to compare the Hermite-slope implementation with.
double naturalSplineReference(const std::vector<double>& x, const std::vector<double>& y, double at) {
    const int m = static_cast<int>(x.size()) - 1;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4 * m, 4 * m);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(4 * m);
    int row = 0;
    auto poly = [&](int cell, double t, int deriv, double sign) {
        for (int k = deriv; k < 4; ++k) {
            double c = 1.0;
            for (int d = 0; d < deriv; ++d) c *= (k - d);
            A(row, 4 * cell + k) += sign * c * std::pow(t, k - deriv);
        }
    };
    for (int i = 0; i < m; ++i) {
        const double h = x[static_cast<size_t>(i) + 1] - x[static_cast<size_t>(i)];
        poly(i, 0.0, 0, 1.0), b(row++) = y[static_cast<size_t>(i)];
        poly(i, h, 0, 1.0), b(row++) = y[static_cast<size_t>(i) + 1];
        if (i + 1 < m) {
            poly(i, h, 1, 1.0), poly(i + 1, 0.0, 1, -1.0), ++row;
            poly(i, h, 2, 1.0), poly(i + 1, 0.0, 2, -1.0), ++row;
        }
    }
    poly(0, 0.0, 2, 1.0), ++row;
    poly(m - 1, x.back() - x[static_cast<size_t>(m) - 1], 2, 1.0), ++row;
    const Eigen::VectorXd c = A.fullPivLu().solve(b);
    int cell = 0;
    while (cell + 1 < m && at > x[static_cast<size_t>(cell) + 1]) ++cell;
    const double t = at - x[static_cast<size_t>(cell)];
    return c(4 * cell) + t * (c(4 * cell + 1) + t * (c(4 * cell + 2) + t * c(4 * cell + 3)));
}

}  // namespace

TEST(Table, ReproducesNodesExactlyForEveryInterpolation) {
    const std::vector<double> x{-10, -5, 0, 5, 12, 20};
    const std::vector<double> y{0.85, 0.46, 0.08, -0.32, -1.13, -1.53};
    const std::vector<double> yb{-40, -10, 0, 10, 40};
    for (Interpolation i : kAll) {
        const Table t = table1(x, y, i);
        for (size_t k = 0; k < x.size(); ++k) EXPECT_NEAR(eval1(t, x[k]), y[k], kExact);
        const Table t2 = table2(x, yb, [](double a, double b) { return std::sin(0.1 * a) * b + 0.01 * a * a; }, i);
        for (size_t p = 0; p < x.size(); ++p)
            for (size_t q = 0; q < yb.size(); ++q)
                EXPECT_NEAR(eval2(t2, x[p], yb[q]), t2.node(static_cast<int>(p), static_cast<int>(q)), kExact);
    }
}

TEST(Table, LinearInterpolatesStraightBetweenNodes) {
    const Table t = table1({0, 5, 10}, {1.0, 3.0, -2.0}, Interpolation::Linear);
    EXPECT_NEAR(eval1(t, 2.0), 1.0 + 2.0 * 2.0 / 5.0, kExact);
    EXPECT_NEAR(eval1(t, 7.5), 0.5, kExact);
    // Bilinear in 2-D: the value in the middle of a cell is the mean of its corners.
    const Table t2 = table2({0, 1}, {0, 2}, [](double a, double b) { return a * a + 3 * b * b * b; }, Interpolation::Linear);
    EXPECT_NEAR(eval2(t2, 0.5, 1.0), (0 + 1 + 24 + 25) / 4.0, kExact);
}

TEST(Table, SplineAndMonotoneReproduceLinearFunctionsExactly) {
    const std::vector<double> x{-3, -1, 0, 2.5, 4, 9};  // non-uniform on purpose
    std::vector<double> y;
    for (double v : x) y.push_back(0.7 - 1.3 * v);
    for (Interpolation i : {Interpolation::Spline, Interpolation::Monotone}) {
        const Table t = table1(x, y, i);
        for (double v = -3.0; v <= 9.0; v += 0.37) {
            double g;
            EXPECT_NEAR(t.evaluateWithGradient(&v, &g), 0.7 - 1.3 * v, 1e-12);
            EXPECT_NEAR(g, -1.3, 1e-12);
        }
        // Bilinear functions are reproduced by the tensor-product schemes (every grid line
        // is linear, the twist of the spline is then exact).
        const Table t2 = table2(x, {-2, 0, 1, 5}, [](double a, double b) { return 1 + 2 * a - b + 0.5 * a * b; }, i);
        if (i == Interpolation::Spline) {
            for (double a = -3; a <= 9; a += 0.7)
                for (double b = -2; b <= 5; b += 0.45) EXPECT_NEAR(eval2(t2, a, b), 1 + 2 * a - b + 0.5 * a * b, 1e-11);
        }
    }
}

TEST(Table, NaturalSplineAgreesWithIndependentGlobalSolve) {
    const std::vector<double> x{-10, -5, 0, 5, 10, 15, 20, 30, 35};
    const std::vector<double> y{0.85, 0.46, 0.08, -0.32, -0.73, -1.13, -1.53, -2.33, -1.75};
    const Table t = table1(x, y, Interpolation::Spline);
    for (double v = -10.0; v <= 35.0; v += 0.83) EXPECT_NEAR(eval1(t, v), naturalSplineReference(x, y, v), 1e-12) << v;
}

TEST(Table, NaturalSplineHasZeroCurvatureAtEndsAndContinuousCurvature) {
    const std::vector<double> x{0, 1, 2, 3.5, 5};
    const Table t = table1(x, {0, 2, 1, 3, -1}, Interpolation::Spline);
    auto second = [&](double v) {
        const double h = 1e-4;
        double a = v + h, b = v - h, ga, gb;
        t.evaluateWithGradient(&a, &ga);
        t.evaluateWithGradient(&b, &gb);
        return (ga - gb) / (2 * h);
    };
    EXPECT_NEAR(second(1e-4), 0.0, 2e-3);
    EXPECT_NEAR(second(5 - 1e-4), 0.0, 2e-3);
    for (double node : {1.0, 2.0, 3.5}) EXPECT_NEAR(second(node - 2e-4), second(node + 2e-4), 1e-2);
}

TEST(Table, BicubicSplineEqualsSplineOfSplinesAndIsC1AcrossCells) {
    const std::vector<double> x{-10, 0, 10, 20, 30, 40}, y{-40, -20, -10, 0, 10, 20, 40};
    auto f = [](double a, double b) { return std::sin(0.07 * a) * std::cos(0.05 * b) + 0.002 * a * b; };
    const Table t2 = table2(x, y, +f, Interpolation::Spline);
    // Tensor product: s(a, b) = y-spline through the x-splines of each column, at b.
    const double a = 13.7, b = 7.3;
    std::vector<double> column_values;
    for (double yb : y) {
        std::vector<double> col;
        for (double xa : x) col.push_back(f(xa, yb));
        column_values.push_back(eval1(table1(x, col, Interpolation::Spline), a));
    }
    EXPECT_NEAR(eval2(t2, a, b), eval1(Table("c", {{"beta", y}}, column_values, Interpolation::Spline), b), 1e-12);
    for (Interpolation i : {Interpolation::Spline, Interpolation::Monotone}) {
        const Table t = table2(x, y, +f, i);
        const double eps = 1e-7;
        for (double xn : {0.0, 10.0, 20.0, 30.0}) {
            for (double yb = -35; yb < 40; yb += 6.1) {
                double lo[2] = {xn - eps, yb}, hi[2] = {xn + eps, yb}, gl[2], gh[2];
                const double fl = t.evaluateWithGradient(lo, gl), fh = t.evaluateWithGradient(hi, gh);
                EXPECT_NEAR(fl, fh, 1e-6);
                EXPECT_NEAR(gl[0], gh[0], 1e-5) << "d/dalpha jumps at alpha node " << xn;
                EXPECT_NEAR(gl[1], gh[1], 1e-5);
            }
        }
        for (double yn : {-20.0, -10.0, 0.0, 10.0, 20.0}) {
            for (double xa = -8; xa < 40; xa += 5.3) {
                double lo[2] = {xa, yn - eps}, hi[2] = {xa, yn + eps}, gl[2], gh[2];
                t.evaluateWithGradient(lo, gl);
                t.evaluateWithGradient(hi, gh);
                EXPECT_NEAR(gl[0], gh[0], 1e-5);
                EXPECT_NEAR(gl[1], gh[1], 1e-5) << "d/dbeta jumps at beta node " << yn;
            }
        }
    }
}

TEST(Table, MonotoneNeverOvershootsStallBreakWhereSplineDoes) {
    // Step-like data, like the Cz(alpha) break of the F-111A between 35 and 40 deg.
    const std::vector<double> x{0, 5, 10, 15, 20, 25, 30};
    const std::vector<double> y{0, 0, 0, 1, 1, 1, 1};
    const Table mono = table1(x, y, Interpolation::Monotone), spline = table1(x, y, Interpolation::Spline);
    double spline_min = 0, spline_max = 1;
    for (double v = 0; v <= 30; v += 0.01) {
        const double m = eval1(mono, v);
        EXPECT_GE(m, -1e-14);
        EXPECT_LE(m, 1 + 1e-14);
        spline_min = std::min(spline_min, eval1(spline, v));
        spline_max = std::max(spline_max, eval1(spline, v));
    }
    EXPECT_LT(spline_min, -0.02);  // the natural spline rings below and above the data
    EXPECT_GT(spline_max, 1.02);
    // 2-D: a break in alpha that moves with beta; the monotone surface stays in [0, 1].
    const Table mono2 = table2(x, {-20, -10, 0, 10, 20}, [](double a, double b) { return a + 0.2 * b > 12 ? 1.0 : 0.0; },
                               Interpolation::Monotone);
    const Table spline2 = table2(x, {-20, -10, 0, 10, 20}, [](double a, double b) { return a + 0.2 * b > 12 ? 1.0 : 0.0; },
                                 Interpolation::Spline);
    double s2min = 0, s2max = 1;
    for (double a = 0; a <= 30; a += 0.1) {
        for (double b = -20; b <= 20; b += 0.5) {
            const double m = eval2(mono2, a, b);
            EXPECT_GE(m, -1e-12);
            EXPECT_LE(m, 1 + 1e-12);
            s2min = std::min(s2min, eval2(spline2, a, b));
            s2max = std::max(s2max, eval2(spline2, a, b));
        }
    }
    EXPECT_LT(s2min, -0.02);
    EXPECT_GT(s2max, 1.02);
}

TEST(Table, ClampsAtEdgesWithZeroGradientAndReportsTheAxis) {
    for (Interpolation i : kAll) {
        const Table t = table2({-10, 0, 10, 90}, {-40, 0, 40}, [](double a, double b) { return a + 0.1 * b * b; }, i);
        double in[2] = {95, 10}, g[2];
        double edge[2] = {90, 10};
        EXPECT_NEAR(t.evaluateWithGradient(in, g), t.evaluate(edge), kExact);
        EXPECT_EQ(g[0], 0.0);
        EXPECT_NE(g[1], 0.0);
        EXPECT_EQ(t.outsideAxis(in), 0);
        double below[2] = {0, -45}, below_edge[2] = {0, -40};
        EXPECT_NEAR(t.evaluate(below), t.evaluate(below_edge), kExact);
        EXPECT_EQ(t.outsideAxis(below), 1);
        double inside[2] = {90, 40};
        EXPECT_EQ(t.outsideAxis(inside), -1);
    }
}

TEST(Table, GradientsAgreeWithFiniteDifferencesIn1D2D3D) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ua(-9.5, 89.5), ub(-39, 39), uc(-24, 9);
    const std::vector<double> ax{-10, 0, 10, 25, 40, 60, 90}, bx{-40, -15, 0, 15, 40}, cx{-25, -10, 0, 10};
    std::vector<double> v3;
    for (double a : ax)
        for (double b : bx)
            for (double c : cx) v3.push_back(std::sin(0.05 * a) + 0.001 * a * b + 0.01 * c * std::cos(0.03 * b));
    for (Interpolation i : kAll) {
        const Table t3("t3", {{"alpha", ax}, {"beta", bx}, {"delta_e", cx}}, v3, i);
        for (int trial = 0; trial < 200; ++trial) {
            double x[3] = {ua(rng), ub(rng), uc(rng)}, g[3];
            t3.evaluateWithGradient(x, g);
            for (int k = 0; k < 3; ++k) {
                const double h = 1e-6;
                double xp[3] = {x[0], x[1], x[2]}, xm[3] = {x[0], x[1], x[2]};
                xp[k] += h;
                xm[k] -= h;
                const double fd = (t3.evaluate(xp) - t3.evaluate(xm)) / (2 * h);
                EXPECT_NEAR(g[k], fd, 1e-6 * (1 + std::abs(fd))) << interpolationName(i) << " axis " << k;
            }
        }
    }
}

TEST(Table, RejectsBadAxesAndValues) {
    EXPECT_THROW(table1({0, 1, 1}, {0, 1, 2}, Interpolation::Linear), InputError);
    EXPECT_THROW(table1({0, 2, 1}, {0, 1, 2}, Interpolation::Linear), InputError);
    EXPECT_THROW(table1({0}, {0}, Interpolation::Linear), InputError);
    EXPECT_THROW(table1({0, 1}, {0, 1, 2}, Interpolation::Linear), InputError);
    EXPECT_THROW(table1({0, 1}, {0, std::nan("")}, Interpolation::Spline), InputError);
}
