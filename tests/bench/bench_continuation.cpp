// Continuation throughput: points per second of one-parameter continuation with eigenvalues
// and event tests (LP, BP, HB located) at every point, Kubicek vs pseudo-arclength near
// folds (points/s and points needed), and two-parameter fold-curve points per second.
// Targets (issue 4): >= 66,000 points/s on ALFLEX 5-state, >= 5,000 on F-111A 8-state,
// >= 1,000 fold-curve points/s.

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <utility>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/core/continuation/CurveIterator.h"
#include "spinscape/core/models/ModelRegistry.h"
#include "spinscape/core/trim/TrimConditions.h"

namespace sc = spinscape::core;
namespace cont = spinscape::core::continuation;
using sc::Vector;

namespace {

/// 5 states with folds and a stable focus: x1' = -(x1^3 + a x1 + lambda) (cusp), coupled
/// one-way into x2..x5 (x4, x5 a damped oscillator). Analytic Jacobian, no allocation.
class FoldRich5 final : public sc::DynamicalSystem {
public:
    FoldRich5() {
        for (const char* s : {"x1", "x2", "x3", "x4", "x5"}) states_.push_back({s, "1", "1"});
        parameters_ = {{"lambda", "1", "1"}, {"a", "1", "1", 1.0, -1.0}};
    }
    std::string name() const override { return "fold-rich-5"; }
    bool hasExactJacobian() const override { return true; }
    void evaluate(sc::ConstVectorRef x, sc::ConstVectorRef p, sc::VectorRef f) const override {
        f[0] = -(x[0] * x[0] * x[0] + p[1] * x[0] + p[0]);
        f[1] = -x[1] + x[0] * x[0];
        f[2] = -2.0 * x[2] + x[0] * x[1];
        f[3] = -0.5 * x[3] - 2.0 * x[4] + x[2];
        f[4] = 2.0 * x[3] - 0.5 * x[4] + 0.1 * x[0];
    }
    void jacobianState(sc::ConstVectorRef x, sc::ConstVectorRef p, sc::MatrixRef J) const override {
        J.setZero();
        J(0, 0) = -(3.0 * x[0] * x[0] + p[1]);
        J(1, 0) = 2.0 * x[0];
        J(1, 1) = -1.0;
        J(2, 0) = x[1];
        J(2, 1) = x[0];
        J(2, 2) = -2.0;
        J(3, 2) = 1.0;
        J(3, 3) = -0.5;
        J(3, 4) = -2.0;
        J(4, 0) = 0.1;
        J(4, 3) = 2.0;
        J(4, 4) = -0.5;
    }
    void jacobianParameter(sc::ConstVectorRef x, sc::ConstVectorRef, Eigen::Index k,
                           sc::VectorRef d) const override {
        d.setZero();
        d[0] = k == 0 ? -1.0 : -x[0];
    }
};

/// Roll coupling, 5 states (p, q, r, alpha, beta) with constant derivatives (the classic
/// inertial-coupling form, cf. BACTM ch. V): quadratic, laterally symmetric in delta_a.
class RollCoupling5 final : public sc::DynamicalSystem {
public:
    RollCoupling5() {
        for (const char* s : {"p", "q", "r", "alpha", "beta"}) states_.push_back({s, "1", "1"});
        parameters_ = {{"delta_a", "rad", "deg", sc::kDegPerRad},
                       {"delta_e", "rad", "deg", sc::kDegPerRad}};
    }
    std::string name() const override { return "roll-coupling-5"; }
    bool hasExactJacobian() const override { return true; }
    void evaluate(sc::ConstVectorRef x, sc::ConstVectorRef u, sc::VectorRef f) const override {
        const double p = x[0], q = x[1], r = x[2], a = x[3], b = x[4];
        f[0] = -i1 * q * r + Lb * b + Lp * p + Lr * r + Lda * u[0];
        f[1] = i2 * p * r + Ma * a + Mq * q + Mde * u[1];
        f[2] = i3 * p * q + Nb * b + Nr * r + Np * p + Nda * u[0];
        f[3] = q - p * b + Za * a + Zde * u[1];
        f[4] = Yb * b + p * a - r;
    }
    void jacobianState(sc::ConstVectorRef x, sc::ConstVectorRef, sc::MatrixRef J) const override {
        const double p = x[0], q = x[1], r = x[2], a = x[3], b = x[4];
        J << Lp, -i1 * r, -i1 * q + Lr, 0, Lb,  //
            i2 * r, Mq, i2 * p, Ma, 0,          //
            i3 * q + Np, i3 * p, Nr, 0, Nb,     //
            -b, 1, 0, Za, -p,                   //
            a, 0, -1, p, Yb;
    }
    void jacobianParameter(sc::ConstVectorRef, sc::ConstVectorRef, Eigen::Index k,
                           sc::VectorRef d) const override {
        d.setZero();
        if (k == 0) {
            d[0] = Lda;
            d[2] = Nda;
        } else {
            d[1] = Mde;
            d[3] = Zde;
        }
    }

private:
    static constexpr double i1 = 1.0, i2 = 0.9, i3 = -0.8;
    static constexpr double Lb = -20, Lp = -2, Lr = 0.5, Lda = 20;
    static constexpr double Ma = -5, Mq = -1, Mde = -5;
    static constexpr double Nb = 4, Nr = -0.5, Np = -0.1, Nda = -1;
    static constexpr double Za = -1, Zde = -0.1, Yb = -0.2;
};

cont::ContinuationOptions benchOptions() {
    cont::ContinuationOptions o;
    o.newton_tolerance = 1e-9;  // as the AUTO reference figure
    o.detection = cont::DetectionLevel::Locate;
    o.store_eigenvalues = true;
    return o;
}

void runBranches(benchmark::State& state, const cont::ContinuationProblem& problem,
                 const cont::ContinuationOptions& options) {
    std::size_t points = 0, specials = 0, newton = 0;
    for (auto _ : state) {
        const cont::Branch b = cont::continueBothDirections(problem, options);
        points += b.points.size();
        specials += b.special_points.size();
        for (const auto& p : b.points) newton += static_cast<std::size_t>(p.newton_iterations);
        benchmark::DoNotOptimize(b.points.data());
    }
    state.counters["points_per_s"] =
        benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsRate);
    const double runs = static_cast<double>(state.iterations());
    state.counters["points_per_branch"] = static_cast<double>(points) / runs;
    state.counters["special_per_branch"] = static_cast<double>(specials) / runs;
    state.counters["newton_per_point"] = static_cast<double>(newton) / static_cast<double>(points);
}

