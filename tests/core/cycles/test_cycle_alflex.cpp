// The ALFLEX roll cycles (seed 002 sec. 3): the family born at the supercritical Hopf point
// of the rolling branch at Delta delta_e = 4 deg (delta_a = 2.163 deg, docs/continuation.md)
// against simulations at fixed controls from the rolling equilibrium at delta_a = 0 (the
// alflex_roll_jump scenario's aileron steps, docs/simulation.md).

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "CycleTestSupport.h"
#include "spinscape/core/analysis/Discovery.h"
#include "spinscape/core/analysis/EquilibriumSolver.h"
#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/core/cycles/CycleIterator.h"

namespace spinscape::core::cycles {
namespace {

constexpr double kDeg = kPi / 180.0;

struct Roll {
    std::shared_ptr<const DynamicalSystem> sys;
    Vector p;            ///< delta_e = 7 deg, delta_a = 0
    Vector equilibrium;  ///< the steady roll at delta_a = 0
    continuation::SpecialPoint hopf;
};

const Roll& roll() {
    static const Roll r = [] {
        Roll out;
        out.sys = test::model("alflex");
        out.p = out.sys->defaultParameters();
        out.p[out.sys->requireParameterIndex("delta_e")] = 7.0 * kDeg;
        out.p[out.sys->requireParameterIndex("delta_a")] = 0.0;
        Vector x = Vector::Zero(out.sys->stateCount());
        x[out.sys->requireStateIndex("alpha")] = 8.0 * kDeg;
        x[out.sys->requireStateIndex("p")] = 100.0 * kDeg;
        x = analysis::equilibriumFrom(*out.sys, x, out.p).state;  // p = 123.2 deg/s
        continuation::ContinuationOptions co;
        co.scaling = continuation::ScalingMode::Display;
        co.ds = 0.5;
        co.ds_max = 2.0;
        const auto branch = continuation::continueBranch(
            continuation::makeProblem(out.sys, "delta_a", out.p, x, 0.0, 5.0 * kDeg), co);
        out.equilibrium = branch.points.at(branch.start_index).state;
        for (const auto& sp : branch.special_points) {
            if (sp.type == continuation::SpecialPointType::HB) {
                out.hopf = sp;
                break;
            }
        }
        return out;
    }();
    return r;
}

CycleOptions alflexOptions() {
    CycleOptions o;
    o.ntst = 60;
    o.ncol = 4;
    o.ds = 0.5;
    o.ds_max = 5.0;
    return o;
}

const CycleFamily& family() {
    static const CycleFamily f = [] {
        const Roll& r = roll();
        CycleProblem problem =
            test::problemFor(r.sys, "delta_a", r.hopf.parameters, 0.0, 10.0 * kDeg);
        const CycleOptions o = alflexOptions();
        return continueCycles(
            problem, o,
            startAtHopf(problem, o, r.hopf.state, r.hopf.parameters[problem.free_parameter]));
    }();
    return f;
}

TEST(AlflexCycles, FamilyFromTheHopfPointAtDeltaDeltaE4) {
    const Roll& r = roll();
    ASSERT_EQ(r.hopf.type, continuation::SpecialPointType::HB);
    const Eigen::Index ia = r.sys->requireParameterIndex("delta_a");
    const Eigen::Index ip = r.sys->requireStateIndex("p");
    EXPECT_NEAR(r.hopf.parameters[ia] / kDeg, 2.163, 0.005);
    const CycleFamily& f = family();
    std::cout << "ALFLEX cycles from HB delta_a = " << r.hopf.parameters[ia] / kDeg
              << " deg: " << f.orbits.size() << " orbits, stop " << toString(f.stop) << " "
              << f.stop_detail << "\n";
    for (std::size_t i = 0; i < f.orbits.size();
         i += std::max<std::size_t>(1, f.orbits.size() / 25)) {
        const CycleOrbit& o = f.orbits[i];
        std::cout << "  delta_a " << o.parameter() / kDeg << " T " << o.period() << " p "
                  << o.state_min[ip] / kDeg << ".." << o.state_max[ip] / kDeg << " "
                  << o.stability.label << " |mu1| " << std::abs(o.multipliers[1]) << " trivial "
                  << o.trivial_error << "\n";
    }
    for (const auto& sp : f.special_points) {
        std::cout << "  " << label(sp.type) << " delta_a " << sp.orbit.parameter() / kDeg << " T "
                  << sp.orbit.period() << " p " << sp.orbit.state_min[ip] / kDeg << ".."
                  << sp.orbit.state_max[ip] / kDeg << (sp.converged ? "" : " (not located)")
                  << "\n";
    }
    ASSERT_GT(f.orbits.size(), 5u);
    // The trivial multiplier is 1 to ~1e-9 of the largest multiplier (the condensed
    // monodromy's relative accuracy); at the fold a second multiplier meets it (a Jordan
    // block: errors grow like the square root of the perturbation); near the homoclinic end
    // (T > 10 T_Hopf, multipliers 1e8 .. 1e13) it is lost.
    for (std::size_t i = 1; i < f.orbits.size(); ++i) {
        const CycleOrbit& o = f.orbits[i];
        if (o.period() > 10.0 * f.orbits[0].period()) break;
        const bool double_one = std::abs(o.multipliers[1] - 1.0) < 0.1;
        EXPECT_LT(o.trivial_error, double_one ? 1e-6 : 1e-9 * (1.0 + std::abs(o.multipliers[1])))
            << i;
    }
    // Supercritical (l1 < 0): the small cycles lie past the Hopf point and attract.
    EXPECT_LT(r.hopf.lyapunov, 0.0);
    EXPECT_GT(f.orbits[3].parameter(), r.hopf.parameters[ia]);
    EXPECT_EQ(f.orbits[3].stability.label, "S");
}

}  // namespace
}  // namespace spinscape::core::cycles

