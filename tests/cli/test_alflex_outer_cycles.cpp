// The cycles of the README example's outer ALFLEX Hopf point (Delta delta_e = 4 deg, i.e.
// delta_e = 7 deg; HB at delta_a = -17.98 deg on the rolling branch p ~ 80 deg/s) against
// simulation: the family is stable from the HB to the end of the range, and a simulation at
// delta_a = -19 deg, started beside the (now unstable) equilibrium, settles on the computed
// orbit: its p range and period are those of the family interpolated at -19 deg.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "spinscape/core/io/CsvTable.h"
#include "ScratchFolder.h"

namespace fs = std::filesystem;
using spinscape::testing::runProcess;

namespace {

fs::path scratch(const std::string& name) {
    static const fs::path dir = spinscape::testing::scratchFolder("outer_cycles");
    return dir / name;
}

std::vector<std::string> command(std::vector<std::string> a) {
    a.insert(a.begin(), SPINSCAPE_EXE);
    return a;
}

}  // namespace

TEST(AlflexOuterCycles, SimulationAtMinus19DegSettlesOnTheComputedStableCycle) {
    const auto branch = runProcess(command({"continue", "--model", "alflex", "--free", "delta_a=-20:20", "--set",
                                              "delta_e=7", "--start", "trivial", "--both", "--discover", "--special",
                                              scratch("branch.json").string()}));
    ASSERT_EQ(branch.exit_code, 0) << branch.err;
    const std::string hopf = scratch("branch.json").string() + "#HB,delta_a=-17.98";
    const auto cycles = runProcess(command({"cycles", "--from", hopf, "--free", "delta_a=-20:20", "--ntst", "60",
                                              "--ncol", "4", "--scaling", "display", "--output",
                                              scratch("cycles.csv").string()}));
    ASSERT_EQ(cycles.exit_code, 0) << cycles.err;
    const auto family = spinscape::core::readCsv(scratch("cycles.csv"));
    const auto da = family.numbers(family.require("delta_a")), pmin = family.numbers(family.require("p_min")),
               pmax = family.numbers(family.require("p_max")), period = family.numbers(family.require("period"));
    const std::size_t stab = family.require("stability");
    ASSERT_GE(da.size(), 10u);
    // Born at the HB, towards the range end, stable all the way (a supercritical Hopf point).
    EXPECT_NEAR(da.front(), -17.98, 0.01);
    EXPECT_NEAR(*std::min_element(da.begin(), da.end()), -20.0, 1e-9);
    for (const auto& row : family.rows) EXPECT_EQ(row[stab], "S");
    // The family at -19 deg, linearly between its two orbits there.
    double cmin = NAN, cmax = NAN, ct = NAN;
    for (std::size_t i = 0; i + 1 < da.size(); ++i)
        if ((da[i] - -19.0) * (da[i + 1] - -19.0) <= 0.0) {
            const double w = (-19.0 - da[i]) / (da[i + 1] - da[i]);
            cmin = pmin[i] + w * (pmin[i + 1] - pmin[i]);
            cmax = pmax[i] + w * (pmax[i + 1] - pmax[i]);
            ct = period[i] + w * (period[i + 1] - period[i]);
        }
    ASSERT_TRUE(std::isfinite(ct));
    ASSERT_GT(cmax - cmin, 50.0) << "a large cycle: a wrong branch would not reach it";

    const auto sim = runProcess(command({"simulate", "--model", "alflex", "--init", hopf, "--set", "delta_e=7",
                                           "--set", "delta_a=-19", "--perturb", "p=2", "--duration", "120", "--dt",
                                           "0.002", "--output", scratch("sim.csv").string()}));
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
    const auto history = spinscape::core::readCsv(scratch("sim.csv"));
    const auto t = history.numbers(history.require("t")), p = history.numbers(history.require("p"));
    double smin = INFINITY, smax = -INFINITY, mean = 0.0;
    int n = 0;
    for (std::size_t k = 0; k < t.size(); ++k)
        if (t[k] > 100.0) smin = std::min(smin, p[k]), smax = std::max(smax, p[k]), mean += p[k], ++n;
    mean /= n;
    std::vector<double> up;  // upward crossings of the mean: one per period
    for (std::size_t k = 1; k < t.size(); ++k)
        if (t[k] > 100.0 && p[k - 1] < mean && p[k] >= mean)
            up.push_back(t[k - 1] + (mean - p[k - 1]) / (p[k] - p[k - 1]) * (t[k] - t[k - 1]));
    ASSERT_GE(up.size(), 10u);
    const double simulated_period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
    // Measured: p in [2.840, 152.180] deg/s against [2.803, 152.218], T 0.97937 against 0.97933 s.
    const double amplitude = cmax - cmin;
    EXPECT_NEAR(smin, cmin, 0.005 * amplitude);
    EXPECT_NEAR(smax, cmax, 0.005 * amplitude);
    EXPECT_NEAR(simulated_period, ct, 1e-3 * ct);
}
