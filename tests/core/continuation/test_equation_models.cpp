// The same exact references through the shipped equation-model files
// (resources/models/normal_forms/*.json, loaded with loadEquationModel).

#include <gtest/gtest.h>

#include <cmath>

#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/core/continuation/CurveIterator.h"
#include "spinscape/core/equations/EquationModel.h"
#include "SpinscapeTestPaths.h"

namespace spinscape::core::continuation {
namespace {

std::shared_ptr<const DynamicalSystem> load(const std::string& name) {
    return loadEquationModel(std::string(SPINSCAPE_RESOURCE_DIR) + "/models/normal_forms/" +
                             name + ".json");
}

const SpecialPoint* first(const std::vector<SpecialPoint>& all, SpecialPointType t) {
    for (const auto& sp : all) {
        if (sp.type == t) return &sp;
    }
    return nullptr;
}

TEST(EquationModels, FoldFileGivesTheFoldAtZero) {
    auto sys = load("fold");
    Vector x(1), p(1);
    x << 1.0;
    p << 1.0;
    const Branch b = continueBranch(makeProblem(sys, "mu", p, x, -1.0, 2.0), ContinuationOptions{},
                                    Direction::Backward);
    const SpecialPoint* lp = first(b.special_points, SpecialPointType::LP);
    ASSERT_NE(lp, nullptr);
    EXPECT_NEAR(lp->parameters[0], 0.0, 1e-8);
}

TEST(EquationModels, HopfFileSignOfLyapunovCoefficient) {
    auto sys = load("hopf");
    for (double s : {-1.0, 1.0}) {
        Vector p = sys->defaultParameters();
        p[sys->requireParameterIndex("mu")] = -0.5;
        p[sys->requireParameterIndex("s")] = s;
        const Branch b = continueBranch(makeProblem(sys, "mu", p, Vector::Zero(2), -0.5, 0.5),
                                        ContinuationOptions{}, Direction::Forward);
        const SpecialPoint* hb = first(b.special_points, SpecialPointType::HB);
        ASSERT_NE(hb, nullptr);
        EXPECT_NEAR(hb->parameters[sys->requireParameterIndex("mu")], 0.0, 1e-8);
        EXPECT_NEAR(hb->frequency, 1.0, 1e-8);
        EXPECT_NEAR(hb->lyapunov, 2.0 * s, 1e-4);  // 2 s / omega with <q, q> = 1
    }
}

TEST(EquationModels, CuspFileFoldCurve) {
    auto sys = load("cusp");
    Vector p = sys->defaultParameters();  // a = -1, b = 0
    Vector x(1);
    x << 1.0;
    const Branch b = continueBranch(makeProblem(sys, "b", p, x, -1.0, 1.0), ContinuationOptions{},
                                    Direction::Forward);
    const SpecialPoint* lp = first(b.special_points, SpecialPointType::LP);
    ASSERT_NE(lp, nullptr);
    CurveProblem cp = curveProblemFrom(b, sys, *lp, sys->requireParameterIndex("a"));
    cp.parameter_min = {-2.0, -2.0};
    cp.parameter_max = {2.0, 0.5};
    const Curve c = continueCurveBothDirections(cp, ContinuationOptions{});
    for (const auto& pt : c.points) {
        const double bb = pt.parameters[0], a = pt.parameters[1];
        EXPECT_LT(std::abs(4 * a * a * a + 27 * bb * bb), 1e-6);
    }
    const SpecialPoint* cusp = first(c.special_points, SpecialPointType::CP);
    ASSERT_NE(cusp, nullptr);
    EXPECT_NEAR(cusp->parameters[0], 0.0, 1e-6);
    EXPECT_NEAR(cusp->parameters[1], 0.0, 1e-6);
}

TEST(EquationModels, PitchforkFileSwitchesToMirrorBranches) {
    auto sys = load("pitchfork");
    Vector p(1);
    p << -1.0;
    const auto problem = makeProblem(sys, "mu", p, Vector::Zero(2), -1.0, 1.0);
    const Branch trivial = continueBranch(problem, ContinuationOptions{}, Direction::Forward);
    const SpecialPoint* bp = first(trivial.special_points, SpecialPointType::BP);
    ASSERT_NE(bp, nullptr);
    EXPECT_NEAR(bp->parameters[0], 0.0, 1e-8);
    const auto branches = switchBranch(problem, *bp, ContinuationOptions{});
    ASSERT_EQ(branches.size(), 2u);
    ASSERT_EQ(branches[0].points.size(), branches[1].points.size());
    for (std::size_t i = 0; i < branches[0].points.size(); ++i) {
        const auto& a = branches[0].points[i];
        const auto& c = branches[1].points[i];
        EXPECT_NEAR(a.state[0], -c.state[0], 1e-10);
        EXPECT_NEAR(a.parameter, c.parameter, 1e-10);
        EXPECT_NEAR(a.state[0] * a.state[0], a.parameter, 1e-8);
    }
}

}  // namespace
}  // namespace spinscape::core::continuation
