// F-111A aerodynamic coefficient evaluation per call: the full body-axis set (Cx..Cn, 22
// tables, Warley eqs B-18..B-23) for linear, spline and monotone interpolation, with and
// without the analytic gradient. Target (issue 3): smooth tables well under 1 us per call,
// so the 8-state f stays < 1 us and its Jacobian < 10 us.

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "spinscape/core/aircraft/AircraftLoader.h"
#include "spinscape/core/aircraft/DirectionalStability.h"

namespace sc = spinscape::core;

namespace {

struct Fixture {
    sc::AircraftData aircraft;
    std::vector<sc::AeroState> states;
    std::vector<sc::Controls> controls;
};

/// 256 random states inside the tables, so branch prediction and caches see a spread.
const Fixture& fixture(sc::Interpolation interpolation) {
    static Fixture f[3];
    Fixture& x = f[static_cast<int>(interpolation)];
    if (x.states.empty()) {
        sc::AircraftLoadOptions o;
        o.interpolation = interpolation;
        x.aircraft = sc::loadAircraftData(sc::builtinModelFile("f111a"), o);
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> ua(-10, 90), ub(-40, 40), ur(-0.5, 0.5), ud(-20, 10);
        for (int i = 0; i < 256; ++i) {
            sc::AeroState s;
            s.alpha_rad = ua(rng) / sc::kDegPerRad;
            s.beta_rad = ub(rng) / sc::kDegPerRad;
            s.p_radps = ur(rng);
            s.q_radps = ur(rng);
            s.r_radps = ur(rng);
            s.V_mps = 150;
            sc::Controls u;
            u.delta_e_rad = ud(rng) / sc::kDegPerRad;
            u.delta_a_rad = ud(rng) / sc::kDegPerRad;
            u.delta_r_rad = ud(rng) / sc::kDegPerRad;
            x.states.push_back(s);
            x.controls.push_back(u);
        }
    }
    return x;
}

void coefficients(benchmark::State& state, sc::Interpolation interpolation) {
    const Fixture& f = fixture(interpolation);
    size_t i = 0;
    for (auto _ : state) {
        const auto c = f.aircraft.aerodynamics->coefficients(f.states[i & 255], f.controls[i & 255], f.aircraft.geometry);
        benchmark::DoNotOptimize(c);
        ++i;
    }
}

void coefficientsWithGradient(benchmark::State& state, sc::Interpolation interpolation) {
    const Fixture& f = fixture(interpolation);
    sc::AeroCoefficientGradient g;
    size_t i = 0;
    for (auto _ : state) {
        const auto c = f.aircraft.aerodynamics->coefficientsWithGradient(f.states[i & 255], f.controls[i & 255],
                                                                         f.aircraft.geometry, g);
        benchmark::DoNotOptimize(c);
        benchmark::DoNotOptimize(g.d.data());
        ++i;
    }
}

void flags(benchmark::State& state) {
    const Fixture& f = fixture(sc::Interpolation::Spline);
    size_t i = 0;
    for (auto _ : state) {
        const auto fl = f.aircraft.aerodynamics->flags(f.states[i & 255], f.controls[i & 255]);
        benchmark::DoNotOptimize(fl.outside_table);
        ++i;
    }
}

void load(benchmark::State& state) {
    for (auto _ : state) {
        auto a = sc::loadAircraftData(sc::builtinModelFile("f111a"));
        benchmark::DoNotOptimize(a.aerodynamics);
    }
}

}  // namespace

BENCHMARK_CAPTURE(coefficients, linear, sc::Interpolation::Linear);
BENCHMARK_CAPTURE(coefficients, spline, sc::Interpolation::Spline);
BENCHMARK_CAPTURE(coefficients, monotone, sc::Interpolation::Monotone);
BENCHMARK_CAPTURE(coefficientsWithGradient, linear, sc::Interpolation::Linear);
BENCHMARK_CAPTURE(coefficientsWithGradient, spline, sc::Interpolation::Spline);
BENCHMARK_CAPTURE(coefficientsWithGradient, monotone, sc::Interpolation::Monotone);
BENCHMARK(flags);
BENCHMARK(load)->Unit(benchmark::kMillisecond);
