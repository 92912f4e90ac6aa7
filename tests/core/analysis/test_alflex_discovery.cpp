// Branch discovery with its default sampling (issue 9 item 7): at ALFLEX Delta delta_e = -6 deg
// rolling branches exist only near the ends of the delta_a range [-20, 20] deg. Every
// equilibrium that an independent dense multi-start Newton scan finds over the range must lie
// on a discovered branch.
#include <gtest/gtest.h>

#include <cmath>

#include "spinscape/core/analysis/BranchDiscovery.h"
#include "spinscape/core/analysis/EquilibriumSolver.h"
#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/core/models/ModelRegistry.h"

namespace spinscape::core::analysis {
namespace {

constexpr double kDeg = kPi / 180.0;

/// beta, alpha, p, q, r box in display units (deg, deg/s), as the ALFLEX study.
void setBox(const DynamicalSystem& s, DiscoveryOptions& d) {
    d.box_min = Vector(5);
    d.box_max = Vector(5);
    const double lo[5] = {-60, -30, -600, -200, -200}, hi[5] = {60, 89, 600, 200, 200};
    for (std::size_t i = 0; i < 5; ++i) {
        d.box_min[static_cast<Eigen::Index>(i)] = s.states()[i].fromDisplay(lo[i]);
        d.box_max[static_cast<Eigen::Index>(i)] = s.states()[i].fromDisplay(hi[i]);
    }
}

TEST(AlflexDiscovery, DefaultSamplesFindEveryBranchOfTheRange) {
    auto sys = std::shared_ptr<const DynamicalSystem>(loadModel("alflex"));
    Vector p = sys->defaultParameters();
    const Eigen::Index ida = sys->requireParameterIndex("delta_a");
    p[sys->requireParameterIndex("delta_e")] = (-6.0 + 3.0) * kDeg;
    p[ida] = 0.0;
    const auto problem =
        continuation::makeProblem(sys, "delta_a", p, sys->defaultState(), -20 * kDeg, 20 * kDeg);
    continuation::ContinuationOptions o;
    o.scaling = continuation::ScalingMode::Display;
    o.ds = 0.5;
    o.ds_max = 2.0;
    o.max_steps = 4000;
    BranchDiscoveryOptions d;  // the defaults of `continue --discover`: sample_count, 64 starts
    setBox(*sys, d.discovery);
    const BranchDiscoveryResult found = discoverBranches(problem, o, d);

    // Independent scan: 41 values of delta_a, 200 random starts each, another seed.
    DiscoveryOptions scan;
    setBox(*sys, scan);
    scan.random_starts = 200;
    scan.seed = 12345;
    const Vector scale = displayScale(*sys);
    int off_trivial = 0, near_ends = 0;
    for (int i = 0; i <= 40; ++i) {
        const double da = (-20.0 + i) * kDeg;
        Vector pi = p;
        pi[ida] = da;
        for (const Vector& x : findEquilibria(*sys, pi, scan).equilibria) {
            bool on = false;
            for (const DiscoveredBranch& db : found.branches) {
                const auto dist = distanceToBranch(db.branch, x, da, scale);
                on = on || (dist && *dist < 2.0);
            }
            EXPECT_TRUE(on) << "equilibrium at delta_a = " << da / kDeg << " deg, p = "
                            << sys->states()[2].toDisplay(x[2]) << " deg/s on no discovered branch";
            if (std::abs(x[2]) > 10 * kDeg) {
                ++off_trivial;
                if (std::abs(da) > 17 * kDeg) ++near_ends;
            }
        }
    }
    // The case has teeth: rolling equilibria exist, and some only near the range ends.
    EXPECT_GT(off_trivial, 0);
    EXPECT_GT(near_ends, 0);
}

}  // namespace
}  // namespace spinscape::core::analysis
