// One-parameter continuation against exact references: folds, Hopf (both criticalities),
// neutral saddles, pitchfork branch switching, both-direction joins, Kubicek vs
// pseudo-arclength, cancel and non-convergence as statuses.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <atomic>
#include <cmath>

#include "NormalFormSystems.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/continuation/Continuation.h"

namespace spinscape::core::continuation {
namespace {

using testing::vec;

constexpr double kLocateTolerance = 1e-8;  // the location requirement

std::vector<const SpecialPoint*> pointsOfType(const Branch& b, SpecialPointType type) {
    std::vector<const SpecialPoint*> out;
    for (const auto& sp : b.special_points) {
        if (sp.type == type) out.push_back(&sp);
    }
    return out;
}

/// Invariants that must hold for every branch: brackets contain their located points and
/// the stored stability equals a fresh eigenvalue count.
void expectBranchInvariants(const Branch& b, const DynamicalSystem& sys) {
    for (const auto& sp : b.special_points) {
        EXPECT_LE(sp.bracket_arclength[0], sp.arclength + 1e-14) << label(sp.type);
        EXPECT_GE(sp.bracket_arclength[1], sp.arclength - 1e-14) << label(sp.type);
        if (sp.type != SpecialPointType::LP && sp.type != SpecialPointType::EP) {
            const double lo = std::min(sp.bracket[0], sp.bracket[1]);
            const double hi = std::max(sp.bracket[0], sp.bracket[1]);
            EXPECT_GE(sp.parameters[b.free_parameter], lo - 1e-14) << label(sp.type);
            EXPECT_LE(sp.parameters[b.free_parameter], hi + 1e-14) << label(sp.type);
        }
    }
    for (std::size_t i = 0; i < b.points.size(); i += 7) {
        Matrix F(sys.stateCount(), sys.stateCount());
        sys.jacobianState(b.points[i].state, b.parametersAt(i), F);
        Eigen::EigenSolver<Matrix> es(F);
        const Stability fresh = classifyStability(es.eigenvalues());
        EXPECT_EQ(fresh.label, b.points[i].stability.label) << "point " << i;
        EXPECT_EQ(fresh.n_unstable_real, b.points[i].stability.n_unstable_real);
        EXPECT_EQ(fresh.n_unstable_complex, b.points[i].stability.n_unstable_complex);
    }
    for (std::size_t i = 1; i < b.points.size(); ++i) {
        EXPECT_GT(b.points[i].arclength, b.points[i - 1].arclength) << "point " << i;
    }
}

TEST(Stability, LabelsFollowTheSeedConvention) {
    Eigen::VectorXcd mu(5);
    mu << std::complex<double>(0.5, 2.0), std::complex<double>(0.5, -2.0), 1.0, 2.0, -3.0;
    const Stability s = classifyStability(mu);
    EXPECT_EQ(s.label, "UUL");  // BACTM: U per real root, L per complex pair, U's first
    EXPECT_EQ(s.n_unstable_real, 2);
    EXPECT_EQ(s.n_unstable_complex, 1);
    Eigen::VectorXcd stable(2);
    stable << -1.0, std::complex<double>(-0.1, 0.0);
    EXPECT_EQ(classifyStability(stable).label, "S");
}

TEST(Options, ValidationNamesTheOption) {
    ContinuationOptions o;
    o.ds_min = 1.0;
    o.ds_max = 0.1;
    try {
        o.validate();
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("ds_min"), std::string::npos) << e.what();
    }
    ContinuationOptions nan_tol;
    nan_tol.newton_tolerance = std::nan("");
    EXPECT_THROW(nan_tol.validate(), InputError);
}

TEST(OneParameter, FoldLocatedExactlyAndStabilityChanges) {
    auto sys = testing::foldSystem();
    ContinuationProblem problem = makeProblem(sys, "mu", vec({1.0}), vec({1.0}), -1.0, 2.0);
    ContinuationOptions options;
    const Branch b = continueBranch(problem, options, Direction::Backward);
    EXPECT_EQ(b.stop_forward, StopReason::BoundReached);
    const auto folds = pointsOfType(b, SpecialPointType::LP);
    ASSERT_EQ(folds.size(), 1u);
    const SpecialPoint& lp = *folds[0];
    EXPECT_TRUE(lp.converged);
    EXPECT_NEAR(lp.parameters[0], 0.0, kLocateTolerance);
    EXPECT_NEAR(lp.state[0], 0.0, 1e-6);
    EXPECT_NEAR(lp.fold_coefficient, -1.0, 1e-6);  // x' = mu - x^2: a = -1
    // Both sides of the fold: stable (x > 0) before, one real unstable root after.
    // The located fold is inserted as a point of its own between its two bracket points.
    const std::size_t before = lp.bracket_indices[0], after = lp.bracket_indices[1];
    EXPECT_EQ(lp.point_index, before + 1);
    EXPECT_EQ(after, before + 2);
    EXPECT_EQ(b.points[lp.point_index].stability.label, "C");
    EXPECT_EQ(b.points[before].stability.label, "S");
    EXPECT_EQ(b.points[after].stability.label, "U");
    EXPECT_GT(b.points[before].state[0], 0.0);
    EXPECT_LT(b.points[after].state[0], 0.0);
    // The end point is on the bound, on the lower branch.
    const auto ends = pointsOfType(b, SpecialPointType::EP);
    ASSERT_EQ(ends.size(), 1u);
    EXPECT_DOUBLE_EQ(ends[0]->parameters[0], 2.0);
    EXPECT_NEAR(ends[0]->state[0], -std::sqrt(2.0), 1e-9);
    for (const auto& p : b.points) EXPECT_NEAR(p.parameter - p.state[0] * p.state[0], 0.0, 1e-9);
    expectBranchInvariants(b, *sys);
}

TEST(OneParameter, BothDirectionsJoinAtTheStart) {
    auto sys = testing::cuspSystem();
    ContinuationProblem problem = makeProblem(sys, "b", vec({-1.0, 0.0}), vec({0.1}), -1.0, 1.0);
    ContinuationOptions options;
    const Branch b = continueBothDirections(problem, options);
    ASSERT_GT(b.start_index, 0u);
    ASSERT_LT(b.start_index + 1, b.points.size());
    const BranchPoint& start = b.points[b.start_index];
    EXPECT_NEAR(start.parameter, 0.0, 1e-15);
    EXPECT_NEAR(start.arclength, 0.0, 1e-15);
    // The neighbours of the start are one step away on either side, and the joined branch is
    // a continuous curve (no gap larger than ds_max in scaled arclength).
    for (std::size_t i = 1; i < b.points.size(); ++i) {
        const double dx = b.points[i].state[0] - b.points[i - 1].state[0];
        const double dp = b.points[i].parameter - b.points[i - 1].parameter;
        EXPECT_LE(std::hypot(dx, dp), options.ds_max * 1.01) << i;
    }
    // x^3 - x + b = 0: folds at x = +-1/sqrt(3), b = +-2/(3 sqrt 3).
    const auto folds = pointsOfType(b, SpecialPointType::LP);
    ASSERT_EQ(folds.size(), 2u);
    const double b_fold = 2.0 / (3.0 * std::sqrt(3.0));
    EXPECT_NEAR(std::abs(folds[0]->parameters[1]), b_fold, kLocateTolerance);
    EXPECT_NEAR(std::abs(folds[1]->parameters[1]), b_fold, kLocateTolerance);
    EXPECT_NEAR(folds[0]->parameters[1], -folds[1]->parameters[1], 2 * kLocateTolerance);
    EXPECT_EQ(b.stop_backward, StopReason::BoundReached);
    EXPECT_EQ(b.stop_forward, StopReason::BoundReached);
    expectBranchInvariants(b, *sys);
}

TEST(OneParameter, KubicekAndPseudoArclengthTraceTheSameBranchThroughFolds) {
    auto sys = testing::cuspSystem();
    ContinuationProblem problem = makeProblem(sys, "b", vec({-1.0, 0.0}), vec({-1.3}), -1.0, 1.0);
    problem.parameters[1] = -(std::pow(-1.3, 3) - 1.3 * -1.0);  // on the branch
    ContinuationOptions pal;
    ContinuationOptions kub = pal;
    kub.method = ContinuationMethod::Kubicek;
    // Decreasing b from x = -1.3 runs up the lower sheet, round both folds, down the upper.
    const Branch a = continueBranch(problem, pal, Direction::Backward);
    const Branch k = continueBranch(problem, kub, Direction::Backward);
    for (const Branch* b : {&a, &k}) {
        EXPECT_EQ(b->stop_forward, StopReason::BoundReached);
        // Every point lies on the exact branch b = -x^3 + x (a = -1).
        for (const auto& p : b->points) {
            const double x = p.state[0];
            EXPECT_NEAR(p.parameter, -x * x * x + x, 1e-9);
        }
        const auto folds = pointsOfType(*b, SpecialPointType::LP);
        ASSERT_EQ(folds.size(), 2u) << toString(b->options.method);
        EXPECT_NEAR(folds[0]->state[0], -1.0 / std::sqrt(3.0), 1e-6);
        EXPECT_NEAR(folds[1]->state[0], 1.0 / std::sqrt(3.0), 1e-6);
        EXPECT_GT(b->points.back().state[0], 1.0);  // went through both folds
        expectBranchInvariants(*b, *sys);
    }
    // Kubicek switched its continuation variable to x at the folds.
    bool used_state = false;
    for (const auto& p : k.points) used_state |= p.continuation_variable == 0;
    EXPECT_TRUE(used_state);
}

TEST(OneParameter, HopfLocatedWithFrequencyAndLyapunovSign) {
    auto sys = testing::hopfSystem();
    for (double s : {-1.0, 1.0}) {
        ContinuationProblem problem =
            makeProblem(sys, "mu", vec({-1.0, s}), vec({0.0, 0.0}), -1.0, 1.0);
        const Branch b = continueBranch(problem, ContinuationOptions{}, Direction::Forward);
        const auto hopf = pointsOfType(b, SpecialPointType::HB);
        ASSERT_EQ(hopf.size(), 1u) << "s = " << s;
        EXPECT_TRUE(hopf[0]->converged);
        EXPECT_NEAR(hopf[0]->parameters[0], 0.0, kLocateTolerance);
        EXPECT_NEAR(hopf[0]->frequency, 1.0, 1e-9);
        // With |q| = 1 (MatCont normalisation) the invariant formula gives l1 = 2 s / omega here.
        EXPECT_NEAR(hopf[0]->lyapunov, 2.0 * s, 1e-5);
        EXPECT_EQ(b.points.front().stability.label, "S");
        EXPECT_EQ(b.points.back().stability.label, "L");
        expectBranchInvariants(b, *sys);
    }
}

TEST(OneParameter, NeutralSaddleIsNotAHopfPoint) {
    auto sys = testing::neutralSaddleSystem();
    ContinuationProblem problem =
        makeProblem(sys, "mu", vec({-0.5}), vec({0.0, 0.0, 0.0, 0.0}), -0.5, 0.5);
    const Branch b = continueBranch(problem, ContinuationOptions{}, Direction::Forward);
    EXPECT_EQ(b.stop_forward, StopReason::BoundReached);
    // Sanity of the test: the real pair mu +- 1 has a sum that changes sign on this range.
    EXPECT_LT(b.points.front().parameter, 0.0);
    EXPECT_GT(b.points.back().parameter, 0.0);
    EXPECT_TRUE(pointsOfType(b, SpecialPointType::HB).empty());
    EXPECT_TRUE(pointsOfType(b, SpecialPointType::BP).empty());
    for (const auto& p : b.points) EXPECT_EQ(p.stability.label, "U");
}

TEST(OneParameter, PitchforkBranchPointAndMirrorImageSwitchedBranches) {
    auto sys = testing::pitchforkSystem();
    ContinuationProblem problem = makeProblem(sys, "mu", vec({-1.0}), vec({0.0, 0.0}), -1.0, 1.0);
    const Branch trivial = continueBranch(problem, ContinuationOptions{}, Direction::Forward);
    const auto bps = pointsOfType(trivial, SpecialPointType::BP);
    ASSERT_EQ(bps.size(), 1u);
    EXPECT_TRUE(bps[0]->converged);
    EXPECT_NEAR(bps[0]->parameters[0], 0.0, kLocateTolerance);
    EXPECT_TRUE(pointsOfType(trivial, SpecialPointType::LP).empty());
    expectBranchInvariants(trivial, *sys);

    const std::vector<Branch> switched = switchBranch(problem, *bps[0], ContinuationOptions{});
    ASSERT_EQ(switched.size(), 2u);
    for (const Branch& b : switched) {
        ASSERT_GT(b.points.size(), 10u);
        EXPECT_EQ(b.stop_forward, StopReason::BoundReached);
        for (const auto& p : b.points) {
            EXPECT_NEAR(p.state[0] * p.state[0], p.parameter, 1e-9);  // x = +-sqrt(mu)
            EXPECT_NEAR(p.state[1], p.parameter, 1e-9);                // y = x^2
        }
        EXPECT_NEAR(b.points.back().parameter, 1.0, 1e-12);
        EXPECT_EQ(b.points.back().stability.label, "S");  // supercritical: new branches stable
    }
    const Branch& a = switched[0];
    const Branch& c = switched[1];
    EXPECT_GT(a.points.back().state[0] * c.points.back().state[0], -2.0);
    EXPECT_LT(a.points.back().state[0] * c.points.back().state[0], 0.0);  // opposite sides
    ASSERT_EQ(a.points.size(), c.points.size());
    const Symmetry& mirror = sys->symmetries()[0];
    for (std::size_t i = 0; i < a.points.size(); ++i) {
        const Vector image = mirror.applyToState(a.points[i].state);
        EXPECT_LE((image - c.points[i].state).lpNorm<Eigen::Infinity>(), 1e-10) << i;
        EXPECT_NEAR(a.points[i].parameter, c.points[i].parameter, 1e-10) << i;
    }
}

TEST(OneParameter, RestartFromAPointInAnotherParameter) {
    auto sys = testing::cuspSystem();
    ContinuationProblem problem = makeProblem(sys, "b", vec({-1.0, 0.0}), vec({1.0}), -1.0, 1.0);
    const Branch b = continueBranch(problem, ContinuationOptions{}, Direction::Forward);
    ASSERT_GT(b.points.size(), 5u);
    ContinuationProblem next = restartProblem(problem, b, 5, Eigen::Index{0});
    next.parameter_min = -2.0;
    next.parameter_max = 2.0;
    const Branch in_a = continueBranch(next, ContinuationOptions{}, Direction::Forward);
    ASSERT_GT(in_a.points.size(), 2u);
    EXPECT_EQ(in_a.free_parameter, 0);
    EXPECT_NEAR(in_a.points[0].state[0], b.points[5].state[0], 1e-12);
    for (const auto& p : in_a.points) {
        const double x = p.state[0];
        EXPECT_NEAR(x * x * x + p.parameter * x + b.points[5].parameter, 0.0, 1e-9);
    }
}

TEST(OneParameter, CancelStopsPromptly) {
    auto sys = testing::foldSystem();
    ContinuationProblem problem = makeProblem(sys, "mu", vec({1.0}), vec({1.0}), -1.0, 1e6);
    ContinuationOptions options;
    options.ds = 1e-4;
    options.ds_max = 1e-3;
    ContinuationIterator it(problem, options, Direction::Forward);
    std::atomic<bool> cancel{false};
    it.setCancelFlag(&cancel);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(it.step().has_point);
    cancel = true;
    const StepOutcome out = it.step();
    EXPECT_FALSE(out.has_point);
    EXPECT_EQ(out.stop, StopReason::Cancelled);
    EXPECT_TRUE(it.finished());
    EXPECT_EQ(it.branch().points.size(), 3u);
    // Through the callback as well.
    int calls = 0;
    const Branch b = continueBranch(problem, options, Direction::Forward,
                                    [&](const Branch&, std::size_t) { return ++calls < 5; });
    EXPECT_EQ(b.stop_forward, StopReason::Cancelled);
    EXPECT_EQ(b.points.size(), 5u);
}

TEST(OneParameter, NonConvergingStartIsAStatus) {
    // x' = 1 + x^2 + mu^2 has no equilibria at all.
    auto sys = std::make_shared<testing::LambdaSystem>(
        "none", std::vector<std::string>{"x"}, std::vector<std::string>{"mu"},
        [](const Vector& x, const Vector& p, VectorRef f) { f[0] = 1.0 + x[0] * x[0] + p[0] * p[0]; },
        [](const Vector& x, const Vector&, MatrixRef J) { J(0, 0) = 2.0 * x[0]; },
        [](const Vector&, const Vector& p, Eigen::Index, VectorRef d) { d[0] = 2.0 * p[0]; });
    ContinuationProblem problem = makeProblem(sys, "mu", vec({0.0}), vec({0.3}), -1.0, 1.0);
    Branch b;
    EXPECT_NO_THROW(b = continueBothDirections(problem, ContinuationOptions{}));
    EXPECT_EQ(b.stop_backward, StopReason::NotConverging);
    EXPECT_TRUE(b.points.empty());
}

TEST(OneParameter, DisplayScalingIsRecorded) {
    auto sys = testing::foldSystem();
    sys->mutableStates()[0] = Variable{"x", "rad", "deg", kDegPerRad};
    ContinuationProblem problem = makeProblem(sys, "mu", vec({1.0}), vec({1.0}), 0.5, 2.0);
    ContinuationOptions options;
    options.scaling = ScalingMode::Display;
    const Branch b = continueBranch(problem, options, Direction::Forward);
    EXPECT_NEAR(b.state_scale[0], 1.0 / kDegPerRad, 1e-15);
    EXPECT_DOUBLE_EQ(b.parameter_scale, 1.0);
    // Arclength in display units: the x extent in degrees dominates.
    const double dx_deg = (b.points.back().state[0] - b.points.front().state[0]) * kDegPerRad;
    EXPECT_GE(b.points.back().arclength, dx_deg * 0.999);
}

TEST(OneParameter, BadProblemIsAnInputError) {
    auto sys = testing::foldSystem();
    ContinuationProblem problem = makeProblem(sys, "mu", vec({5.0}), vec({1.0}), -1.0, 2.0);
    EXPECT_THROW(ContinuationIterator(problem, ContinuationOptions{}), InputError);
    EXPECT_THROW(makeProblem(sys, "nu", vec({0.0}), vec({1.0}), -1.0, 2.0), InputError);
}

}  // namespace
}  // namespace spinscape::core::continuation

