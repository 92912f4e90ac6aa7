// evaluate() and the Jacobians are const and must give identical results when called from
// several threads at once (basins of attraction run in parallel), including on threads that
// did not load the model and when a thread evaluates more models than its cache holds.

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <thread>

#include "spinscape/core/equations/EquationModel.h"
#include "SpinscapeTestPaths.h"

namespace spinscape::core {
namespace {

std::filesystem::path normalForm(const std::string& name) {
    return std::filesystem::path(SPINSCAPE_RESOURCE_DIR) / "models" / "normal_forms" /
           (name + ".json");
}

struct Sweep {
    std::vector<Vector> f;
    std::vector<Matrix> J;
};

// Evaluates model at `count` points drawn from a fixed seed (the same points in every call).
Sweep sweep(const DynamicalSystem& model, int count) {
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    Sweep out;
    Vector x(model.stateCount()), p(model.parameterCount()), f(model.stateCount());
    Matrix J(model.stateCount(), model.stateCount());
    for (int i = 0; i < count; ++i) {
        for (auto& v : x) v = u(rng);
        for (auto& v : p) v = u(rng);
        model.evaluate(x, p, f);
        model.jacobianState(x, p, J);
        out.f.push_back(f);
        out.J.push_back(J);
    }
    return out;
}

void expectIdentical(const Sweep& a, const Sweep& b) {
    ASSERT_EQ(a.f.size(), b.f.size());
    for (std::size_t i = 0; i < a.f.size(); ++i) {
        ASSERT_EQ(a.f[i], b.f[i]) << "point " << i;  // bitwise: same bytecode, same inputs
        ASSERT_EQ(a.J[i], b.J[i]) << "point " << i;
    }
}

TEST(EquationConcurrency, TwoThreadsGiveIdenticalResults) {
    constexpr int kPoints = 20000;
    const auto hopf = loadEquationModel(normalForm("hopf"));
    // Differenced Jacobian too: its perturbations write into the evaluator's buffer, the
    // part most likely to be corrupted by sharing.
    std::ifstream in(normalForm("bautin"));
    nlohmann::json doc = nlohmann::json::parse(in);
    doc.erase("jacobian");
    const auto bautin = parseEquationModel(doc, "bautin (differenced)");
    const Sweep reference_hopf = sweep(*hopf, kPoints);
    const Sweep reference_bautin = sweep(*bautin, kPoints);
    Sweep a_hopf, a_bautin, b_hopf, b_bautin;
    std::thread a([&] {
        a_hopf = sweep(*hopf, kPoints);
        a_bautin = sweep(*bautin, kPoints);
    });
    std::thread b([&] {
        b_bautin = sweep(*bautin, kPoints);
        b_hopf = sweep(*hopf, kPoints);
    });
    a.join();
    b.join();
    expectIdentical(reference_hopf, a_hopf);
    expectIdentical(reference_hopf, b_hopf);
    expectIdentical(reference_bautin, a_bautin);
    expectIdentical(reference_bautin, b_bautin);
}

TEST(EquationConcurrency, MoreModelsThanCacheSlotsStayCorrect) {
    // 20 models with different constants evaluated round-robin on one thread: evictions
    // and recompilation must never hand one model another's expressions.
    std::vector<std::unique_ptr<EquationModel>> models;
    for (int i = 0; i < 20; ++i) {
        // Built by append: GCC 12 -O3 gives a false -Wrestrict on "literal" + std::string&&.
        std::string name = "generated ";
        name += std::to_string(i);
        nlohmann::json doc = {{"format", "spinscape-model"}, {"version", 1},
                              {"kind", "equations"},         {"name", name},
                              {"states", {{{"name", "x"}}}}, {"constants", {{"c", i}}},
                              {"rhs", {{"x", "c - x"}}}};
        models.push_back(parseEquationModel(doc, name));
    }
    Vector x(1), p(0), f(1);
    x << 0.25;
    for (int round = 0; round < 3; ++round) {
        for (int i = 0; i < 20; ++i) {
            models[static_cast<std::size_t>(i)]->evaluate(x, p, f);
            ASSERT_EQ(f[0], i - 0.25) << "model " << i << " round " << round;
        }
    }
    // A destroyed model's slot must not be picked up by a new one.
    models.erase(models.begin());
    nlohmann::json doc = {{"format", "spinscape-model"}, {"version", 1},
                          {"kind", "equations"},         {"name", "late"},
                          {"states", {{{"name", "x"}}}}, {"rhs", {{"x", "100 + x"}}}};
    const auto late = parseEquationModel(doc, "late");
    late->evaluate(x, p, f);
    EXPECT_EQ(f[0], 100.25);
}

TEST(EquationConcurrency, ModelLoadedOnOneThreadEvaluatesOnAnother) {
    std::unique_ptr<EquationModel> cusp;
    std::thread loader([&] { cusp = loadEquationModel(normalForm("cusp")); });
    loader.join();
    Vector x(1), p(2);
    x << 2.0;
    p << -1.0, 0.5;
    EXPECT_DOUBLE_EQ((*cusp)(x, p)[0], -6.5);
}

}  // namespace
}  // namespace spinscape::core
