// Limit-cycle continuation (issue 13 performance target): the ALFLEX family from the Hopf
// point at Delta delta_e = 4 deg (delta_a ~ 2.163 deg) to its fold (LPC), NTST = 60,
// NCOL = 4, Floquet multipliers at every orbit. Target: >= 1,000 orbits/s on one core.

#include <benchmark/benchmark.h>

#include <memory>
#include <stdexcept>

#include "spinscape/core/analysis/Discovery.h"
#include "spinscape/core/analysis/EquilibriumSolver.h"
#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/core/cycles/CycleIterator.h"
#include "spinscape/core/models/ModelRegistry.h"

namespace {

using namespace spinscape::core;
constexpr double kDeg = kPi / 180.0;

struct Setup {
    cycles::CycleProblem problem;
    cycles::CycleOptions options;
    cycles::CycleStart start;
};

// The Hopf point of the rolling branch (p ~ 123 deg/s at delta_a = 0), as in
// docs/continuation.md; found once, outside the timing.
const Setup& setup() {
    static const Setup s = [] {
        auto sys = std::shared_ptr<const DynamicalSystem>(loadModel("alflex"));
        Vector p = sys->defaultParameters();
        p[sys->requireParameterIndex("delta_e")] = 7.0 * kDeg;
        p[sys->requireParameterIndex("delta_a")] = 0.0;
        Vector x = Vector::Zero(sys->stateCount());
        x[sys->requireStateIndex("alpha")] = 8.0 * kDeg;
        x[sys->requireStateIndex("p")] = 100.0 * kDeg;
        x = analysis::equilibriumFrom(*sys, x, p).state;  // the steady roll, p ~ 123 deg/s
        continuation::ContinuationOptions co;
        co.scaling = continuation::ScalingMode::Display;
        co.ds = 0.5;
        co.ds_max = 2.0;
        const auto branch = continuation::continueBranch(
            continuation::makeProblem(sys, "delta_a", p, x, 0.0, 5.0 * kDeg), co);
        for (const auto& sp : branch.special_points) {
            if (sp.type != continuation::SpecialPointType::HB) continue;
            Setup out;
            out.problem.system = sys;
            out.problem.free_parameter = sys->requireParameterIndex("delta_a");
            out.problem.parameters = sp.parameters;
            out.problem.parameter_min = 0.0;
            out.problem.parameter_max = 10.0 * kDeg;
            out.options.ntst = 60;
            out.options.ncol = 4;
            out.options.ds = 0.5;
            out.options.ds_max = 5.0;
            out.start = cycles::startAtHopf(out.problem, out.options, sp.state,
                                            sp.parameters[out.problem.free_parameter]);
            return out;
        }
        throw std::runtime_error("no Hopf point on the ALFLEX rolling branch");
    }();
    return s;
}

void BM_AlflexCycleFamilyToFold(benchmark::State& state) {
    const Setup& s = setup();
    std::size_t orbits = 0;
    for (auto _ : state) {
        cycles::CycleIterator it(s.problem, s.options, s.start);
        bool fold = false;
        while (!it.finished() && !fold) {
            const cycles::CycleStepOutcome out = it.step();
            for (std::size_t k = 0; k < out.new_special_points; ++k) {
                const auto& sps = it.family().special_points;
                fold = fold || sps[sps.size() - 1 - k].type == cycles::CycleEventType::LPC;
            }
        }
        if (!fold) state.SkipWithError("the family ended without a fold");
        orbits = it.family().orbits.size();
        benchmark::DoNotOptimize(orbits);
    }
    state.counters["orbits"] = static_cast<double>(orbits);
    state.counters["orbits_per_s"] =
        benchmark::Counter(static_cast<double>(orbits) * static_cast<double>(state.iterations()),
                           benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AlflexCycleFamilyToFold)->Unit(benchmark::kMillisecond);

}  // namespace