namespace spinscape::core::cycles {
namespace {

/// The computed cycle at exactly delta_a (the family's end orbit at that bound).
CycleOrbit cycleAt(double delta_a_deg) {
    const Roll& r = roll();
    CycleProblem problem =
        test::problemFor(r.sys, "delta_a", r.hopf.parameters, 0.0, delta_a_deg * kDeg);
    const CycleOptions o = alflexOptions();
    const CycleFamily f = continueCycles(
        problem, o,
        startAtHopf(problem, o, r.hopf.state, r.hopf.parameters[problem.free_parameter]));
    EXPECT_EQ(f.stop, CycleStopReason::BoundReached);
    return f.orbits.back();
}

struct SimulatedRun {
    double p_min, p_max;  ///< over the last 10 s [rad/s]
    Vector final;
};

/// The aileron step of alflex_roll_jump: from the steady roll at delta_a = 0, controls held.
SimulatedRun simulate(double delta_a_deg, double duration) {
    const Roll& r = roll();
    Vector p = r.p;
    p[r.sys->requireParameterIndex("delta_a")] = delta_a_deg * kDeg;
    const Eigen::Index ip = r.sys->requireStateIndex("p");
    Vector x = test::rk4(*r.sys, p, r.equilibrium, duration - 10.0, 0.005);
    SimulatedRun run{x[ip], x[ip], x};
    for (int k = 0; k < 2000; ++k) {
        x = test::rk4(*r.sys, p, x, 0.005, 0.005);
        run.p_min = std::min(run.p_min, x[ip]);
        run.p_max = std::max(run.p_max, x[ip]);
    }
    run.final = x;
    return run;
}

// Below the fold of cycles the step settles on the computed stable cycle.
TEST(AlflexCycles, SimulatedSteadyOscillationsLieOnTheComputedStableCycles) {
    const Roll& r = roll();
    const Eigen::Index ip = r.sys->requireStateIndex("p");
    const Vector scale = analysis::displayScale(*r.sys);
    const CollocationBasis basis(alflexOptions().ncol);
    for (double delta_a : {2.5, 3.0}) {
        const CycleOrbit c = cycleAt(delta_a);
        ASSERT_EQ(c.stability.label, "S") << delta_a;
        // 400 s: the slowest multiplier (~0.94 per period of ~2 s) has decayed to < 1e-5.
        const SimulatedRun s = simulate(delta_a, 400.0);
        std::cout << "delta_a " << delta_a << " deg: computed p " << c.state_min[ip] / kDeg << ".."
                  << c.state_max[ip] / kDeg << ", simulated " << s.p_min / kDeg << ".."
                  << s.p_max / kDeg << " deg/s (T " << c.period() << " s)\n";
        EXPECT_NEAR(s.p_min, c.state_min[ip], 0.1 * kDeg);
        EXPECT_NEAR(s.p_max, c.state_max[ip], 0.1 * kDeg);
        double distance = 1e9;
        for (int k = 0; k < 4000; ++k) {
            const Vector y = c.orbit.at(basis, k / 4000.0);
            distance = std::min(distance, (y - s.final).cwiseQuotient(scale).norm());
        }
        EXPECT_LT(distance, 0.1) << "display units from the computed cycle";
    }
}

// A step just past the fold of cycles leaves the rolling branch: the roll reverses.
TEST(AlflexCycles, AStepPastTheCycleFoldJumps) {
    const CycleFamily& f = family();
    const CycleSpecialPoint* lpc = nullptr;
    for (const auto& sp : f.special_points)
        if (sp.type == CycleEventType::LPC && !lpc) lpc = &sp;
    ASSERT_NE(lpc, nullptr);
    const double fold = lpc->orbit.parameter() / kDeg;
    std::cout << "ALFLEX fold of cycles at delta_a = " << fold << " deg (T " << lpc->orbit.period()
              << " s)\n";
    EXPECT_GT(fold, 3.0);  // the simulations: a cycle at 3 deg, a jump at 4 deg
    EXPECT_LT(fold, 4.0);
    const Eigen::Index ip = roll().sys->requireStateIndex("p");
    const SimulatedRun below = simulate(fold - 0.1, 200.0);
    const SimulatedRun above = simulate(fold + 0.1, 200.0);
    std::cout << "  step to fold - 0.1: p " << below.p_min / kDeg << ".." << below.p_max / kDeg
              << "; fold + 0.1: p " << above.p_min / kDeg << ".." << above.p_max / kDeg
              << " deg/s\n";
    EXPECT_GT(below.p_min, 0.0);
    EXPECT_LT(above.final[ip], 0.0);
}

}  // namespace
}  // namespace spinscape::core::cycles
