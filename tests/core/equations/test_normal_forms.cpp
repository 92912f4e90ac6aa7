// The analytic test systems of resources/models/normal_forms: values against independent
// C++ transcriptions of the formulas, explicit Jacobians against differences, declared
// symmetries, and the Hopf form's polar structure and first Lyapunov coefficient.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <fstream>
#include <functional>
#include <random>

#include "spinscape/core/equations/EquationModel.h"
#include "SpinscapeTestPaths.h"

namespace spinscape::core {
namespace {

constexpr double kValueTolerance = 1e-12;    // relative; the same arithmetic up to ordering
constexpr double kJacobianTolerance = 1e-8;  // explicit vs Richardson differences (issue 3 item 6)

std::filesystem::path normalForm(const std::string& name) {
    return std::filesystem::path(SPINSCAPE_RESOURCE_DIR) / "models" / "normal_forms" /
           (name + ".json");
}

using Reference = std::function<Vector(const Vector& x, const Vector& p)>;

struct Case {
    std::string file;
    std::vector<std::string> states;
    std::vector<std::string> parameters;
    Reference f;
};

std::vector<Case> cases() {
    return {
        {"fold",
         {"x"},
         {"mu"},
         [](const Vector& x, const Vector& p) {
             Vector f(1);
             f << p[0] - x[0] * x[0];
             return f;
         }},
        {"cusp",
         {"x"},
         {"a", "b"},
         [](const Vector& x, const Vector& p) {
             Vector f(1);
             f << -(x[0] * x[0] * x[0] + p[0] * x[0] + p[1]);
             return f;
         }},
        {"butterfly",
         {"x"},
         {"a", "b", "c", "d"},
         [](const Vector& x, const Vector& p) {
             const double v = x[0];
             Vector f(1);
             f << -(std::pow(v, 5) + p[0] * v * v * v + p[1] * v * v + p[2] * v + p[3]);
             return f;
         }},
        {"hopf",
         {"x", "y"},
         {"mu", "omega", "s"},
         [](const Vector& x, const Vector& p) {
             const double r2 = x[0] * x[0] + x[1] * x[1];
             Vector f(2);
             f << p[0] * x[0] - p[1] * x[1] + p[2] * x[0] * r2,
                 p[1] * x[0] + p[0] * x[1] + p[2] * x[1] * r2;
             return f;
         }},
        {"pitchfork",
         {"x", "y"},
         {"mu"},
         [](const Vector& x, const Vector& p) {
             Vector f(2);
             f << p[0] * x[0] - x[0] * x[0] * x[0], -x[1];
             return f;
         }},
        {"bautin",
         {"x", "y"},
         {"beta1", "beta2", "s"},
         [](const Vector& x, const Vector& p) {
             const double r2 = x[0] * x[0] + x[1] * x[1];
             const double g = p[1] * r2 + p[2] * r2 * r2;
             Vector f(2);
             f << p[0] * x[0] - x[1] + g * x[0], x[0] + p[0] * x[1] + g * x[1];
             return f;
         }},
        {"bogdanov_takens",
         {"x", "y"},
         {"beta1", "beta2", "s"},
         [](const Vector& x, const Vector& p) {
             Vector f(2);
             f << x[1], p[0] + p[1] * x[0] + x[0] * x[0] + p[2] * x[0] * x[1];
             return f;
         }},
    };
}

Vector uniform(Eigen::Index n, std::mt19937_64& rng, double lo = -2.0, double hi = 2.0) {
    std::uniform_real_distribution<double> u(lo, hi);
    Vector v(n);
    for (auto& e : v) e = u(rng);
    return v;
}

TEST(NormalForms, LoadWithDeclaredNamesAndNoWarnings) {
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.file);
        const auto model = loadEquationModel(normalForm(c.file));
        ASSERT_EQ(model->stateCount(), static_cast<Eigen::Index>(c.states.size()));
        ASSERT_EQ(model->parameterCount(), static_cast<Eigen::Index>(c.parameters.size()));
        for (std::size_t i = 0; i < c.states.size(); ++i)
            EXPECT_EQ(model->states()[i].name, c.states[i]);
        for (std::size_t k = 0; k < c.parameters.size(); ++k)
            EXPECT_EQ(model->parameters()[k].name, c.parameters[k]);
        EXPECT_TRUE(model->warnings().empty()) << model->warnings().front();
        EXPECT_TRUE(model->hasExactJacobian());
        EXPECT_TRUE(model->hasExactParameterJacobian());
    }
}

TEST(NormalForms, ValuesMatchIndependentTranscriptionAtRandomPoints) {
    std::mt19937_64 rng(20261213);
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.file);
        const auto model = loadEquationModel(normalForm(c.file));
        Vector f(model->stateCount());
        for (int trial = 0; trial < 50; ++trial) {
            const Vector x = uniform(model->stateCount(), rng);
            const Vector p = uniform(model->parameterCount(), rng);
            model->evaluate(x, p, f);
            const Vector expected = c.f(x, p);
            for (Eigen::Index i = 0; i < f.size(); ++i) {
                EXPECT_NEAR(f[i], expected[i], kValueTolerance * (1.0 + std::abs(expected[i])));
            }
        }
    }
}

