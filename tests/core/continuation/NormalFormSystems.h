#pragma once
// Normal forms with analytic Jacobians, written here so the continuation tests have exact
// references independent of the equation-model files (Kuznetsov, Elements of Applied
// Bifurcation Theory: fold 3.1, Hopf 3.4, cusp 8.2, BT 8.4, Bautin 8.3).

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"

namespace spinscape::core::testing {

/// Builds a DynamicalSystem from lambdas for f, F and df/dp_k.
class LambdaSystem final : public DynamicalSystem {
public:
    using F = std::function<void(const Vector&, const Vector&, VectorRef)>;
    using J = std::function<void(const Vector&, const Vector&, MatrixRef)>;
    using P = std::function<void(const Vector&, const Vector&, Eigen::Index, VectorRef)>;
    LambdaSystem(std::string name, std::vector<std::string> states, std::vector<std::string> params,
                 F f, J j, P pk)
        : name_(std::move(name)), f_(std::move(f)), j_(std::move(j)), p_(std::move(pk)) {
        for (auto& s : states) states_.push_back(Variable{s, "1", "1"});
        for (auto& s : params) parameters_.push_back(Variable{s, "1", "1"});
    }
    std::string name() const override { return name_; }
    void evaluate(ConstVectorRef x, ConstVectorRef p, VectorRef f) const override { f_(x, p, f); }
    void jacobianState(ConstVectorRef x, ConstVectorRef p, MatrixRef J) const override {
        j_(x, p, J);
    }
    void jacobianParameter(ConstVectorRef x, ConstVectorRef p, Eigen::Index k,
                           VectorRef out) const override {
        p_(x, p, k, out);
    }
    bool hasExactJacobian() const override { return true; }
    std::vector<Variable>& mutableStates() { return states_; }
    std::vector<Variable>& mutableParameters() { return parameters_; }
    void addSymmetry(Symmetry s) { symmetries_.push_back(std::move(s)); }

private:
    std::string name_;
    F f_;
    J j_;
    P p_;
};

/// x' = mu - x^2: LP at mu = 0, x = 0; stable for x > 0.
inline std::shared_ptr<LambdaSystem> foldSystem() {
    return std::make_shared<LambdaSystem>(
        "fold", std::vector<std::string>{"x"}, std::vector<std::string>{"mu"},
        [](const Vector& x, const Vector& p, VectorRef f) { f[0] = p[0] - x[0] * x[0]; },
        [](const Vector& x, const Vector&, MatrixRef J) { J(0, 0) = -2.0 * x[0]; },
        [](const Vector&, const Vector&, Eigen::Index, VectorRef d) { d[0] = 1.0; });
}

/// x' = -(x^3 + a x + b): fold curve 4a^3 + 27b^2 = 0, cusp at a = b = 0.
inline std::shared_ptr<LambdaSystem> cuspSystem() {
    return std::make_shared<LambdaSystem>(
        "cusp", std::vector<std::string>{"x"}, std::vector<std::string>{"a", "b"},
        [](const Vector& x, const Vector& p, VectorRef f) {
            f[0] = -(x[0] * x[0] * x[0] + p[0] * x[0] + p[1]);
        },
        [](const Vector& x, const Vector& p, MatrixRef J) { J(0, 0) = -(3.0 * x[0] * x[0] + p[0]); },
        [](const Vector& x, const Vector&, Eigen::Index k, VectorRef d) {
            d[0] = k == 0 ? -x[0] : -1.0;
        });
}

/// x' = -(x^5 + a x^3 + b x^2 + c x + d).
inline std::shared_ptr<LambdaSystem> butterflySystem() {
    return std::make_shared<LambdaSystem>(
        "butterfly", std::vector<std::string>{"x"}, std::vector<std::string>{"a", "b", "c", "d"},
        [](const Vector& x, const Vector& p, VectorRef f) {
            const double y = x[0];
            f[0] = -(std::pow(y, 5) + p[0] * y * y * y + p[1] * y * y + p[2] * y + p[3]);
        },
        [](const Vector& x, const Vector& p, MatrixRef J) {
            const double y = x[0];
            J(0, 0) = -(5.0 * std::pow(y, 4) + 3.0 * p[0] * y * y + 2.0 * p[1] * y + p[2]);
        },
        [](const Vector& x, const Vector&, Eigen::Index k, VectorRef d) {
            const double y = x[0];
            const double powers[4] = {y * y * y, y * y, y, 1.0};
            d[0] = -powers[k];
        });
}

/// Hopf normal form x' = mu x - y + s x r^2, y' = x + mu y + s y r^2 (z' = (mu+i)z + s z|z|^2):
/// HB at mu = 0 with omega = 1 and l1 = s.
inline std::shared_ptr<LambdaSystem> hopfSystem() {
    return std::make_shared<LambdaSystem>(
        "hopf", std::vector<std::string>{"x", "y"}, std::vector<std::string>{"mu", "s"},
        [](const Vector& x, const Vector& p, VectorRef f) {
            const double r2 = x[0] * x[0] + x[1] * x[1];
            f[0] = p[0] * x[0] - x[1] + p[1] * x[0] * r2;
            f[1] = x[0] + p[0] * x[1] + p[1] * x[1] * r2;
        },
        [](const Vector& x, const Vector& p, MatrixRef J) {
            const double a = x[0], b = x[1], s = p[1], r2 = a * a + b * b;
            J(0, 0) = p[0] + s * (r2 + 2 * a * a);
            J(0, 1) = -1.0 + s * 2 * a * b;
            J(1, 0) = 1.0 + s * 2 * a * b;
            J(1, 1) = p[0] + s * (r2 + 2 * b * b);
        },
        [](const Vector& x, const Vector&, Eigen::Index k, VectorRef d) {
            const double r2 = x[0] * x[0] + x[1] * x[1];
            if (k == 0) {
                d[0] = x[0];
                d[1] = x[1];
            } else {
                d[0] = x[0] * r2;
                d[1] = x[1] * r2;
            }
        });
}

/// Neutral saddle: x' = (mu + 1) x, y' = (mu - 1) y plus a stable focus (u, v). The sum of the
/// real pair crosses 0 at mu = 0 (a bialternate test changes sign) but no Hopf occurs.
inline std::shared_ptr<LambdaSystem> neutralSaddleSystem() {
    return std::make_shared<LambdaSystem>(
        "neutral-saddle", std::vector<std::string>{"x", "y", "u", "v"},
        std::vector<std::string>{"mu"},
        [](const Vector& x, const Vector& p, VectorRef f) {
            f[0] = (p[0] + 1.0) * x[0] + x[0] * x[1];
            f[1] = (p[0] - 1.0) * x[1] + x[0] * x[0];
            f[2] = -x[2] - 2.0 * x[3];
            f[3] = 2.0 * x[2] - x[3];
        },
        [](const Vector& x, const Vector& p, MatrixRef J) {
            J.setZero();
            J(0, 0) = p[0] + 1.0 + x[1];
            J(0, 1) = x[0];
            J(1, 0) = 2.0 * x[0];
            J(1, 1) = p[0] - 1.0;
            J(2, 2) = -1.0;
            J(2, 3) = -2.0;
            J(3, 2) = 2.0;
            J(3, 3) = -1.0;
        },
        [](const Vector& x, const Vector&, Eigen::Index, VectorRef d) {
            d.setZero();
            d[0] = x[0];
            d[1] = x[1];
        });
}

/// Pitchfork x' = mu x - x^3, y' = -y + x^2, symmetric under x -> -x.
inline std::shared_ptr<LambdaSystem> pitchforkSystem() {
    auto s = std::make_shared<LambdaSystem>(
        "pitchfork", std::vector<std::string>{"x", "y"}, std::vector<std::string>{"mu"},
        [](const Vector& x, const Vector& p, VectorRef f) {
            f[0] = p[0] * x[0] - x[0] * x[0] * x[0];
            f[1] = -x[1] + x[0] * x[0];
        },
        [](const Vector& x, const Vector& p, MatrixRef J) {
            J(0, 0) = p[0] - 3.0 * x[0] * x[0];
            J(0, 1) = 0.0;
            J(1, 0) = 2.0 * x[0];
            J(1, 1) = -1.0;
        },
        [](const Vector& x, const Vector&, Eigen::Index, VectorRef d) {
            d[0] = x[0];
            d[1] = 0.0;
        });
    Symmetry mirror{"mirror", Vector(2), Vector(1)};
    mirror.state_signs << -1.0, 1.0;
    mirror.parameter_signs << 1.0;
    s->addSymmetry(mirror);
    return s;
}

/// Bogdanov-Takens x' = y, y' = b1 + b2 x + x^2 + s x y: fold b1 = b2^2/4, Hopf b1 = 0 (b2 < 0),
/// BT at the origin.
inline std::shared_ptr<LambdaSystem> bogdanovTakensSystem() {
    return std::make_shared<LambdaSystem>(
        "bt", std::vector<std::string>{"x", "y"}, std::vector<std::string>{"b1", "b2", "s"},
        [](const Vector& x, const Vector& p, VectorRef f) {
            f[0] = x[1];
            f[1] = p[0] + p[1] * x[0] + x[0] * x[0] + p[2] * x[0] * x[1];
        },
        [](const Vector& x, const Vector& p, MatrixRef J) {
            J(0, 0) = 0.0;
            J(0, 1) = 1.0;
            J(1, 0) = p[1] + 2.0 * x[0] + p[2] * x[1];
            J(1, 1) = p[2] * x[0];
        },
        [](const Vector& x, const Vector&, Eigen::Index k, VectorRef d) {
            d[0] = 0.0;
            d[1] = k == 0 ? 1.0 : (k == 1 ? x[0] : x[0] * x[1]);
        });
}

/// Bautin z' = (b1 + i) z + b2 z|z|^2 + s z|z|^4: Hopf curve b1 = 0 with l1 = b2, GH at b2 = 0.
inline std::shared_ptr<LambdaSystem> bautinSystem() {
    return std::make_shared<LambdaSystem>(
        "bautin", std::vector<std::string>{"x", "y"}, std::vector<std::string>{"b1", "b2", "s"},
        [](const Vector& x, const Vector& p, VectorRef f) {
            const double r2 = x[0] * x[0] + x[1] * x[1];
            const double g = p[1] * r2 + p[2] * r2 * r2;
            f[0] = p[0] * x[0] - x[1] + g * x[0];
            f[1] = x[0] + p[0] * x[1] + g * x[1];
        },
        [](const Vector& x, const Vector& p, MatrixRef J) {
            const double a = x[0], b = x[1], r2 = a * a + b * b;
            const double g = p[1] * r2 + p[2] * r2 * r2;
            const double dg = p[1] + 2.0 * p[2] * r2;  // dg/d(r2)
            J(0, 0) = p[0] + g + 2.0 * a * a * dg;
            J(0, 1) = -1.0 + 2.0 * a * b * dg;
            J(1, 0) = 1.0 + 2.0 * a * b * dg;
            J(1, 1) = p[0] + g + 2.0 * b * b * dg;
        },
        [](const Vector& x, const Vector&, Eigen::Index k, VectorRef d) {
            const double r2 = x[0] * x[0] + x[1] * x[1];
            const double m = k == 0 ? 1.0 : (k == 1 ? r2 : r2 * r2);
            d[0] = m * x[0];
            d[1] = m * x[1];
        });
}

/// Zero-Hopf x' = b1 - x^2, (u + i v)' = (b2 + x + i)(u + i v): fold curve b1 = 0 (x = 0)
/// with eigenvalues 0 and b2 +- i, so a zero-Hopf point at b1 = b2 = 0.
inline std::shared_ptr<LambdaSystem> zeroHopfSystem() {
    return std::make_shared<LambdaSystem>(
        "zero-hopf", std::vector<std::string>{"x", "u", "v"}, std::vector<std::string>{"b1", "b2"},
        [](const Vector& x, const Vector& p, VectorRef f) {
            const double m = p[1] + x[0];
            f[0] = p[0] - x[0] * x[0];
            f[1] = m * x[1] - x[2];
            f[2] = x[1] + m * x[2];
        },
        [](const Vector& x, const Vector& p, MatrixRef J) {
            const double m = p[1] + x[0];
            J << -2.0 * x[0], 0.0, 0.0, x[1], m, -1.0, x[2], 1.0, m;
        },
        [](const Vector& x, const Vector&, Eigen::Index k, VectorRef d) {
            d << (k == 0 ? 1.0 : 0.0), (k == 1 ? x[1] : 0.0), (k == 1 ? x[2] : 0.0);
        });
}

inline Vector vec(std::initializer_list<double> values) {
    Vector v(static_cast<Eigen::Index>(values.size()));
    Eigen::Index i = 0;
    for (double x : values) v[i++] = x;
    return v;
}

}  // namespace spinscape::core::testing
