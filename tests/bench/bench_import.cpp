// Imported models against the same model in Spinscape's own format (issue 15's target:
// within 1.5x, f and Jacobian): the NASA F-16 built in (resources/models/f16) and re-expressed
// as JSBSim (f16_jsbsim) and DAVE-ML (f16_daveml): aerodynamic coefficients with and without
// the gradient, and the wind8 right-hand side and state Jacobian, at the same random states.

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "spinscape/core/Variable.h"
#include "spinscape/core/aircraft/AircraftLoader.h"
#include "spinscape/core/aircraft/F16Aerodynamics.h"
#include "spinscape/core/import/DavemlAerodynamics.h"
#include "spinscape/core/io/ResourceDir.h"
#include "spinscape/core/import/JsbsimImporter.h"
#include "spinscape/core/models/AircraftFormulations.h"

namespace sc = spinscape::core;

namespace {

enum Model { kBuiltin = 0, kJsbsim, kDaveml };

struct Fixture {
    std::shared_ptr<sc::AircraftData> aircraft;
    std::unique_ptr<sc::DynamicalSystem> wind8;
    std::vector<sc::AeroState> states;
    std::vector<sc::Controls> controls;
    std::vector<sc::Vector> xs;
    sc::Vector p;
};

std::shared_ptr<sc::AircraftData> load(Model m) {
    const auto dir = sc::resourceDir() / "models";
    sc::registerF16Aerodynamics();
    sc::registerDavemlAerodynamics();
    if (m == kBuiltin) return std::make_shared<sc::AircraftData>(sc::loadAircraftData(sc::builtinModelFile("f16")));
    if (m == kJsbsim) return std::make_shared<sc::AircraftData>(sc::importJsbsim(dir / "f16_jsbsim" / "f16_jsbsim.xml"));
    return std::make_shared<sc::AircraftData>(sc::loadAircraftData(dir / "f16_daveml" / "f16.json"));
}

const Fixture& fixture(Model m) {
    static Fixture f[3];
    Fixture& x = f[m];
    if (x.states.empty()) {
        x.aircraft = load(m);
        x.wind8 = sc::makeAircraftSystem(x.aircraft, "wind8");
        x.p = x.wind8->defaultParameters();
        std::mt19937 rng(5);  // the same states for every model
        std::uniform_real_distribution<double> ua(-10, 45), ub(-30, 30), ur(-0.5, 0.5), ud(-20, 20);
        for (int i = 0; i < 256; ++i) {
            sc::AeroState s;
            s.alpha_rad = ua(rng) / sc::kDegPerRad, s.beta_rad = ub(rng) / sc::kDegPerRad;
            s.p_radps = ur(rng), s.q_radps = ur(rng), s.r_radps = ur(rng), s.V_mps = 120;
            sc::Controls u;
            u.delta_e_rad = ud(rng) / sc::kDegPerRad, u.delta_a_rad = ud(rng) / sc::kDegPerRad;
            u.delta_r_rad = ud(rng) / sc::kDegPerRad;
            x.states.push_back(s);
            x.controls.push_back(u);
            sc::Vector xv = x.wind8->defaultState();
            xv[x.wind8->requireStateIndex("alpha")] = s.alpha_rad, xv[x.wind8->requireStateIndex("beta")] = s.beta_rad;
            xv[x.wind8->requireStateIndex("p")] = s.p_radps, xv[x.wind8->requireStateIndex("q")] = s.q_radps;
            xv[x.wind8->requireStateIndex("r")] = s.r_radps;
            x.xs.push_back(xv);
        }
    }
    return x;
}

void coefficients(benchmark::State& state, Model m) {
    const Fixture& f = fixture(m);
    size_t i = 0;
    for (auto _ : state) {
        const auto c = f.aircraft->aerodynamics->coefficients(f.states[i & 255], f.controls[i & 255], f.aircraft->geometry);
        benchmark::DoNotOptimize(c);
        ++i;
    }
}

void coefficientsWithGradient(benchmark::State& state, Model m) {
    const Fixture& f = fixture(m);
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

void wind8F(benchmark::State& state, Model m) {
    const Fixture& f = fixture(m);
    sc::Vector fx(f.wind8->stateCount());
    size_t i = 0;
    for (auto _ : state) {
        f.wind8->evaluate(f.xs[i & 255], f.p, fx);
        benchmark::DoNotOptimize(fx.data());
        ++i;
    }
}

void wind8Jacobian(benchmark::State& state, Model m) {
    const Fixture& f = fixture(m);
    sc::Matrix J(f.wind8->stateCount(), f.wind8->stateCount());
    size_t i = 0;
    for (auto _ : state) {
        f.wind8->jacobianState(f.xs[i & 255], f.p, J);
        benchmark::DoNotOptimize(J.data());
        ++i;
    }
}

void load(benchmark::State& state, Model m) {
    for (auto _ : state) benchmark::DoNotOptimize(load(m));
}

}  // namespace

BENCHMARK_CAPTURE(coefficients, builtin, kBuiltin);
BENCHMARK_CAPTURE(coefficients, jsbsim, kJsbsim);
BENCHMARK_CAPTURE(coefficients, daveml, kDaveml);
BENCHMARK_CAPTURE(coefficientsWithGradient, builtin, kBuiltin);
BENCHMARK_CAPTURE(coefficientsWithGradient, jsbsim, kJsbsim);
BENCHMARK_CAPTURE(coefficientsWithGradient, daveml, kDaveml);
BENCHMARK_CAPTURE(wind8F, builtin, kBuiltin);
BENCHMARK_CAPTURE(wind8F, jsbsim, kJsbsim);
BENCHMARK_CAPTURE(wind8F, daveml, kDaveml);
BENCHMARK_CAPTURE(wind8Jacobian, builtin, kBuiltin);
BENCHMARK_CAPTURE(wind8Jacobian, jsbsim, kJsbsim);
BENCHMARK_CAPTURE(wind8Jacobian, daveml, kDaveml);
BENCHMARK_CAPTURE(load, builtin, kBuiltin)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, jsbsim, kJsbsim)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, daveml, kDaveml)->Unit(benchmark::kMillisecond);
