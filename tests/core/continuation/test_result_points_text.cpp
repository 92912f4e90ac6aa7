// The points of a result document written as text (resultPointsText) must be, byte for
// byte, what documentText writes for the JSON of the same results: branches with and
// without eigenvalues, non-finite values, fold and Hopf curves, several branches at once.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "NormalFormSystems.h"
#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/core/continuation/CurveIterator.h"
#include "spinscape/core/continuation/ResultIO.h"
#include "spinscape/core/io/JsonText.h"

namespace spinscape::core::continuation {
namespace {

using testing::vec;

std::string viaDom(const DynamicalSystem& system, const std::vector<Branch>& branches,
                   const std::vector<Curve>& curves) {
    nlohmann::json document = resultsJson(system, branches, curves);
    document["run"] = {{"command", "continue"}, {"compute_seconds", 0.25}};
    return documentText(document);
}

std::string viaText(const DynamicalSystem& system, const std::vector<Branch>& branches,
                    const std::vector<Curve>& curves) {
    nlohmann::json document = resultsJsonWithoutPoints(system, branches, curves);
    document["run"] = {{"command", "continue"}, {"compute_seconds", 0.25}};  // added after, as the CLI does
    return documentText(document, resultPointsText(document, branches, curves));
}

const SpecialPoint& firstOf(const std::vector<SpecialPoint>& all, SpecialPointType t) {
    for (const auto& sp : all)
        if (sp.type == t) return sp;
    throw std::runtime_error("no special point of that type");
}

TEST(ResultPointsText, HopfBranchesWithComplexEigenvaluesAreWrittenAsTheDomWritesThem) {
    auto sys = testing::hopfSystem();
    const Branch forward =
        continueBranch(makeProblem(sys, "mu", vec({-1.0, -1.0}), vec({0.0, 0.0}), -1.0, 1.0),
                       ContinuationOptions{}, Direction::Forward);
    ContinuationOptions no_eigenvalues;
    no_eigenvalues.store_eigenvalues = false;
    const Branch plain =
        continueBranch(makeProblem(sys, "mu", vec({0.5, -1.0}), vec({0.0, 0.0}), -1.0, 1.0), no_eigenvalues,
                       Direction::Backward);
    ASSERT_GT(forward.points.size(), 5u);
    ASSERT_GT(forward.points[0].eigenvalues.size(), 0);
    ASSERT_EQ(plain.points[0].eigenvalues.size(), 0);
    const std::string text = viaText(*sys, {forward, plain}, {});
    EXPECT_EQ(text, viaDom(*sys, {forward, plain}, {}));
    EXPECT_EQ(nlohmann::json::parse(text)["branches"][0]["points"].size(), forward.points.size());
}

TEST(ResultPointsText, NonFiniteValuesAndEmptyBranchesMatchTheDom) {
    auto sys = testing::foldSystem();
    Branch b = continueBranch(makeProblem(sys, "mu", vec({0.25}), vec({0.5}), -0.2, 0.5),
                              ContinuationOptions{}, Direction::Backward);
    ASSERT_GT(b.points.size(), 3u);
    b.points[1].state[0] = std::numeric_limits<double>::quiet_NaN();
    b.points[2].arclength = std::numeric_limits<double>::infinity();
    b.points[2].stability.label = "odd \"label\"\n";  // escaped as nlohmann escapes it
    b.points[3].parameter = 1e300;
    b.points[3].continuation_variable = -1;
    Branch empty = b;
    empty.points.clear();
    empty.special_points.clear();
    EXPECT_EQ(viaText(*sys, {b, empty}, {}), viaDom(*sys, {b, empty}, {}));
}

TEST(ResultPointsText, FoldAndHopfCurvesMatchTheDom) {
    auto cusp = testing::cuspSystem();
    const Branch branch = continueBranch(makeProblem(cusp, "b", vec({-1.0, 0.0}), vec({1.0}), -1.0, 1.0),
                                         ContinuationOptions{}, Direction::Forward);
    CurveProblem fold = curveProblemFrom(branch, cusp, firstOf(branch.special_points, SpecialPointType::LP), 0);
    fold.parameter_min = {-2.0, -2.0};
    fold.parameter_max = {2.0, 0.5};
    const Curve fold_curve = continueCurveBothDirections(fold, ContinuationOptions{});
    ASSERT_GT(fold_curve.points.size(), 10u);
    EXPECT_EQ(viaText(*cusp, {branch}, {fold_curve}), viaDom(*cusp, {branch}, {fold_curve}));

    // b2 = -1, s = -1: HB at b1 = 0 on the branch through x = 0 (as in test_two_parameter).
    auto bt = testing::bogdanovTakensSystem();
    const Branch hopf_branch =
        continueBranch(makeProblem(bt, "b1", vec({-0.5, -1.0, -1.0}), vec({(1 - std::sqrt(3.0)) / 2, 0.0}),
                                   -1.0, 0.2),
                       ContinuationOptions{}, Direction::Forward);
    CurveProblem hopf = curveProblemFrom(hopf_branch, bt, firstOf(hopf_branch.special_points, SpecialPointType::HB), 1);
    hopf.parameter_min = {-1.0, -1.5};
    hopf.parameter_max = {1.0, 0.5};
    const Curve hopf_curve = continueCurve(hopf, ContinuationOptions{}, Direction::Forward);
    ASSERT_GT(hopf_curve.points.size(), 5u);
    ASSERT_TRUE(std::isfinite(hopf_curve.points[1].frequency));
    EXPECT_EQ(viaText(*bt, {hopf_branch}, {hopf_curve, hopf_curve}), viaDom(*bt, {hopf_branch}, {hopf_curve, hopf_curve}));
}

TEST(ResultPointsText, RefusesADocumentOfOtherResults) {
    auto sys = testing::foldSystem();
    const Branch b = continueBranch(makeProblem(sys, "mu", vec({0.25}), vec({0.5}), -0.2, 0.5),
                                    ContinuationOptions{}, Direction::Backward);
    const nlohmann::json document = resultsJsonWithoutPoints(*sys, {b}, {});
    EXPECT_THROW(resultPointsText(document, {b, b}, {}), std::logic_error);
}

}  // namespace
}  // namespace spinscape::core::continuation
