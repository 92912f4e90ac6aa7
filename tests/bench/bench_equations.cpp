// Equation models: f and Jacobian per call for the cusp and Hopf normal forms, with the
// file's explicit Jacobian and with Richardson differences (the file minus its "jacobian").

#include <benchmark/benchmark.h>

#include <fstream>

#include "spinscape/core/equations/EquationModel.h"
#include "SpinscapeTestPaths.h"

namespace {

using namespace spinscape::core;

std::filesystem::path normalForm(const std::string& name) {
    return std::filesystem::path(SPINSCAPE_RESOURCE_DIR) / "models" / "normal_forms" /
           (name + ".json");
}

std::unique_ptr<EquationModel> load(const std::string& name, bool explicit_jacobian) {
    std::ifstream in(normalForm(name));
    nlohmann::json doc = nlohmann::json::parse(in);
    if (!explicit_jacobian) doc.erase("jacobian");
    return parseEquationModel(doc, name);
}

// A point away from the special ones, so no branch of muparser's bytecode is trivial.
std::pair<Vector, Vector> point(const DynamicalSystem& sys) {
    Vector x = Vector::LinSpaced(sys.stateCount(), 0.3, 0.7);
    Vector p = Vector::LinSpaced(sys.parameterCount(), -0.4, 0.9);
    return {x, p};
}

void rhs(benchmark::State& state, const std::string& name) {
    const auto model = load(name, true);
    const auto [x, p] = point(*model);
    Vector f(model->stateCount());
    for (auto _ : state) {
        model->evaluate(x, p, f);
        benchmark::DoNotOptimize(f.data());
    }
}

void jacobian(benchmark::State& state, const std::string& name, bool explicit_jacobian) {
    const auto model = load(name, explicit_jacobian);
    const auto [x, p] = point(*model);
    Matrix J(model->stateCount(), model->stateCount());
    for (auto _ : state) {
        model->jacobianState(x, p, J);
        benchmark::DoNotOptimize(J.data());
    }
}

void parameterJacobian(benchmark::State& state, const std::string& name, bool explicit_jacobian) {
    const auto model = load(name, explicit_jacobian);
    const auto [x, p] = point(*model);
    Matrix Jp(model->stateCount(), model->parameterCount());
    for (auto _ : state) {
        model->jacobianParameters(x, p, Jp);
        benchmark::DoNotOptimize(Jp.data());
    }
}

// Hand-written C++ Hopf right-hand side: the floor an expression evaluator is measured against.
void hopfNative(benchmark::State& state) {
    const Vector x = Vector::LinSpaced(2, 0.3, 0.7);
    const Vector p = Vector::LinSpaced(3, -0.4, 0.9);
    Vector f(2);
    for (auto _ : state) {
        benchmark::DoNotOptimize(x.data());
        const double r2 = x[0] * x[0] + x[1] * x[1];
        f[0] = p[0] * x[0] - p[1] * x[1] + p[2] * x[0] * r2;
        f[1] = p[1] * x[0] + p[0] * x[1] + p[2] * x[1] * r2;
        benchmark::DoNotOptimize(f.data());
    }
}

void loadFile(benchmark::State& state, const std::string& name) {
    for (auto _ : state) {
        auto model = loadEquationModel(normalForm(name));
        benchmark::DoNotOptimize(model.get());
    }
}

BENCHMARK_CAPTURE(rhs, cusp, std::string("cusp"));
BENCHMARK_CAPTURE(rhs, hopf, std::string("hopf"));
BENCHMARK(hopfNative);
BENCHMARK_CAPTURE(jacobian, cusp_explicit, std::string("cusp"), true);
BENCHMARK_CAPTURE(jacobian, cusp_richardson, std::string("cusp"), false);
BENCHMARK_CAPTURE(jacobian, hopf_explicit, std::string("hopf"), true);
BENCHMARK_CAPTURE(jacobian, hopf_richardson, std::string("hopf"), false);
BENCHMARK_CAPTURE(parameterJacobian, hopf_explicit, std::string("hopf"), true);
BENCHMARK_CAPTURE(parameterJacobian, hopf_richardson, std::string("hopf"), false);
BENCHMARK_CAPTURE(loadFile, hopf, std::string("hopf"))->Unit(benchmark::kMicrosecond);

}  // namespace
