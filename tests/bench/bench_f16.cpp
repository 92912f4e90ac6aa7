// F-16 (NASA TP-1538) per-call costs: the aerodynamic build-up (linear = NASA/DAVE-ML,
// spline), with and without the analytic gradient, and the wind8 right-hand side f and its
// state Jacobian at random states inside the tables.

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "spinscape/core/Variable.h"
#include "spinscape/core/aircraft/AircraftLoader.h"
#include "spinscape/core/aircraft/F16Aerodynamics.h"
#include "spinscape/core/models/AircraftFormulations.h"

namespace sc = spinscape::core;

namespace {

struct Fixture {
    std::shared_ptr<sc::AircraftData> aircraft;
    std::vector<sc::AeroState> states;
    std::vector<sc::Controls> controls;
};

const Fixture& fixture(sc::Interpolation interpolation) {
    static Fixture f[3];
    Fixture& x = f[static_cast<int>(interpolation)];
    if (x.states.empty()) {
        sc::registerF16Aerodynamics();
        sc::AircraftLoadOptions o;
        o.interpolation = interpolation;
        x.aircraft = std::make_shared<sc::AircraftData>(sc::loadAircraftData(sc::builtinModelFile("f16"), o));
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> ua(-10, 45), ub(-30, 30), ur(-0.5, 0.5), ud(-20, 20);
        for (int i = 0; i < 256; ++i) {
            sc::AeroState s;
            s.alpha_rad = ua(rng) / sc::kDegPerRad;
            s.beta_rad = ub(rng) / sc::kDegPerRad;
            s.p_radps = ur(rng), s.q_radps = ur(rng), s.r_radps = ur(rng);
            s.V_mps = 120;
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

void coefficients(benchmark::State& state, sc::Interpolation ip) {
    const Fixture& f = fixture(ip);
    size_t i = 0;
    for (auto _ : state) {
        const auto c = f.aircraft->aerodynamics->coefficients(f.states[i & 255], f.controls[i & 255], f.aircraft->geometry);
        benchmark::DoNotOptimize(c);
        ++i;
    }
}

void coefficientsWithGradient(benchmark::State& state, sc::Interpolation ip) {
    const Fixture& f = fixture(ip);
    sc::AeroCoefficientGradient g;
    size_t i = 0;
    for (auto _ : state) {
        const auto c = f.aircraft->aerodynamics->coefficientsWithGradient(f.states[i & 255], f.controls[i & 255],
                                                                          f.aircraft->geometry, g);
        benchmark::DoNotOptimize(c);
        benchmark::DoNotOptimize(g);
        ++i;
    }
}

struct SystemFixture {
    std::unique_ptr<sc::DynamicalSystem> sys;
    std::vector<sc::Vector> xs;
    sc::Vector p;
};

const SystemFixture& wind8() {
    static SystemFixture s;
    if (!s.sys) {
        const Fixture& f = fixture(sc::Interpolation::Linear);
        s.sys = sc::makeAircraftSystem(f.aircraft, "wind8");
        s.p = s.sys->defaultParameters();
        for (int i = 0; i < 256; ++i) {
            sc::Vector x = s.sys->defaultState();
            x[s.sys->requireStateIndex("alpha")] = f.states[static_cast<size_t>(i)].alpha_rad;
            x[s.sys->requireStateIndex("beta")] = f.states[static_cast<size_t>(i)].beta_rad;
            x[s.sys->requireStateIndex("p")] = f.states[static_cast<size_t>(i)].p_radps;
            x[s.sys->requireStateIndex("q")] = f.states[static_cast<size_t>(i)].q_radps;
            x[s.sys->requireStateIndex("r")] = f.states[static_cast<size_t>(i)].r_radps;
            s.xs.push_back(x);
        }
    }
    return s;
}

void BM_F16Wind8F(benchmark::State& state) {
    const SystemFixture& s = wind8();
    sc::Vector fx(s.sys->stateCount());
    size_t i = 0;
    for (auto _ : state) {
        s.sys->evaluate(s.xs[i & 255], s.p, fx);
        benchmark::DoNotOptimize(fx.data());
        ++i;
    }
}

void BM_F16Wind8Jacobian(benchmark::State& state) {
    const SystemFixture& s = wind8();
    sc::Matrix J(s.sys->stateCount(), s.sys->stateCount());
    size_t i = 0;
    for (auto _ : state) {
        s.sys->jacobianState(s.xs[i & 255], s.p, J);
        benchmark::DoNotOptimize(J.data());
        ++i;
    }
}

}  // namespace

BENCHMARK_CAPTURE(coefficients, linear, sc::Interpolation::Linear);
BENCHMARK_CAPTURE(coefficients, spline, sc::Interpolation::Spline);
BENCHMARK_CAPTURE(coefficientsWithGradient, linear, sc::Interpolation::Linear);
BENCHMARK_CAPTURE(coefficientsWithGradient, spline, sc::Interpolation::Spline);
BENCHMARK(BM_F16Wind8F);
BENCHMARK(BM_F16Wind8Jacobian);
