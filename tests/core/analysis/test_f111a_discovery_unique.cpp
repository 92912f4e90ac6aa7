// Branch discovery returns each branch once. On the F-111A wind8 elevator range a root that
// multi-start Newton accepted near a fold converged, under the continuation's tighter
// Newton, onto a point of a branch already found; that branch then came out four times
// (and its mirror four times).
#include <gtest/gtest.h>

#include "spinscape/core/analysis/BranchDiscovery.h"
#include "spinscape/core/analysis/EquilibriumSolver.h"
#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/core/models/ModelRegistry.h"

namespace spinscape::core::analysis {
namespace {

constexpr double kDeg = kPi / 180.0;

/// Branch b retraces branch a: every point of b is within `tol` (scaled) of a point of a.
bool retraces(const continuation::Branch& b, const continuation::Branch& a, const Vector& scale, double tol) {
    for (const auto& pb : b.points) {
        bool near = false;
        for (const auto& pa : a.points)
            if (std::abs(pa.parameter - pb.parameter) < 1e-9 &&
                (pa.state - pb.state).cwiseQuotient(scale).norm() < tol)
                near = true;
        if (!near) return false;
    }
    return true;
}

TEST(F111aDiscovery, EveryBranchIsReturnedOnce) {
    auto sys = std::shared_ptr<const DynamicalSystem>(loadModel("f111a"));
    const auto problem = continuation::makeProblem(sys, "delta_e", sys->defaultParameters(), sys->defaultState(),
                                                   -25 * kDeg, 10 * kDeg);
    const BranchDiscoveryResult found = discoverBranches(problem, continuation::ContinuationOptions{}, {});
    ASSERT_GT(found.branches.size(), 10u);  // the range has many disconnected branches
    // Roots outside the aerodynamic tables are counted, not returned as one-point branches.
    EXPECT_GT(found.outside_valid_region, 0);
    for (const auto& db : found.branches)
        EXPECT_FALSE(db.branch.points.size() == 1 &&
                     db.branch.stop_forward == continuation::StopReason::OutsideValidRegion);
    const Vector scale = displayScale(*sys);
    for (std::size_t i = 0; i < found.branches.size(); ++i)
        for (std::size_t j = i + 1; j < found.branches.size(); ++j)
            EXPECT_FALSE(found.branches[j].branch.points.size() > 2 &&
                         retraces(found.branches[j].branch, found.branches[i].branch, scale, 1e-6))
                << "branch " << j << " retraces branch " << i;
    // Every equilibrium discovery found at its samples inside the tables still lies on a
    // returned branch.
    EquilibriumSolver solver(*sys, scale);
    for (double lambda : {-20.625 * kDeg, -16.25 * kDeg, -7.5 * kDeg, 1.25 * kDeg}) {
        Vector p = problem.parameters;
        p[problem.free_parameter] = lambda;
        for (const Vector& x : findEquilibria(*sys, p, DiscoveryOptions{}).equilibria) {
            if (sys->flags(x, p).outside_table) continue;
            bool on_one = false;
            for (const auto& db : found.branches) {
                const auto d = distanceToBranch(db.branch, x, lambda, scale);
                if (d && *d < 5.0) on_one = true;
            }
            EXPECT_TRUE(on_one) << "an equilibrium at delta_e = " << lambda / kDeg << " deg is on no branch";
        }
    }
}

}  // namespace
}  // namespace spinscape::core::analysis
