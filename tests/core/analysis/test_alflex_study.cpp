// ALFLEX (5-state form, seed 002 sec. 3): branches in delta_a in [-20, 20] deg for
// Delta delta_e in {-6, -4, 0, 4} deg (delta_e = Delta + 3 deg), the trivial branch plus the
// rolling branches found by discovery. The numbers are printed for docs/continuation.md;
// the assertions are facts that could be false: located LPs are equilibria with a zero
// eigenvalue, branches are mirror images under the lateral symmetry, stored stability
// equals a fresh eigenvalue count.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <iostream>

#include "StudyReport.h"
#include "spinscape/core/analysis/BranchDiscovery.h"
#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/core/continuation/Stability.h"
#include "spinscape/core/models/ModelRegistry.h"

namespace spinscape::core::analysis {
namespace {

using continuation::Branch;
using continuation::SpecialPointType;

constexpr double kDeg = kPi / 180.0;

std::shared_ptr<const DynamicalSystem> alflex() {
    static auto sys = std::shared_ptr<const DynamicalSystem>(loadModel("alflex"));
    return sys;
}

continuation::ContinuationOptions studyOptions() {
    continuation::ContinuationOptions o;
    o.scaling = continuation::ScalingMode::Display;
    o.ds = 0.5;
    o.ds_max = 2.0;
    o.max_steps = 4000;
    return o;
}

BranchDiscoveryOptions studyDiscovery(const DynamicalSystem& s) {
    BranchDiscoveryOptions d;
    d.discovery.random_starts = 200;
    d.discovery.seed = 7;
    d.discovery.box_min = Vector(5);
    d.discovery.box_max = Vector(5);
    // beta, alpha, p, q, r: angles in deg, rates in deg/s (converted below).
    const double lo[5] = {-60, -30, -600, -200, -200}, hi[5] = {60, 89, 600, 200, 200};
    for (int i = 0; i < 5; ++i) {
        d.discovery.box_min[i] = s.states()[static_cast<std::size_t>(i)].fromDisplay(lo[i]);
        d.discovery.box_max[i] = s.states()[static_cast<std::size_t>(i)].fromDisplay(hi[i]);
    }
    d.sample_parameters = {-15 * kDeg, -5 * kDeg, 0.0, 5 * kDeg, 15 * kDeg};
    return d;
}

struct Study {
    double delta_delta_e_deg;
    BranchDiscoveryResult result;
};

const Study& study(double dde_deg) {
    static std::map<double, Study> cache;
    auto it = cache.find(dde_deg);
    if (it != cache.end()) return it->second;
    auto sys = alflex();
    Vector p = sys->defaultParameters();
    p[sys->requireParameterIndex("delta_e")] = (dde_deg + 3.0) * kDeg;
    p[sys->requireParameterIndex("delta_a")] = 0.0;
    auto problem = continuation::makeProblem(sys, "delta_a", p, sys->defaultState(), -20 * kDeg, 20 * kDeg);
    Study s{dde_deg, discoverBranches(problem, studyOptions(), studyDiscovery(*sys))};
    return cache.emplace(dde_deg, std::move(s)).first->second;
}

class AlflexStudy : public ::testing::TestWithParam<double> {};

TEST_P(AlflexStudy, ReportBranchesAndSpecialPoints) {
    const Study& s = study(GetParam());
    auto sys = alflex();
    const Eigen::Index ip = sys->requireStateIndex("p");
    std::cout << "=== ALFLEX Delta delta_e = " << GetParam() << " deg: " << s.result.branches.size()
              << " branches, " << s.result.equilibria_found << " equilibria at the sample delta_a\n";
    for (std::size_t b = 0; b < s.result.branches.size(); ++b) {
        const auto& db = s.result.branches[b];
        std::cout << "branch " << b << " (" << toString(db.origin) << (db.parent >= 0 ? " of " + std::to_string(db.parent) : "")
                  << ", " << db.branch.points.size() << " points, stop " << continuation::toString(db.branch.stop_backward)
                  << "/" << continuation::toString(db.branch.stop_forward) << "): "
                  << test::stabilityRuns(*sys, db.branch, ip) << "\n"
                  << test::specialPoints(*sys, db.branch, ip);
        for (double at : {0.0, 2.5})
            std::cout << "  at delta_a = " << at << " deg:" << test::crossings(*sys, db.branch, ip, at) << "\n";
    }
    ASSERT_FALSE(s.result.branches.empty());
    EXPECT_EQ(s.result.branches[0].origin, BranchOrigin::Start);
}

TEST_P(AlflexStudy, LocatedFoldsAreEquilibriaWithAZeroEigenvalue) {
    const Study& s = study(GetParam());
    auto sys = alflex();
    const Vector scale = displayScale(*sys);
    Vector f(sys->stateCount());
    Matrix J(sys->stateCount(), sys->stateCount());
    int folds = 0;
    for (const auto& db : s.result.branches)
        for (const auto& sp : db.branch.special_points) {
            if (sp.type != SpecialPointType::LP || !sp.converged) continue;
            ++folds;
            sys->evaluate(sp.state, sp.parameters, f);
            EXPECT_LT(f.cwiseQuotient(scale).norm(), 1e-8);
            sys->jacobianState(sp.state, sp.parameters, J);
            const Eigen::VectorXcd ev = Eigen::EigenSolver<Matrix>(J, false).eigenvalues();
            const double smallest = ev.cwiseAbs().minCoeff(), largest = ev.cwiseAbs().maxCoeff();
            EXPECT_LT(smallest, 1e-8 * std::max(1.0, largest)) << "LP at delta_a = " << sp.parameters[1] / kDeg;
        }
    std::cout << "ALFLEX Delta delta_e = " << GetParam() << ": " << folds << " located LPs checked\n";
}

TEST_P(AlflexStudy, StoredStabilityEqualsFreshCount) {
    const Study& s = study(GetParam());
    auto sys = alflex();
    Matrix J(sys->stateCount(), sys->stateCount());
    for (const auto& db : s.result.branches) {
        const Branch& b = db.branch;
        for (std::size_t i = 0; i < b.points.size(); i += 7) {
            sys->jacobianState(b.points[i].state, b.parametersAt(i), J);
            const auto fresh = continuation::classifyStability(Eigen::EigenSolver<Matrix>(J, false).eigenvalues());
            EXPECT_EQ(fresh.label, b.points[i].stability.label);
        }
    }
}

TEST_P(AlflexStudy, BranchesAreMirrorImagesUnderTheLateralSymmetry) {
    // Each branch's image under (beta, p, r, delta_a) -> -(...) is a set of equilibria to
    // 1e-10 and is itself one of the branches found (by mirroring or by its own continuation).
    const Study& s = study(GetParam());
    auto sys = alflex();
    ASSERT_EQ(sys->symmetries().size(), 1u);
    const Symmetry& m = sys->symmetries()[0];
    const Vector scale = displayScale(*sys);
    Vector f(sys->stateCount());
    for (const auto& db : s.result.branches) {
        const Branch image = mirrorBranch(db.branch, m);
        for (std::size_t i = 0; i < image.points.size(); ++i) {
            sys->evaluate(image.points[i].state, image.parametersAt(i), f);
            ASSERT_LT(f.cwiseQuotient(scale).norm(), 1e-10);
        }
        const auto& mid = image.points[image.points.size() / 2];
        double best = 1e300;
        for (const auto& other : s.result.branches)
            if (auto d = distanceToBranch(other.branch, mid.state, mid.parameter, scale)) best = std::min(best, *d);
        EXPECT_LT(best, 0.5) << "image of a branch is not among the branches";
    }
}

TEST(AlflexStudy, MirrorContinuationIsEquivariant) {
    // Continuing from the mirror image of a start gives the mirror image of the branch, to
    // 1e-10 (scaled), point by point: the method is equivariant under the lateral symmetry.
    auto sys = alflex();
    const Symmetry& m = sys->symmetries()[0];
    Vector p = sys->defaultParameters();
    p[sys->requireParameterIndex("delta_e")] = 7 * kDeg;
    p[sys->requireParameterIndex("delta_a")] = 3 * kDeg;
    auto opts = studyOptions();
    opts.max_steps = 60;
    auto a = continuation::continueBranch(continuation::makeProblem(sys, "delta_a", p, sys->defaultState(), -20 * kDeg, 20 * kDeg),
                                          opts, continuation::Direction::Forward);
    auto b = continuation::continueBranch(continuation::makeProblem(sys, "delta_a", m.applyToParameters(p),
                                                                    m.applyToState(sys->defaultState()), -20 * kDeg, 20 * kDeg),
                                          opts, continuation::Direction::Backward);
    ASSERT_EQ(a.points.size(), b.points.size());
    const Vector scale = displayScale(*sys);
    for (std::size_t i = 0; i < a.points.size(); ++i) {
        EXPECT_LT((m.applyToState(a.points[i].state) - b.points[i].state).cwiseQuotient(scale).norm(), 1e-10);
        EXPECT_NEAR(-a.points[i].parameter, b.points[i].parameter, 1e-12);
    }
}

TEST(AlflexStudy, OriginAlongTheElevatorAtZeroAileron) {
    // delta_a = 0: the origin (beta = p = r = 0) is a symmetric equilibrium for every delta_e;
    // its branch in delta_e stays in the symmetric subspace, and its stability changes where
    // the paper's sec. 3 puts the limit cycle at the origin (Delta delta_e = -6 deg).
    auto sys = alflex();
    Vector p = sys->defaultParameters();
    auto problem = continuation::makeProblem(sys, "delta_e", p, sys->defaultState(), -7 * kDeg, 13 * kDeg);
    const Branch b = continuation::continueBothDirections(problem, studyOptions());
    ASSERT_GT(b.points.size(), 10u);
    const Eigen::Index ip = sys->requireStateIndex("p"), ib = sys->requireStateIndex("beta"), ir = sys->requireStateIndex("r");
    for (const auto& pt : b.points) {
        EXPECT_LT(std::abs(pt.state[ip]) + std::abs(pt.state[ib]) + std::abs(pt.state[ir]), 1e-10);
    }
    std::cout << "ALFLEX origin vs delta_e (delta_a = 0): " << test::stabilityRuns(*sys, b, sys->requireStateIndex("alpha"))
              << "\n" << test::specialPoints(*sys, b, sys->requireStateIndex("alpha"));
}

INSTANTIATE_TEST_SUITE_P(DeltaDeltaE, AlflexStudy, ::testing::Values(-6.0, -4.0, 0.0, 4.0),
                         [](const auto& info) {
                             const int v = static_cast<int>(info.param);
                             return (v < 0 ? "minus" : "plus") + std::to_string(std::abs(v));
                         });

}  // namespace
}  // namespace spinscape::core::analysis