namespace spinscape::core::continuation {
namespace {

TEST(OneParameter, DetectionLevelsDegradeInStages) {
    auto sys = testing::cuspSystem();
    ContinuationProblem problem =
        makeProblem(sys, "b", testing::vec({-1.0, 0.0}), testing::vec({0.1}), -1.0, 1.0);
    ContinuationOptions off;
    off.detection = DetectionLevel::Off;
    const Branch none = continueBothDirections(problem, off);
    for (const auto& p : none.points) EXPECT_EQ(p.stability.label, "");
    for (const auto& sp : none.special_points) EXPECT_EQ(sp.type, SpecialPointType::EP);

    ContinuationOptions detect;
    detect.detection = DetectionLevel::Detect;
    detect.compute_eigenvectors = true;
    const Branch rough = continueBothDirections(problem, detect);
    int folds = 0;
    for (const auto& sp : rough.special_points) {
        if (sp.type != SpecialPointType::LP) continue;
        ++folds;
        EXPECT_FALSE(sp.converged);  // detected only: one of the bracketing points
        EXPECT_EQ(sp.note, "detected only");
    }
    EXPECT_EQ(folds, 2);
    ASSERT_FALSE(rough.points.empty());
    EXPECT_EQ(rough.points[0].eigenvectors.cols(), 1);
}

}  // namespace
}  // namespace spinscape::core::continuation
