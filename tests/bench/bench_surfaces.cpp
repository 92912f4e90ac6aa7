// Equilibrium surfaces and catastrophe maps: a 21-branch ALFLEX surface (delta_a in
// [-20, 20] deg over delta_e in [-7, 13] deg, lifted p) and a 41x41 count grid on the cusp.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "spinscape/core/analysis/CatastropheMap.h"
#include "spinscape/core/analysis/SurfaceBuilder.h"
#include "spinscape/core/equations/EquationModel.h"
#include "spinscape/core/models/ModelRegistry.h"
#include "SpinscapeTestPaths.h"

namespace {

using namespace spinscape::core;
constexpr double kDeg = kPi / 180.0;

void BM_AlflexSurface21Rows(benchmark::State& state) {
    auto sys = std::shared_ptr<const DynamicalSystem>(loadModel("alflex"));
    analysis::SurfaceOptions o;
    o.parameter1 = sys->requireParameterIndex("delta_a");
    o.parameter2 = sys->requireParameterIndex("delta_e");
    o.parameter1_min = -20 * kDeg;
    o.parameter1_max = 20 * kDeg;
    for (int k = 0; k < 21; ++k) o.parameter2_values.push_back((-7.0 + k) * kDeg);
    o.lifted_state = sys->requireStateIndex("p");
    o.parameters = sys->defaultParameters();
    o.parameter1_start = 0.0;
    o.seeds = {sys->defaultState()};
    o.continuation.scaling = continuation::ScalingMode::Display;
    o.continuation.ds = 0.5;
    o.continuation.ds_max = 2.0;
    o.fold_curves = analysis::FoldCurveMethod::Located;
    std::size_t vertices = 0, triangles = 0;
    for (auto _ : state) {
        const auto s = analysis::buildEquilibriumSurface(sys, o);
        vertices = s.vertices.size();
        triangles = s.triangles.size();
        benchmark::DoNotOptimize(triangles);
    }
    state.counters["vertices"] = static_cast<double>(vertices);
    state.counters["triangles"] = static_cast<double>(triangles);
    state.counters["vertices_per_s"] =
        benchmark::Counter(static_cast<double>(vertices), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_AlflexSurface21Rows)->Unit(benchmark::kMillisecond);

void BM_CuspCountGrid41x41(benchmark::State& state) {
    auto cusp = loadEquationModel(std::string(SPINSCAPE_RESOURCE_DIR) + "/models/normal_forms/cusp.json");
    analysis::CountGridOptions o;
    o.parameter1 = 0;
    o.parameter2 = 1;
    o.parameter1_min = -2.0;
    o.parameter1_max = 1.1;
    o.parameter2_min = -1.0;
    o.parameter2_max = 1.0;
    o.steps1 = 41;
    o.steps2 = 41;
    o.parameters = cusp->defaultParameters();
    o.discovery.sampling = analysis::Sampling::Grid;
    o.discovery.grid_points_per_state = 9;
    o.discovery.box_min = Vector::Constant(1, -4.0);
    o.discovery.box_max = Vector::Constant(1, 4.0);
    long solves = 0;
    for (auto _ : state) {
        const auto g = analysis::countEquilibriaGrid(*cusp, o);
        solves = g.newton_solves;
        benchmark::DoNotOptimize(g.counts.sum());
    }
    state.counters["nodes_per_s"] = benchmark::Counter(41.0 * 41.0, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["newton_solves"] = static_cast<double>(solves);
}
BENCHMARK(BM_CuspCountGrid41x41)->Unit(benchmark::kMillisecond);

}  // namespace
