// The Hopf curve started at the Bogdanov-Takens point of a fold curve (issue 10 item 7),
// against the BT normal form x' = y, y' = b1 + b2 x + x^2 + s x y (Kuznetsov sec. 8.4):
// equilibria y = 0, x^2 + b2 x + b1 = 0; fold curve b1 = b2^2/4 (x = -b2/2); at x = 0 the
// trace is s x = 0 and det = -b2, so the Hopf set is b1 = 0 with omega^2 = kappa = -b2 for
// b2 < 0, and neutral saddles (eigenvalues +-sqrt(b2), kappa = -b2 < 0) for b2 > 0. The BT
// is the origin. The fold curve is computed from the LP of a b1-branch, its located BT
// starts the Hopf curve; the curve must be the analytic one on both sides of the BT.

#include <gtest/gtest.h>

#include <cmath>

#include "NormalFormSystems.h"
#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/core/continuation/CurveIterator.h"

namespace spinscape::core::continuation {
namespace {

using testing::vec;

const SpecialPoint* firstOf(const std::vector<SpecialPoint>& all, SpecialPointType t) {
    for (const auto& sp : all)
        if (sp.type == t) return &sp;
    return nullptr;
}

// The fold curve through the BT of the normal form with this s, and its located BT.
struct FoldAndBt {
    std::shared_ptr<testing::LambdaSystem> system;
    Curve fold;
    SpecialPoint bt;
};

FoldAndBt foldCurveBt(double s) {
    FoldAndBt out;
    out.system = testing::bogdanovTakensSystem();
    // b2 = -1: equilibria b1 = -x^2 + x, the fold at x = 1/2, b1 = 1/4.
    const ContinuationProblem problem =
        makeProblem(out.system, "b1", vec({0.0, -1.0, s}), vec({1.0, 0.0}), -1.0, 1.0);
    const Branch branch = continueBranch(problem, ContinuationOptions{}, Direction::Forward);
    const SpecialPoint* lp = firstOf(branch.special_points, SpecialPointType::LP);
    if (!lp) return out;
    CurveProblem cp = curveProblemFrom(branch, out.system, *lp, 1);
    cp.parameter_min = {-1.0, -1.5};
    cp.parameter_max = {1.0, 1.0};
    out.fold = continueCurveBothDirections(cp, ContinuationOptions{});
    if (const SpecialPoint* bt = firstOf(out.fold.special_points, SpecialPointType::BT)) out.bt = *bt;
    return out;
}

CurveProblem hopfAt(const FoldAndBt& f) {
    CurveProblem p;
    p.system = f.system;
    p.type = CurveType::Hopf;
    p.free_parameters = f.fold.free_parameters;
    p.parameters = f.bt.parameters;
    p.start_state = f.bt.state;
    p.parameter_min = {-1.0, -1.5};
    p.parameter_max = {1.0, 1.0};
    return p;
}

class HopfFromFoldBt : public ::testing::TestWithParam<double> {};

TEST_P(HopfFromFoldBt, ForwardIsTheAnalyticHopfCurve) {
    const FoldAndBt f = foldCurveBt(GetParam());
    ASSERT_EQ(f.bt.type, SpecialPointType::BT) << "no BT on the fold curve";
    ASSERT_TRUE(f.bt.converged);
    EXPECT_NEAR(f.bt.parameters[0], 0.0, 1e-7);
    EXPECT_NEAR(f.bt.parameters[1], 0.0, 1e-7);
    const Curve hopf = continueCurve(hopfAt(f), ContinuationOptions{}, Direction::Forward);
    EXPECT_EQ(hopf.type, CurveType::Hopf);
    ASSERT_GT(hopf.points.size(), 10u) << toString(hopf.stop_forward) << " " << hopf.stop_detail;
    // It reaches the b2 = -1.5 bound, every point on the Hopf set with omega^2 = -b2.
    EXPECT_EQ(hopf.stop_forward, StopReason::BoundReached) << hopf.stop_detail;
    EXPECT_NEAR(hopf.points.back().parameters[1], -1.5, 1e-9);
    for (std::size_t i = 0; i < hopf.points.size(); ++i) {
        const CurvePoint& p = hopf.points[i];
        EXPECT_NEAR(p.parameters[0], 0.0, 1e-8) << "point " << i;  // b1 = 0
        EXPECT_NEAR(p.state[0], 0.0, 1e-8) << "point " << i;       // at x = 0
        EXPECT_NEAR(p.kappa, -p.parameters[1], 1e-8) << "point " << i;
        if (i == 0) continue;
        EXPECT_GT(p.kappa, 0.0) << "point " << i << ": the forward side is the Hopf side";
        EXPECT_NEAR(p.frequency, std::sqrt(-p.parameters[1]), 1e-8) << "point " << i;
        EXPECT_EQ(p.stability.n_critical_complex, 1) << "point " << i;  // a pair on the axis
    }
    // The start is the BT itself (kappa held at 0), reported as the curve's first point.
    EXPECT_EQ(hopf.points.front().kappa, 0.0);
    const SpecialPoint* bt = firstOf(hopf.special_points, SpecialPointType::BT);
    ASSERT_NE(bt, nullptr);
    EXPECT_EQ(bt->point_index, 0u);
    EXPECT_NEAR(bt->parameters[1], f.bt.parameters[1], 1e-7);
    // b1 = 0 carries no other codimension-two point (l1 keeps the sign of s, det/kappa = 1).
    for (const auto& sp : hopf.special_points)
        EXPECT_TRUE(sp.type == SpecialPointType::BT || sp.type == SpecialPointType::EP) << label(sp.type);
}

TEST_P(HopfFromFoldBt, BackwardFollowsTheNeutralSaddles) {
    const FoldAndBt f = foldCurveBt(GetParam());
    ASSERT_EQ(f.bt.type, SpecialPointType::BT);
    const Curve ns = continueCurve(hopfAt(f), ContinuationOptions{}, Direction::Backward);
    ASSERT_GT(ns.points.size(), 10u) << toString(ns.stop_forward) << " " << ns.stop_detail;
    EXPECT_EQ(ns.stop_forward, StopReason::BoundReached) << ns.stop_detail;
    EXPECT_NEAR(ns.points.back().parameters[1], 1.0, 1e-9);
    for (std::size_t i = 1; i < ns.points.size(); ++i) {
        const CurvePoint& p = ns.points[i];
        EXPECT_NEAR(p.parameters[0], 0.0, 1e-8) << "point " << i;
        EXPECT_NEAR(p.kappa, -p.parameters[1], 1e-8) << "point " << i;
        EXPECT_LT(p.kappa, 0.0) << "point " << i;
        EXPECT_TRUE(std::isnan(p.frequency)) << "point " << i << ": a neutral saddle has no frequency";
        EXPECT_TRUE(std::isnan(p.lyapunov)) << "point " << i;
        EXPECT_EQ(p.stability.n_unstable_real, 1) << "point " << i;  // +-sqrt(b2): a saddle
    }
}

TEST_P(HopfFromFoldBt, BothDirectionsJoinAtOneBt) {
    const FoldAndBt f = foldCurveBt(GetParam());
    ASSERT_EQ(f.bt.type, SpecialPointType::BT);
    const Curve both = continueCurveBothDirections(hopfAt(f), ContinuationOptions{});
    int bts = 0;
    for (const auto& sp : both.special_points) bts += sp.type == SpecialPointType::BT;
    EXPECT_EQ(bts, 1);
    EXPECT_EQ(both.points[both.start_index].kappa, 0.0);
    // Joined in arclength order: neutral saddles (b2 > 0) before the start, Hopf points after.
    EXPECT_GT(both.points.front().parameters[1], 0.0);
    EXPECT_LT(both.points.back().parameters[1], 0.0);
}

INSTANTIATE_TEST_SUITE_P(BothSigns, HopfFromFoldBt, ::testing::Values(-1.0, 1.0));

// The Hopf curve from the BT and the one followed from a branch's HB are the same set: at
// the HB's b2 = -1 the BT-started curve has the HB's state, b1 and omega.
TEST(HopfFromFoldBt, MeetsTheHopfPointOfABranch) {
    const FoldAndBt f = foldCurveBt(-1.0);
    ASSERT_EQ(f.bt.type, SpecialPointType::BT);
    CurveProblem p = hopfAt(f);
    p.parameter_min[1] = -1.0;  // ends on b2 = -1, located on the bound
    const Curve hopf = continueCurve(p, ContinuationOptions{}, Direction::Forward);
    ASSERT_EQ(hopf.stop_forward, StopReason::BoundReached);
    const ContinuationProblem bp = makeProblem(f.system, "b1", vec({-0.5, -1.0, -1.0}),
                                               vec({(1 - std::sqrt(3.0)) / 2, 0.0}), -1.0, 0.2);
    const Branch branch = continueBranch(bp, ContinuationOptions{}, Direction::Forward);
    const SpecialPoint* hb = firstOf(branch.special_points, SpecialPointType::HB);
    ASSERT_NE(hb, nullptr);
    const CurvePoint& end = hopf.points.back();
    EXPECT_NEAR(end.parameters[1], -1.0, 1e-12);
    EXPECT_NEAR(end.parameters[0], hb->parameters[0], 1e-8);
    EXPECT_NEAR(end.state[0], hb->state[0], 1e-8);
    EXPECT_NEAR(end.state[1], hb->state[1], 1e-8);
    EXPECT_NEAR(end.frequency, hb->frequency, 1e-8);
}

// A point with neither a complex pair nor a double zero cannot start a Hopf curve.
TEST(HopfFromFoldBt, RefusesAStartWithNoPairAndNoDoubleZero) {
    const FoldAndBt f = foldCurveBt(-1.0);
    CurveProblem p = hopfAt(f);
    p.parameters[0] = 0.25;  // the fold at b2 = -1: eigenvalues 0 and -1/2, one zero only
    p.parameters[1] = -1.0;
    p.start_state = vec({0.5, 0.0});
    const Curve c = continueCurve(p, ContinuationOptions{}, Direction::Forward);
    EXPECT_EQ(c.stop_forward, StopReason::NotConverging);
    EXPECT_NE(c.stop_detail.find("double zero"), std::string::npos) << c.stop_detail;
}

}  // namespace
}  // namespace spinscape::core::continuation
