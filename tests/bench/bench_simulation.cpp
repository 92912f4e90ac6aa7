// Simulation throughput: the F-111A 12-state (body12) 60 s run at RK4 dt = 0.01 (target
// < 5 ms, i.e. > 10,000 x real time) with events and history every step, every 0.1 s or
// none, the integrator alone, the adaptive DP54 on the same run, and a 200 x 200 basin grid
// of 30 s ALFLEX runs on 2 threads (one iteration: it is long).
#include <benchmark/benchmark.h>

#include "spinscape/core/models/ModelRegistry.h"
#include "spinscape/core/simulation/Basin.h"
#include "spinscape/core/simulation/Simulator.h"
#include "spinscape/core/trim/TrimConditions.h"
#include "spinscape/core/models/StateConversion.h"

using namespace spinscape::core;

namespace {
struct F111Start {
    std::unique_ptr<DynamicalSystem> body;
    Vector x, p;
};

/// Level trim at 20,000 ft, 500 ft/s on wind8, converted to body12.
const F111Start& f111Start() {
    static F111Start s = [] {
        F111Start r;
        auto wind = loadModel("f111a", "wind8");
        Vector x = wind->defaultState(), p = wind->defaultParameters();
        x[*wind->stateIndex("V")] = 500.0 * kMetresPerFoot;
        p[*wind->parameterIndex("h")] = 20000.0 * kMetresPerFoot;
        TrimSpec spec;
        spec.condition = TrimCondition::Level;
        spec.V_mps = 500.0 * kMetresPerFoot;
        const TrimResult t = trim(*wind, x, p, spec);
        r.body = loadModel("f111a", "body12");
        r.x = windToBodyState(t.x, 0.0, 0.0, 0.0, 20000.0 * kMetresPerFoot);
        r.p = r.body->defaultParameters();
        for (Eigen::Index k = 0; k < r.p.size(); ++k)
            if (auto i = wind->parameterIndex(r.body->parameters()[k].name)) r.p[k] = t.p[*i];
        r.x[*r.body->stateIndex("q")] += 0.01;  // a small disturbance so the run is not trivial
        return r;
    }();
    return s;
}

void runF111(benchmark::State& state, IntegratorKind kind, bool history, double output_interval = 0.01) {
    const F111Start& s = f111Start();
    ControlledSystem rhs(*s.body, s.p, {});
    SimulationOptions o;
    o.duration = 60.0;
    o.integrator.kind = kind;
    o.integrator.dt = 0.01;
    o.integrator.rtol = 1e-6;
    o.integrator.atol = 1e-8;
    o.output_interval = output_interval;
    o.record_history = history;
    o.events.heading_change = 0.0;
    o.events.outside_table = false;
    Simulator sim(rhs, o);
    long evaluations = 0;
    for (auto _ : state) {
        SimulationResult r = sim.run(s.x);
        evaluations = r.evaluations;
        benchmark::DoNotOptimize(r.x_end.data());
    }
    state.counters["rhs_evals"] = static_cast<double>(evaluations);
}

/// The integrator alone on the bare system (no outputs, no events): the floor.
void BM_F111Body12_RK4_IntegratorOnly(benchmark::State& state) {
    const F111Start& s = f111Start();
    ControlledSystem rhs(*s.body, s.p, {});
    IntegratorOptions o;
    o.dt = 0.01;
    Vector z0 = rhs.initialState(0.0, s.x), z1;
    for (auto _ : state) {
        integrateTo(rhs, o, 0.0, z0, 60.0, z1);
        benchmark::DoNotOptimize(z1.data());
    }
}

void BM_F111Body12_60s_RK4(benchmark::State& state) { runF111(state, IntegratorKind::RungeKutta4, true); }
/// History every 0.1 s (the scenarios' and Warley's print interval).
void BM_F111Body12_60s_RK4_Output0p1(benchmark::State& state) {
    runF111(state, IntegratorKind::RungeKutta4, true, 0.1);
}
void BM_F111Body12_60s_RK4_NoHistory(benchmark::State& state) {
    runF111(state, IntegratorKind::RungeKutta4, false);
}
void BM_F111Body12_60s_DP54(benchmark::State& state) {
    runF111(state, IntegratorKind::DormandPrince54, true);
}

void BM_AlflexBasin200x200_30s_2threads(benchmark::State& state) {
    auto sys = loadModel("alflex", "alflex5");
    BasinJob job;
    job.model = "alflex";
    job.x0 = sys->defaultState();
    job.parameters = sys->defaultParameters();
    job.parameters[*sys->parameterIndex("delta_e")] = 7.0 / kDegPerRad;
    job.x_axis = {"p", -300.0, 300.0, 200};
    job.y_axis = {"r", -100.0, 100.0, 200};
    job.duration = 30.0;
    job.integrator.dt = 0.01;
    job.output_interval = 0.1;
    for (auto _ : state) {
        BasinResult r = runBasin(*sys, job, 2);
        benchmark::DoNotOptimize(r.cells.data());
        state.counters["cells_per_s"] = static_cast<double>(r.cells.size()) / r.seconds;
    }
}
}  // namespace

BENCHMARK(BM_F111Body12_RK4_IntegratorOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_F111Body12_60s_RK4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_F111Body12_60s_RK4_Output0p1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_F111Body12_60s_RK4_NoHistory)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_F111Body12_60s_DP54)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AlflexBasin200x200_30s_2threads)->Unit(benchmark::kSecond)->Iterations(1);