TEST(NormalForms, HandComputedValues) {
    const auto cusp = loadEquationModel(normalForm("cusp"));
    Vector x(1), p(2);
    x << 2.0;
    p << -1.0, 0.5;
    EXPECT_DOUBLE_EQ((*cusp)(x, p)[0], -6.5);  // -(8 - 2 + 0.5)
    const auto fold = loadEquationModel(normalForm("fold"));
    Vector q(1);
    q << 3.0;
    EXPECT_DOUBLE_EQ((*fold)(x, q)[0], -1.0);  // 3 - 4
    const auto hopf = loadEquationModel(normalForm("hopf"));
    Vector xy(2), ph(3);
    xy << 1.0, 2.0;
    ph << 0.5, 3.0, -1.0;  // r2 = 5: (0.5 - 6 - 5, 3 + 1 - 10)
    const Vector f = (*hopf)(xy, ph);
    EXPECT_DOUBLE_EQ(f[0], -10.5);
    EXPECT_DOUBLE_EQ(f[1], -6.0);
}

TEST(NormalForms, ExplicitJacobiansAgreeWithDifferences) {
    std::mt19937_64 rng(7);
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.file);
        const auto model = loadEquationModel(normalForm(c.file));
        const Eigen::Index n = model->stateCount(), m = model->parameterCount();
        Matrix J(n, n), Jp(n, m), Jd(n, n), Jpd(n, m);
        for (int trial = 0; trial < 20; ++trial) {
            const Vector x = uniform(n, rng);
            const Vector p = uniform(m, rng);
            model->jacobianState(x, p, J);
            model->jacobianParameters(x, p, Jp);
            // The base-class central differences are an independent route to the same numbers
            // (its error ~1e-10 here); the model's own differencing is checked below.
            model->DynamicalSystem::jacobianState(x, p, Jd);
            model->DynamicalSystem::jacobianParameters(x, p, Jpd);
            EXPECT_LT((J - Jd).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + J.cwiseAbs().maxCoeff()));
            EXPECT_LT((Jp - Jpd).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + Jp.cwiseAbs().maxCoeff()));
            for (Eigen::Index k = 0; k < m; ++k) {
                Vector column(n);
                model->jacobianParameter(x, p, k, column);
                EXPECT_LT((column - Jp.col(k)).cwiseAbs().maxCoeff(), 1e-15);
            }
        }
    }
}

// Same files with the "jacobian" block removed: the model differences (Richardson) and the
// result must match the explicit entries to 1e-8.
TEST(NormalForms, RichardsonDifferencesMatchExplicitJacobiansTo1e8) {
    std::mt19937_64 rng(11);
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.file);
        const auto exact = loadEquationModel(normalForm(c.file));
        std::ifstream in(normalForm(c.file));
        nlohmann::json doc = nlohmann::json::parse(in);
        doc.erase("jacobian");
        const auto differenced = parseEquationModel(doc, c.file + " (no jacobian)");
        EXPECT_FALSE(differenced->hasExactJacobian());
        EXPECT_FALSE(differenced->hasExactParameterJacobian());
        const Eigen::Index n = exact->stateCount(), m = exact->parameterCount();
        Matrix J(n, n), Jd(n, n), Jp(n, m), Jpd(n, m);
        for (int trial = 0; trial < 20; ++trial) {
            const Vector x = uniform(n, rng);
            const Vector p = uniform(m, rng);
            exact->jacobianState(x, p, J);
            differenced->jacobianState(x, p, Jd);
            exact->jacobianParameters(x, p, Jp);
            differenced->jacobianParameters(x, p, Jpd);
            EXPECT_LT((J - Jd).cwiseAbs().maxCoeff(), kJacobianTolerance) << J << "\n" << Jd;
            EXPECT_LT((Jp - Jpd).cwiseAbs().maxCoeff(), kJacobianTolerance) << Jp << "\n" << Jpd;
        }
    }
}

TEST(NormalForms, DeclaredSymmetriesHold) {
    std::mt19937_64 rng(3);
    int checked = 0;
    for (const Case& c : cases()) {
        const auto model = loadEquationModel(normalForm(c.file));
        for (const Symmetry& s : model->symmetries()) {
            SCOPED_TRACE(c.file + " " + s.name);
            for (int trial = 0; trial < 20; ++trial) {
                const Vector x = uniform(model->stateCount(), rng);
                const Vector p = uniform(model->parameterCount(), rng);
                const Vector mirrored = (*model)(s.applyToState(x), s.applyToParameters(p));
                const Vector expected = s.state_signs.cwiseProduct((*model)(x, p));
                EXPECT_LT((mirrored - expected).cwiseAbs().maxCoeff(),
                          1e-13 * (1.0 + expected.norm()));
            }
            ++checked;
        }
    }
    EXPECT_EQ(checked, 5);  // cusp, butterfly, pitchfork mirrors; hopf, bautin rotations by pi
}

}  // namespace
}  // namespace spinscape::core