void BM_FoldRich5_PseudoArclength(benchmark::State& state) {
    auto sys = std::make_shared<FoldRich5>();
    Vector p(2), x = Vector::Zero(5);
    p << 0.0, -1.0;
    auto problem = cont::makeProblem(sys, "lambda", p, x, -2.0, 2.0);
    runBranches(state, problem, benchOptions());
}
BENCHMARK(BM_FoldRich5_PseudoArclength)->Unit(benchmark::kMillisecond);

void BM_FoldRich5_Kubicek(benchmark::State& state) {
    auto sys = std::make_shared<FoldRich5>();
    Vector p(2), x = Vector::Zero(5);
    p << 0.0, -1.0;
    auto problem = cont::makeProblem(sys, "lambda", p, x, -2.0, 2.0);
    auto options = benchOptions();
    options.method = cont::ContinuationMethod::Kubicek;
    runBranches(state, problem, options);
}
BENCHMARK(BM_FoldRich5_Kubicek)->Unit(benchmark::kMillisecond);

void BM_RollCoupling5(benchmark::State& state) {
    auto sys = std::make_shared<RollCoupling5>();
    Vector p(2), x = Vector::Zero(5);
    p << 0.0, 0.0;
    auto problem = cont::makeProblem(sys, "delta_a", p, x, -20.0 / sc::kDegPerRad,
                                     20.0 / sc::kDegPerRad);
    auto options = benchOptions();
    options.scaling = cont::ScalingMode::Display;
    options.ds_max = 0.5;
    runBranches(state, problem, options);
}
BENCHMARK(BM_RollCoupling5)->Unit(benchmark::kMillisecond);

/// The built-in ALFLEX model, or null with the benchmark skipped and the reason given.
std::shared_ptr<const sc::DynamicalSystem> alflexOrSkip(benchmark::State& state) {
    try {
        return sc::loadModel("alflex");
    } catch (const std::exception& e) {
        state.SkipWithError(e.what());
        return nullptr;
    }
}

void BM_Alflex5(benchmark::State& state) {
    const auto sys = alflexOrSkip(state);
    if (!sys) return;
    const Eigen::Index k = sys->requireParameterIndex("delta_a");
    Vector p = sys->defaultParameters();
    p[k] = 0.0;
    auto problem = cont::makeProblem(sys, "delta_a", p, sys->defaultState(), -20.0 / sc::kDegPerRad,
                                     20.0 / sc::kDegPerRad);
    auto options = benchOptions();
    options.scaling = cont::ScalingMode::Display;
    options.ds_max = 0.5;
    options.max_steps = 20000;
    runBranches(state, problem, options);
}
BENCHMARK(BM_Alflex5)->Unit(benchmark::kMillisecond);

