// Events that fall exactly on a computed point or on the start (issue 9 item 5): a test
// function that is exactly zero at a point is a crossing there, a start on a special point is
// reported as one, each event once, and a point on the imaginary axis is never labelled S.
// Every case is a normal form whose special point is known exactly.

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
    for (const auto& sp : all)
        if (sp.type == t) out.push_back(&sp);
    return out;
}

/// Steps of exactly 0.25 in mu along a straight trivial branch: points land on mu = 0.
ContinuationOptions fixedQuarterSteps() {
    ContinuationOptions o;
    o.ds = o.ds_max = 0.25;
    o.step_growth = 1.5;
    return o;
}

/// Every special point is a point of the run: same state and parameter, unique and ordered.
template <class Run>
void expectSpecialPointsArePoints(const Run& run, Eigen::Index free) {
    for (const SpecialPoint& sp : run.special_points) {
        ASSERT_LT(sp.point_index, run.points.size());
        const auto& p = run.points[sp.point_index];
        EXPECT_EQ(p.state, sp.state) << label(sp.type);
        EXPECT_EQ(run.parametersAt(sp.point_index)[free], sp.parameters[free]) << label(sp.type);
        EXPECT_LE(sp.bracket_indices[0], sp.point_index);
        EXPECT_GE(sp.bracket_indices[1], sp.point_index);
    }
    for (std::size_t i = 1; i < run.points.size(); ++i)
        EXPECT_LT(run.points[i - 1].arclength, run.points[i].arclength);
}

TEST(EventsOnPoints, HopfLandedOnExactlyIsReportedOnceAndNotStable) {
    auto sys = testing::hopfSystem();
    const ContinuationProblem problem =
        makeProblem(sys, "mu", vec({-1.0, -1.0}), vec({0.0, 0.0}), -1.0, 1.0);
    const Branch b = continueBranch(problem, fixedQuarterSteps(), Direction::Forward);
    const auto on_zero = std::find_if(b.points.begin(), b.points.end(),
                                      [](const BranchPoint& p) { return p.parameter == 0.0; });
    ASSERT_NE(on_zero, b.points.end()) << "the steps were meant to land on mu = 0";
    EXPECT_EQ(on_zero->stability.label, "C");
    EXPECT_EQ(on_zero->stability.n_critical_complex, 1);
    const auto hb = ofType(b.special_points, SpecialPointType::HB);
    ASSERT_EQ(hb.size(), 1u);
    EXPECT_EQ(hb[0]->parameters[0], 0.0);
    EXPECT_EQ(hb[0]->point_index, static_cast<std::size_t>(on_zero - b.points.begin()));
    EXPECT_NEAR(hb[0]->frequency, 1.0, 1e-9);
    EXPECT_NEAR(hb[0]->lyapunov, -2.0, 1e-4);  // l1 = 2 s with <q, q> = 1 (MatCont)
    EXPECT_TRUE(hb[0]->converged);
    expectSpecialPointsArePoints(b, 0);
}

TEST(EventsOnPoints, HopfLocatedBetweenPointsIsInsertedAsAPoint) {
    auto sys = testing::hopfSystem();
    const ContinuationProblem problem =
        makeProblem(sys, "mu", vec({-0.9, -1.0}), vec({0.0, 0.0}), -1.0, 1.0);
    const Branch b = continueBranch(problem, fixedQuarterSteps(), Direction::Forward);
    const auto hb = ofType(b.special_points, SpecialPointType::HB);
    ASSERT_EQ(hb.size(), 1u);
    EXPECT_NEAR(hb[0]->parameters[0], 0.0, 1e-10);
    EXPECT_LT(hb[0]->bracket_indices[0], hb[0]->point_index);
    EXPECT_GT(hb[0]->bracket_indices[1], hb[0]->point_index);
    EXPECT_EQ(b.points[hb[0]->point_index].stability.label, "C");
    expectSpecialPointsArePoints(b, 0);
}

TEST(EventsOnPoints, StartOnHopfPointReportedOnceInBothDirections) {
    auto sys = testing::hopfSystem();
    const ContinuationProblem problem =
        makeProblem(sys, "mu", vec({0.0, -1.0}), vec({0.0, 0.0}), -1.0, 1.0);
    const Branch b = continueBothDirections(problem, ContinuationOptions{});
    const auto hb = ofType(b.special_points, SpecialPointType::HB);
    ASSERT_EQ(hb.size(), 1u);
    EXPECT_EQ(hb[0]->point_index, b.start_index);
    EXPECT_EQ(hb[0]->parameters[0], 0.0);
    EXPECT_EQ(b.points[b.start_index].stability.label, "C");
    EXPECT_NEAR(hb[0]->frequency, 1.0, 1e-9);
    expectSpecialPointsArePoints(b, 0);
}

