// Two-parameter fold and Hopf curves against exact bifurcation sets: the cusp's
// 4a^3 + 27b^2 = 0 with CP at the origin, the butterfly's swallowtail (three cusps), the
// Bogdanov-Takens point on fold and Hopf curves, the Bautin (GH) point on a Hopf curve.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "NormalFormSystems.h"
#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/core/continuation/CurveIterator.h"

namespace spinscape::core::continuation {
namespace {

using testing::vec;

std::vector<const SpecialPoint*> ofType(const std::vector<SpecialPoint>& all, SpecialPointType t) {
    std::vector<const SpecialPoint*> out;
    for (const auto& sp : all) {
        if (sp.type == t) out.push_back(&sp);
    }
    return out;
}

const SpecialPoint& firstOf(const Branch& b, SpecialPointType t) {
    for (const auto& sp : b.special_points) {
        if (sp.type == t) return sp;
    }
    throw std::runtime_error("no special point of that type");
}

TEST(TwoParameter, CuspFoldCurveMatchesDiscriminantWithCuspAtOrigin) {
    auto sys = testing::cuspSystem();
    ContinuationProblem problem = makeProblem(sys, "b", vec({-1.0, 0.0}), vec({1.0}), -1.0, 1.0);
    const Branch branch = continueBranch(problem, ContinuationOptions{}, Direction::Forward);
    const SpecialPoint& lp = firstOf(branch, SpecialPointType::LP);
    CurveProblem cp = curveProblemFrom(branch, sys, lp, 0);  // free (b, a)
    cp.parameter_min = {-2.0, -2.0};
    cp.parameter_max = {2.0, 0.5};
    ContinuationOptions options;
    options.ds_max = 0.05;
    const Curve curve = continueCurveBothDirections(cp, options);
    ASSERT_GT(curve.points.size(), 20u);
    double max_residual = 0.0;
    for (const CurvePoint& p : curve.points) {
        const double b = p.parameters[0], a = p.parameters[1];
        max_residual = std::max(max_residual, std::abs(4 * a * a * a + 27 * b * b));
        EXPECT_NEAR(a, -3.0 * p.state[0] * p.state[0], 1e-9);  // fold at F = 0
    }
    EXPECT_LT(max_residual, 1e-6);
    const auto cusps = ofType(curve.special_points, SpecialPointType::CP);
    ASSERT_EQ(cusps.size(), 1u);
    EXPECT_TRUE(cusps[0]->converged);
    EXPECT_NEAR(cusps[0]->parameters[0], 0.0, 1e-6);
    EXPECT_NEAR(cusps[0]->parameters[1], 0.0, 1e-6);
    EXPECT_NEAR(cusps[0]->state[0], 0.0, 1e-6);
    // The curve passes from one side of the cusp to the other (b changes sign).
    EXPECT_LT(curve.points.front().parameters[0] * curve.points.back().parameters[0], 0.0);
}

TEST(TwoParameter, ButterflyFoldsAndSwallowtail) {
    // a = -25/3, b = 0, c = 20: g'(x) = 5(x^2 - 1)(x^2 - 4), folds at x = +-1, +-2.
    auto sys = testing::butterflySystem();
    const double a = -25.0 / 3.0, c = 20.0;
    auto g = [&](double x) { return std::pow(x, 5) + a * x * x * x + c * x; };
    ContinuationProblem problem =
        makeProblem(sys, "d", vec({a, 0.0, c, -g(-3.0)}), vec({-3.0}), -100.0, 100.0);
    problem.state_min = vec({-3.0});
    problem.state_max = vec({3.0});
    const Branch branch = continueBranch(problem, ContinuationOptions{}, Direction::Backward);
    EXPECT_EQ(branch.stop_forward, StopReason::StateBoundReached);
    const auto folds = ofType(branch.special_points, SpecialPointType::LP);
    ASSERT_EQ(folds.size(), 4u);
    const double expected_x[4] = {-2.0, -1.0, 1.0, 2.0};
    for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(folds[i]->state[0], expected_x[i], 1e-7);
        EXPECT_NEAR(folds[i]->parameters[3], -g(expected_x[i]), 1e-8 * 20);
    }
    // Fold curve in (d, c): c = 25x^2 - 5x^4, d = 4x^5 - (50/3)x^3; cusps where g'' = 0 too:
    // x = 0 and x = +-sqrt(-3a/10) (the swallowtail's two cusps and the butterfly's centre).
    CurveProblem cp = curveProblemFrom(branch, sys, *folds[2], 2);
    cp.state_min = vec({-2.2});
    cp.state_max = vec({2.2});
    ContinuationOptions options;
    options.ds_max = 0.05;
    const Curve curve = continueCurveBothDirections(cp, options);
    for (const CurvePoint& p : curve.points) {
        const double x = p.state[0];
        EXPECT_NEAR(p.parameters[1], 25 * x * x - 5 * std::pow(x, 4), 1e-8);
        EXPECT_NEAR(p.parameters[0], 4 * std::pow(x, 5) + 2 * a * x * x * x, 1e-7);
    }
    auto cusps = ofType(curve.special_points, SpecialPointType::CP);
    ASSERT_EQ(cusps.size(), 3u);
    std::sort(cusps.begin(), cusps.end(),
              [](const SpecialPoint* l, const SpecialPoint* r) { return l->state[0] < r->state[0]; });
    const double xc = std::sqrt(-3.0 * a / 10.0);
    EXPECT_NEAR(cusps[0]->state[0], -xc, 1e-6);
    EXPECT_NEAR(cusps[1]->state[0], 0.0, 1e-6);
    EXPECT_NEAR(cusps[2]->state[0], xc, 1e-6);
}

TEST(TwoParameter, BogdanovTakensOnTheFoldCurve) {
    auto sys = testing::bogdanovTakensSystem();
    // b2 = -1, s = -1: equilibria b1 = -x^2 + x, fold at x = 1/2, b1 = 1/4.
    ContinuationProblem problem =
        makeProblem(sys, "b1", vec({0.0, -1.0, -1.0}), vec({1.0, 0.0}), -1.0, 1.0);
    const Branch branch = continueBranch(problem, ContinuationOptions{}, Direction::Forward);
    const SpecialPoint& lp = firstOf(branch, SpecialPointType::LP);
    EXPECT_NEAR(lp.parameters[0], 0.25, 1e-8);
    CurveProblem cp = curveProblemFrom(branch, sys, lp, 1);
    cp.parameter_min = {-1.0, -1.5};
    cp.parameter_max = {1.0, 1.0};
    const Curve curve = continueCurve(cp, ContinuationOptions{}, Direction::Backward);
    for (const CurvePoint& p : curve.points) {
        EXPECT_NEAR(p.parameters[0], 0.25 * p.parameters[1] * p.parameters[1], 1e-9);
    }
    const auto bt = ofType(curve.special_points, SpecialPointType::BT);
    ASSERT_EQ(bt.size(), 1u);
    EXPECT_TRUE(bt[0]->converged);
    EXPECT_NEAR(bt[0]->parameters[0], 0.0, 1e-7);
    EXPECT_NEAR(bt[0]->parameters[1], 0.0, 1e-7);
    EXPECT_TRUE(ofType(curve.special_points, SpecialPointType::CP).empty());
}

TEST(TwoParameter, BogdanovTakensOnTheHopfCurve) {
    auto sys = testing::bogdanovTakensSystem();
    // b2 = -1, s = -1: HB at b1 = 0 on the branch through x = 0 (trace = s x), omega = 1.
    ContinuationProblem problem =
        makeProblem(sys, "b1", vec({-0.5, -1.0, -1.0}), vec({(1 - std::sqrt(3.0)) / 2, 0.0}),
                    -1.0, 0.2);
    const Branch branch = continueBranch(problem, ContinuationOptions{}, Direction::Forward);
    const SpecialPoint& hb = firstOf(branch, SpecialPointType::HB);
    EXPECT_NEAR(hb.parameters[0], 0.0, 1e-8);
    EXPECT_NEAR(hb.frequency, 1.0, 1e-8);
    CurveProblem cp = curveProblemFrom(branch, sys, hb, 1);
    cp.parameter_min = {-1.0, -1.5};
    cp.parameter_max = {1.0, 0.5};
    const Curve curve = continueCurve(cp, ContinuationOptions{}, Direction::Forward);
    ASSERT_GT(curve.points.size(), 5u);
    for (const CurvePoint& p : curve.points) {
        EXPECT_NEAR(p.parameters[0], 0.0, 1e-9);           // Hopf set b1 = 0
        EXPECT_NEAR(p.kappa, -p.parameters[1], 1e-8);       // omega^2 = -b2
    }
    const auto bt = ofType(curve.special_points, SpecialPointType::BT);
    ASSERT_EQ(bt.size(), 1u);
    EXPECT_NEAR(bt[0]->parameters[1], 0.0, 1e-7);
    // Beyond BT the curve continues as neutral saddles: kappa < 0, no frequency.
    EXPECT_LT(curve.points.back().kappa, 0.0);
    EXPECT_TRUE(std::isnan(curve.points.back().frequency));
}

TEST(TwoParameter, BautinPointOnTheHopfCurve) {
    auto sys = testing::bautinSystem();
    ContinuationProblem problem =
        makeProblem(sys, "b1", vec({-1.0, -1.0, -1.0}), vec({0.0, 0.0}), -1.0, 1.0);
    const Branch branch = continueBranch(problem, ContinuationOptions{}, Direction::Forward);
    const SpecialPoint& hb = firstOf(branch, SpecialPointType::HB);
    EXPECT_NEAR(hb.lyapunov, -2.0, 1e-5);  // 2 b2 with |q| = 1
    CurveProblem cp = curveProblemFrom(branch, sys, hb, 1);
    cp.parameter_min = {-1.0, -1.5};
    cp.parameter_max = {1.0, 1.0};
    const Curve curve = continueCurve(cp, ContinuationOptions{}, Direction::Forward);
    for (const CurvePoint& p : curve.points) {
        EXPECT_NEAR(p.lyapunov, 2.0 * p.parameters[1], 1e-5);  // l1 = 2 b2 along b1 = 0
    }
    const auto gh = ofType(curve.special_points, SpecialPointType::GH);
    ASSERT_EQ(gh.size(), 1u);
    EXPECT_TRUE(gh[0]->converged);
    EXPECT_NEAR(gh[0]->parameters[1], 0.0, 1e-6);
    EXPECT_NEAR(gh[0]->parameters[0], 0.0, 1e-9);
}

}  // namespace
}  // namespace spinscape::core::continuation