/// F-111A wind8 (smooth tables), level trim at 20,000 ft (the model's default h) and
/// 500 ft/s, thrust fixed: the elevator branch over the elevator's range.
void BM_F111A_Wind8_Elevator(benchmark::State& state) {
    std::shared_ptr<const sc::DynamicalSystem> sys;
    sc::TrimResult trimmed;
    try {
        sys = sc::loadModel("f111a", "wind8");
        sc::TrimSpec spec;
        spec.condition = sc::TrimCondition::Level;
        spec.V_mps = 500.0 * sc::kMetresPerFoot;
        trimmed = sc::trim(*sys, sys->defaultState(), sys->defaultParameters(), spec);
    } catch (const std::exception& e) {
        state.SkipWithError(e.what());
        return;
    }
    if (!trimmed.converged()) {
        state.SkipWithError("F-111A level trim did not converge");
        return;
    }
    const Eigen::Index k = sys->requireParameterIndex("delta_e");
    const auto& de = sys->parameters()[static_cast<size_t>(k)];
    auto problem = cont::makeProblem(sys, "delta_e", trimmed.p, trimmed.x, de.lower, de.upper);
    auto options = benchOptions();
    options.scaling = cont::ScalingMode::Display;
    options.ds_max = 0.5;
    options.max_steps = 20000;
    runBranches(state, problem, options);
}
BENCHMARK(BM_F111A_Wind8_Elevator)->Unit(benchmark::kMillisecond);

void BM_FoldCurve_FoldRich5(benchmark::State& state) {
    auto sys = std::make_shared<FoldRich5>();
    // Fold of the cusp part at a = -1: x1 = 1/sqrt(3), lambda = -2/(3 sqrt 3).
    const double x1 = 1.0 / std::sqrt(3.0);
    cont::CurveProblem problem;
    problem.system = sys;
    problem.type = cont::CurveType::Fold;
    problem.free_parameters = {0, 1};
    problem.parameters = Vector(2);
    problem.parameters << -(x1 * x1 * x1 - x1), -1.0;
    problem.start_state = Vector::Zero(5);
    problem.start_state[0] = x1;
    problem.parameter_min = {-3.0, -3.0};
    problem.parameter_max = {3.0, 0.5};
    std::size_t points = 0;
    for (auto _ : state) {
        const cont::Curve c = cont::continueCurveBothDirections(problem, benchOptions());
        points += c.points.size();
        benchmark::DoNotOptimize(c.points.data());
    }
    state.counters["points_per_s"] =
        benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsRate);
    state.counters["points_per_curve"] =
        static_cast<double>(points) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_FoldCurve_FoldRich5)->Unit(benchmark::kMillisecond);

/// ALFLEX Hopf curve in (delta_a, delta_e) from a Hopf point of the delta_e = 7 deg aileron
/// branch over delta_e = -7 to 13 deg: it passes both Bogdanov-Takens points of the fold
/// curve (neutral saddles between them). With the old closure <v0, F v> = 0 it crawled at
/// the smallest step near the first BT for all of max_steps (issue 10).
void BM_AlflexHopfCurveThroughBt(benchmark::State& state) {
    const auto sys = alflexOrSkip(state);
    if (!sys) return;
    cont::CurveProblem curve;
    curve.system = sys;
    curve.type = cont::CurveType::Hopf;
    const Eigen::Index da = sys->requireParameterIndex("delta_a"), de = sys->requireParameterIndex("delta_e");
    curve.free_parameters = {da, de};
    curve.parameters = sys->defaultParameters();
    // Near the Hopf point of `continue --free delta_a=-20:20 --set delta_e=7 --start trivial
    // --discover` at delta_a = 2.1634 deg (display units, rounded): the curve's start corrects it.
    curve.parameters[da] = 2.1634 / sc::kDegPerRad;
    curve.parameters[de] = 7.0 / sc::kDegPerRad;
    curve.start_state = Vector(sys->stateCount());
    for (const auto& [name, value] : {std::pair{"alpha", 20.567}, {"beta", -2.3524}, {"p", 131.20}, {"q", 9.6122},
                                      {"r", 50.141}})
        curve.start_state[sys->requireStateIndex(name)] =
            sys->states()[static_cast<std::size_t>(sys->requireStateIndex(name))].fromDisplay(value);
    curve.parameter_min = {-20.0 / sc::kDegPerRad, -7.0 / sc::kDegPerRad};
    curve.parameter_max = {20.0 / sc::kDegPerRad, 13.0 / sc::kDegPerRad};
    auto options = benchOptions();
    options.scaling = cont::ScalingMode::Display;
    options.ds_max = 2.0;
    std::size_t points = 0, bts = 0;
    for (auto _ : state) {
        const cont::Curve c = cont::continueCurveBothDirections(curve, options);
        points += c.points.size();
        bts = 0;
        for (const auto& sp : c.special_points) bts += sp.type == cont::SpecialPointType::BT && sp.converged;
        benchmark::DoNotOptimize(c.points.data());
    }
    state.counters["points_per_curve"] = static_cast<double>(points) / static_cast<double>(state.iterations());
    state.counters["bt_located"] = static_cast<double>(bts);
}
BENCHMARK(BM_AlflexHopfCurveThroughBt)->Unit(benchmark::kMillisecond);

}  // namespace