TEST(EventsOnPoints, StartOnFoldReportedOnce) {
    auto sys = testing::foldSystem();
    const ContinuationProblem problem = makeProblem(sys, "mu", vec({0.0}), vec({0.0}), -1.0, 1.0);
    for (Direction d : {Direction::Forward, Direction::Backward}) {
        const Branch one = continueBranch(problem, ContinuationOptions{}, d);
        const auto lp = ofType(one.special_points, SpecialPointType::LP);
        ASSERT_EQ(lp.size(), 1u);
        EXPECT_EQ(lp[0]->point_index, 0u);
        EXPECT_NEAR(lp[0]->fold_coefficient, -1.0, 1e-6);  // x' = mu - x^2: a = -1
    }
    const Branch both = continueBothDirections(problem, ContinuationOptions{});
    const auto lp = ofType(both.special_points, SpecialPointType::LP);
    ASSERT_EQ(lp.size(), 1u);
    EXPECT_EQ(lp[0]->point_index, both.start_index);
    EXPECT_EQ(both.points[both.start_index].stability.label, "C");
    // The run goes round the fold: one side stable (x > 0), the other unstable.
    EXPECT_EQ(both.points.front().stability.label == "S", both.points.back().stability.label == "U");
    expectSpecialPointsArePoints(both, 0);
}

TEST(EventsOnPoints, StartOnPitchforkReportsTheBranchPointAndSwitches) {
    auto sys = testing::pitchforkSystem();
    const ContinuationProblem problem = makeProblem(sys, "mu", vec({0.0}), vec({0.0, 0.0}), -1.0, 1.0);
    const Branch b = continueBothDirections(problem, ContinuationOptions{});
    const auto bp = ofType(b.special_points, SpecialPointType::BP);
    ASSERT_EQ(bp.size(), 1u);
    EXPECT_EQ(bp[0]->point_index, b.start_index);
    // The start follows the trivial branch (x = 0), the parameter's own direction.
    for (const BranchPoint& p : b.points) EXPECT_EQ(p.state[0], 0.0);
    EXPECT_NEAR(b.points.front().parameter, -1.0, 1e-12);
    EXPECT_NEAR(b.points.back().parameter, 1.0, 1e-12);
    // The other null direction is the pitchfork's: x^2 = mu on the switched branches.
    const std::vector<Branch> switched = switchBranch(problem, *bp[0], ContinuationOptions{});
    ASSERT_EQ(switched.size(), 2u);
    for (const Branch& s : switched) {
        ASSERT_GT(s.points.size(), 5u);
        for (const BranchPoint& p : s.points) EXPECT_NEAR(p.state[0] * p.state[0], p.parameter, 1e-8);
    }
}

TEST(EventsOnPoints, PitchforkFromMinusHalfFindsTheBranchPointOnce) {
    auto sys = testing::pitchforkSystem();
    for (const ContinuationOptions& o : {ContinuationOptions{}, fixedQuarterSteps()}) {
        const ContinuationProblem problem =
            makeProblem(sys, "mu", vec({-0.5}), vec({0.0, 0.0}), -1.0, 1.0);
        const Branch b = continueBranch(problem, o, Direction::Forward);
        const auto bp = ofType(b.special_points, SpecialPointType::BP);
        ASSERT_EQ(bp.size(), 1u) << "ds " << o.ds;
        EXPECT_NEAR(bp[0]->parameters[0], 0.0, 1e-9);
        EXPECT_EQ(b.points[bp[0]->point_index].stability.label, "C");
        expectSpecialPointsArePoints(b, 0);
    }
}

TEST(EventsOnPoints, CuspStartReportedOnTheFoldCurve) {
    auto sys = testing::cuspSystem();
    CurveProblem cp;
    cp.system = sys;
    cp.type = CurveType::Fold;
    cp.free_parameters = {1, 0};  // (b, a)
    cp.parameters = vec({0.0, 0.0});
    cp.start_state = vec({0.0});
    cp.parameter_min = {-1.0, -1.0};
    cp.parameter_max = {1.0, 1.0};
    const Curve curve = continueCurveBothDirections(cp, ContinuationOptions{});
    const auto cusps = ofType(curve.special_points, SpecialPointType::CP);
    ASSERT_EQ(cusps.size(), 1u);
    EXPECT_EQ(cusps[0]->point_index, curve.start_index);
    EXPECT_NEAR(cusps[0]->state[0], 0.0, 1e-12);
    expectSpecialPointsArePoints(curve, 0);
}

