// f and exact Jacobian per call of every formulation and interpolation. Targets (issue 3):
// F-111A 8-state smooth tables f < 1 us, Jacobian < 10 us; ALFLEX 5-state Jacobian < 0.5 us.

#include <benchmark/benchmark.h>

#include "spinscape/core/aircraft/AircraftLoader.h"
#include "spinscape/core/models/AircraftFormulations.h"
#include "spinscape/core/models/ModelRegistry.h"

namespace {

using namespace spinscape::core;

std::unique_ptr<DynamicalSystem> f111a(const std::string& formulation, Interpolation interpolation) {
    AircraftLoadOptions o;
    o.interpolation = interpolation;
    return makeAircraftSystem(std::make_shared<AircraftData>(loadAircraftData(builtinModelFile("f111a"), o)),
                              formulation);
}

// A state inside the tables, away from nodes: alpha 23.4 deg, beta 3.3 deg, rolling.
Vector stateFor(const DynamicalSystem& s) {
    Vector x = s.defaultState();
    auto set = [&](const char* n, double v) {
        if (auto i = s.stateIndex(n)) x[*i] = v;
    };
    set("p", 0.8), set("q", 0.1), set("r", 0.2), set("alpha", 0.408), set("beta", 0.057);
    set("theta", 0.2), set("phi", 0.3);
    if (auto i = s.stateIndex("u")) x[*i] = 140.0, x[*s.stateIndex("w")] = 60.0, x[*s.stateIndex("v")] = 8.0;
    return x;
}

void runF(benchmark::State& state, const DynamicalSystem& s) {
    const Vector x = stateFor(s), p = s.defaultParameters();
    Vector f(s.stateCount());
    for (auto _ : state) {
        s.evaluate(x, p, f);
        benchmark::DoNotOptimize(f.data());
    }
}

void runJ(benchmark::State& state, const DynamicalSystem& s) {
    const Vector x = stateFor(s), p = s.defaultParameters();
    Matrix J(s.stateCount(), s.stateCount());
    for (auto _ : state) {
        s.jacobianState(x, p, J);
        benchmark::DoNotOptimize(J.data());
    }
}

void runJp(benchmark::State& state, const DynamicalSystem& s) {
    const Vector x = stateFor(s), p = s.defaultParameters();
    Vector c(s.stateCount());
    for (auto _ : state) {
        s.jacobianParameter(x, p, 0, c);
        benchmark::DoNotOptimize(c.data());
    }
}

#define SPINSCAPE_MODEL_BENCH(NAME, MAKE)                                     \
    void BM_##NAME##_f(benchmark::State& st) { static auto s = MAKE; runF(st, *s); }   \
    void BM_##NAME##_jacobian(benchmark::State& st) { static auto s = MAKE; runJ(st, *s); } \
    BENCHMARK(BM_##NAME##_f);                                                 \
    BENCHMARK(BM_##NAME##_jacobian);

SPINSCAPE_MODEL_BENCH(alflex5, loadModel("alflex", "alflex5"))
SPINSCAPE_MODEL_BENCH(alflex7, loadModel("alflex", "alflex7"))
SPINSCAPE_MODEL_BENCH(f111a_wind8_spline, f111a("wind8", Interpolation::Spline))
SPINSCAPE_MODEL_BENCH(f111a_wind8_linear, f111a("wind8", Interpolation::Linear))
SPINSCAPE_MODEL_BENCH(f111a_wind8_monotone, f111a("wind8", Interpolation::Monotone))
SPINSCAPE_MODEL_BENCH(f111a_wind6_spline, f111a("wind6", Interpolation::Spline))
SPINSCAPE_MODEL_BENCH(f111a_wind5_spline, f111a("wind5", Interpolation::Spline))
SPINSCAPE_MODEL_BENCH(f111a_body12_spline, f111a("body12", Interpolation::Spline))

void BM_f111a_wind8_spline_dfdp(benchmark::State& st) {
    static auto s = f111a("wind8", Interpolation::Spline);
    runJp(st, *s);
}
BENCHMARK(BM_f111a_wind8_spline_dfdp);

void BM_f111a_wind8_differenced_jacobian(benchmark::State& st) {
    // The base-class central differences, for comparison with the automatic Jacobian.
    static auto s = f111a("wind8", Interpolation::Spline);
    const Vector x = stateFor(*s), p = s->defaultParameters();
    Matrix J(8, 8);
    for (auto _ : st) {
        s->DynamicalSystem::jacobianState(x, p, J);
        benchmark::DoNotOptimize(J.data());
    }
}
BENCHMARK(BM_f111a_wind8_differenced_jacobian);

}  // namespace
