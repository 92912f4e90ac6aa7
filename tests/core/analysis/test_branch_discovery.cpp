// Branch discovery (multi-start + deflation + mirror images + BP switching), the gravity
// homotopy, and surfaces built by continuation, on systems with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "AnalysisTestSystems.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/analysis/BranchDiscovery.h"
#include "spinscape/core/analysis/GravityHomotopy.h"
#include "spinscape/core/analysis/SurfaceBuilder.h"
#include "spinscape/core/continuation/Continuation.h"

namespace spinscape::core::analysis {
namespace {

using continuation::SpecialPointType;
using test::normalForm;

continuation::ContinuationOptions options() {
    continuation::ContinuationOptions o;
    o.ds = 0.02;
    o.ds_max = 0.05;
    o.max_steps = 2000;
    return o;
}

TEST(BranchDiscovery, PitchforkBranchesFoundByMultiStartLieOnBranches) {
    auto pf = normalForm("pitchfork");
    Vector p = pf->defaultParameters();
    p[0] = -0.5;
    auto problem = continuation::makeProblem(pf, "mu", p, Vector::Zero(2), -1.0, 1.0);
    BranchDiscoveryOptions d;
    d.sample_parameters = {0.5};
    d.discovery.random_starts = 20;
    d.discovery.box_min = Vector::Constant(2, -2.0);
    d.discovery.box_max = Vector::Constant(2, 2.0);
    const auto r = discoverBranches(problem, options(), d);
    EXPECT_EQ(r.equilibria_found, 3);  // 0 and +-sqrt(0.5) at mu = 0.5
    ASSERT_GE(r.branches.size(), 2u);
    ASSERT_LE(r.branches.size(), 3u);  // no duplicate branches
    EXPECT_EQ(r.branches[0].origin, BranchOrigin::Start);
    // Every point of every non-trivial branch is on x^2 = mu, y = 0 (or on x = 0).
    int nontrivial_points = 0;
    for (const auto& db : r.branches)
        for (const auto& pt : db.branch.points) {
            const double x = pt.state[0];
            EXPECT_NEAR(pt.state[1], 0.0, 1e-9);
            if (std::abs(x) > 1e-6) {
                EXPECT_NEAR(x * x, pt.parameter, 1e-8);
                ++nontrivial_points;
            }
        }
    EXPECT_GT(nontrivial_points, 10);
}

TEST(BranchDiscovery, SwitchingAtTheBranchPointGivesBothMirrorBranches) {
    auto pf = normalForm("pitchfork");
    auto problem = continuation::makeProblem(pf, "mu", pf->defaultParameters(), Vector::Zero(2), -1.0, 1.0);
    BranchDiscoveryOptions d;
    d.multistart = false;
    d.switch_at_branch_points = true;
    const auto r = discoverBranches(problem, options(), d);
    bool plus = false, minus = false;
    for (const auto& db : r.branches)
        for (const auto& pt : db.branch.points)
            if (pt.parameter > 0.5) {
                if (pt.state[0] > 0.5) plus = true;
                if (pt.state[0] < -0.5) minus = true;
            }
    EXPECT_TRUE(plus);
    EXPECT_TRUE(minus);
}

TEST(BranchDiscovery, MirrorBranchMapsStatesParametersAndBrackets) {
    auto cusp = normalForm("cusp");
    Vector p = cusp->defaultParameters();  // a = -1, b = 0
    auto problem = continuation::makeProblem(cusp, "b", p, Vector::Constant(1, 1.0), -1.0, 1.0);
    const auto b = continuation::continueBothDirections(problem, options());
    const auto m = mirrorBranch(b, cusp->symmetries().at(0));
    ASSERT_EQ(m.points.size(), b.points.size());
    for (std::size_t i = 0; i < b.points.size(); ++i) {
        EXPECT_EQ(m.points[i].state[0], -b.points[i].state[0]);
        EXPECT_EQ(m.points[i].parameter, -b.points[i].parameter);
    }
    ASSERT_EQ(m.special_points.size(), b.special_points.size());
    for (std::size_t k = 0; k < b.special_points.size(); ++k) {
        EXPECT_EQ(m.special_points[k].parameters[1], -b.special_points[k].parameters[1]);
        EXPECT_EQ(m.special_points[k].bracket[0], -b.special_points[k].bracket[0]);
    }
}

/// x' = g - x - x^3: the g = 0 equilibrium x = 0 continues to the root of x^3 + x = g.
class GravityToy final : public DynamicalSystem {
public:
    GravityToy() {
        states_ = {Variable{"x", "1", "1"}};
        parameters_ = {Variable{"c", "1", "1"}, Variable{"g", "m/s^2", "m/s^2"}};
    }
    std::string name() const override { return "gravity-toy"; }
    void evaluate(ConstVectorRef x, ConstVectorRef p, VectorRef f) const override {
        f[0] = p[1] - x[0] - p[0] * x[0] * x[0] * x[0];
    }
};

TEST(GravityHomotopy, ContinuesTheGZeroSolutionToStandardGravity) {
    auto sys = std::make_shared<const GravityToy>();
    Vector p(2);
    p << 1.0, 3.0;  // g is overwritten with 0 at the start
    const auto r = gravityHomotopy(sys, Vector::Zero(1), p, options());
    ASSERT_TRUE(r.reached);
    EXPECT_DOUBLE_EQ(r.parameters[1], kStandardGravity);
    const double x = r.state[0];
    EXPECT_NEAR(x * x * x + x, kStandardGravity, 1e-10);
    EXPECT_NEAR(r.branch.points.front().parameter, 0.0, 1e-12);
}

TEST(GravityHomotopy, AFoldInGIsReportedNotReached) {
    // c = -1: x' = g - x + x^3 has a fold at g = 2/(3 sqrt 3) ~ 0.385 < 9.80665.
    auto sys = std::make_shared<const GravityToy>();
    Vector p(2);
    p << -1.0, 0.0;
    const auto r = gravityHomotopy(sys, Vector::Zero(1), p, options());
    EXPECT_FALSE(r.reached);
    bool fold = false;
    for (const auto& sp : r.branch.special_points)
        if (sp.type == SpecialPointType::LP) {
            fold = true;
            EXPECT_NEAR(sp.parameters[1], 2.0 / (3.0 * std::sqrt(3.0)), 1e-8);
        }
    EXPECT_TRUE(fold);
}

TEST(GravityHomotopy, VerticalSpinAxisNeedsTheKinematicStates) {
    auto cusp = normalForm("cusp");
    EXPECT_THROW(withVerticalSpinAxis(*cusp, Vector::Zero(1)), InputError);
}

TEST(SurfaceBuilder, CuspSurfaceWithFoldCurvesOnTheDiscriminant) {
    auto cusp = normalForm("cusp");
    SurfaceOptions o;
    o.parameter1 = 1;  // b along the branches
    o.parameter2 = 0;  // a over the rows
    o.parameter1_min = -1.0;
    o.parameter1_max = 1.0;
    for (int k = 0; k < 13; ++k) o.parameter2_values.push_back(-2.0 + 3.0 * k / 12.0);
    o.lifted_state = 0;
    o.parameters = cusp->defaultParameters();
    o.parameter1_start = 0.0;
    o.seeds = {Vector::Constant(1, 1.5)};
    o.continuation = options();
    o.discovery.mirror_images = false;
    const auto s = buildEquilibriumSurface(cusp, o);
    ASSERT_EQ(s.parameter2_values.size(), 13u);
    EXPECT_GE(s.branches.size(), 13u);
    EXPECT_GT(s.triangles.size(), 12u * 20u);
    for (const auto& v : s.vertices) {
        const double x = v.state[0];
        EXPECT_NEAR(x * x * x + v.parameter2 * x + v.parameter1, 0.0, 1e-8);
    }
    int lp_points = 0;
    for (const auto& c : s.fold_curves) {
        if (c.type != SpecialPointType::LP) continue;
        for (const auto& q : c.points) {
            const double a = q.parameter2, b = q.parameter1;
            EXPECT_NEAR(4 * a * a * a + 27 * b * b, 0.0, 1e-6);
            ++lp_points;
        }
    }
    EXPECT_GT(lp_points, 10);
}

}  // namespace
}  // namespace spinscape::core::analysis