TEST(EventsOnPoints, BogdanovTakensStartReportedOnTheFoldCurve) {
    auto sys = testing::bogdanovTakensSystem();
    CurveProblem cp;
    cp.system = sys;
    cp.type = CurveType::Fold;
    cp.free_parameters = {0, 1};
    cp.parameters = vec({0.0, 0.0, -1.0});
    cp.start_state = vec({0.0, 0.0});
    cp.parameter_min = {-1.0, -1.0};
    cp.parameter_max = {1.0, 1.0};
    const Curve curve = continueCurveBothDirections(cp, ContinuationOptions{});
    const auto bt = ofType(curve.special_points, SpecialPointType::BT);
    ASSERT_EQ(bt.size(), 1u);
    EXPECT_EQ(bt[0]->point_index, curve.start_index);
    for (const CurvePoint& p : curve.points)
        EXPECT_NEAR(p.parameters[0], 0.25 * p.parameters[1] * p.parameters[1], 1e-9);
}

TEST(EventsOnPoints, BautinStartAndCrossingOnTheHopfCurve) {
    auto sys = testing::bautinSystem();
    for (double b2 : {0.0, -0.9}) {
        CurveProblem cp;
        cp.system = sys;
        cp.type = CurveType::Hopf;
        cp.free_parameters = {0, 1};
        cp.parameters = vec({0.0, b2, -1.0});
        cp.start_state = vec({0.0, 0.0});
        cp.parameter_min = {-1.0, -1.0};
        cp.parameter_max = {1.0, 1.0};
        ContinuationOptions o;
        o.ds = o.ds_max = 0.25;
        const Curve curve = continueCurveBothDirections(cp, o);
        const auto gh = ofType(curve.special_points, SpecialPointType::GH);
        ASSERT_EQ(gh.size(), 1u) << "b2 start " << b2;
        EXPECT_NEAR(gh[0]->parameters[1], 0.0, 1e-6);  // l1 by finite differences
        if (b2 == 0.0) {
            EXPECT_EQ(gh[0]->point_index, curve.start_index);
        }
        expectSpecialPointsArePoints(curve, 0);
    }
}

TEST(EventsOnPoints, ZeroHopfOnTheFoldCurveAtStartOnAPointAndInside) {
    auto sys = testing::zeroHopfSystem();
    // b2 = 0: start on ZH; -1 with steps of 0.25: a point lands on b2 = 0; -0.9: located.
    for (double b2 : {0.0, -1.0, -0.9}) {
        CurveProblem cp;
        cp.system = sys;
        cp.type = CurveType::Fold;
        cp.free_parameters = {0, 1};
        cp.parameters = vec({0.0, b2});
        cp.start_state = vec({0.0, 0.0, 0.0});
        cp.parameter_min = {-1.0, -1.0};
        cp.parameter_max = {1.0, 1.0};
        ContinuationOptions o;
        o.ds = o.ds_max = 0.25;
        const Curve curve = continueCurve(cp, o, Direction::Forward);
        const auto zh = ofType(curve.special_points, SpecialPointType::ZH);
        ASSERT_EQ(zh.size(), 1u) << "b2 start " << b2;
        EXPECT_NEAR(zh[0]->parameters[1], 0.0, 1e-9);
        EXPECT_EQ(curve.points[zh[0]->point_index].stability.label, "CC");
        expectSpecialPointsArePoints(curve, 0);
    }
}

TEST(EventsOnPoints, FoldCurveEndsOnTheParameterBound) {
    // Cusp fold curve 4a^3 + 27b^2 = 0 in (b, a) with a >= -2: both ends at a = -2 exactly.
    auto sys = testing::cuspSystem();
    ContinuationProblem problem = makeProblem(sys, "b", vec({-1.0, 0.0}), vec({1.0}), -1.0, 1.0);
    const Branch branch = continueBranch(problem, ContinuationOptions{}, Direction::Forward);
    const auto lp = ofType(branch.special_points, SpecialPointType::LP);
    ASSERT_FALSE(lp.empty());
    CurveProblem cp = curveProblemFrom(branch, sys, *lp[0], 0);
    cp.parameter_min = {-2.0, -2.0};
    cp.parameter_max = {2.0, 0.5};
    const Curve curve = continueCurveBothDirections(cp, ContinuationOptions{});
    EXPECT_EQ(curve.stop_forward, StopReason::BoundReached);
    EXPECT_EQ(curve.stop_backward, StopReason::BoundReached);
    const auto ends = ofType(curve.special_points, SpecialPointType::EP);
    ASSERT_EQ(ends.size(), 2u);
    EXPECT_EQ(ends[0]->point_index, 0u);
    EXPECT_EQ(ends[1]->point_index, curve.points.size() - 1);
    for (const SpecialPoint* ep : ends) {
        EXPECT_NEAR(ep->parameters[0], -2.0, 1e-12);
        const double b = ep->parameters[1], a = ep->parameters[0];
        EXPECT_NEAR(4 * a * a * a + 27 * b * b, 0.0, 1e-8);
    }
    expectSpecialPointsArePoints(curve, 0);
}

}  // namespace
}  // namespace spinscape::core::continuation
