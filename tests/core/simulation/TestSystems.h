#pragma once
// Small DynamicalSystems with known answers for the simulation tests.

#include <cmath>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/simulation/OdeRhs.h"

namespace spinscape::core::test {

inline Variable var(const std::string& name, double value = 0.0, const std::string& unit = "1") {
    Variable v;
    v.name = name;
    v.unit = unit;
    v.display_unit = unit;
    v.default_value = value;
    return v;
}

/// x'' = -omega^2 x as (x, v); parameter omega [rad/s].
class HarmonicOscillator : public DynamicalSystem {
public:
    HarmonicOscillator() {
        states_ = {var("x", 1.0), var("v", 0.0)};
        parameters_ = {var("omega", 1.0)};
    }
    std::string name() const override { return "oscillator"; }
    void evaluate(ConstVectorRef x, ConstVectorRef p, VectorRef f) const override {
        f[0] = x[1];
        f[1] = -p[0] * p[0] * x[0];
    }
};

/// Euler's torque-free rigid body in body axes: I w' = (I w) x w, states p, q, r.
class TorqueFreeBody : public DynamicalSystem {
public:
    TorqueFreeBody(double Ix, double Iy, double Iz) : I_(Ix, Iy, Iz) {
        states_ = {var("p", 0.3, "rad/s"), var("q", 1.0, "rad/s"), var("r", 0.2, "rad/s")};
        parameters_ = {var("unused")};
    }
    std::string name() const override { return "rigid-body"; }
    void evaluate(ConstVectorRef w, ConstVectorRef, VectorRef f) const override {
        f[0] = (I_[1] - I_[2]) * w[1] * w[2] / I_[0];
        f[1] = (I_[2] - I_[0]) * w[2] * w[0] / I_[1];
        f[2] = (I_[0] - I_[1]) * w[0] * w[1] / I_[2];
    }
    double energy(const Vector& w) const { return 0.5 * (I_.array() * w.array().square()).sum(); }
    double momentum(const Vector& w) const { return (I_.array() * w.array()).matrix().norm(); }

private:
    Eigen::Vector3d I_;
};

/// Root of x - x^3 + u = 0 (Bistable's equilibria) by Newton from a guess.
inline double bistableRoot(double u, double x) {
    for (int k = 0; k < 50; ++k) x -= (x - x * x * x + u) / (1.0 - 3.0 * x * x);
    return x;
}

/// Bistable gradient system x' = x - x^3 + u, y' = -y (stable nodes at x = +-1 for u = 0,
/// a saddle at the origin whose stable manifold x = 0 is the basin boundary).
class Bistable : public DynamicalSystem {
public:
    Bistable() {
        states_ = {var("x", 0.0), var("y", 0.0)};
        parameters_ = {var("u", 0.0)};
    }
    std::string name() const override { return "bistable"; }
    void evaluate(ConstVectorRef x, ConstVectorRef p, VectorRef f) const override {
        f[0] = x[0] - x[0] * x[0] * x[0] + p[0];
        f[1] = -x[1];
    }
};

/// Fold normal form x' = mu + x - x^3 ... see FoldCubic: x' = mu - x^3 + x, folds at
/// mu = +-2/(3 sqrt 3), x = -+1/sqrt 3 (hand-located: f = 0 and f_x = 1 - 3x^2 = 0).
class FoldCubic : public DynamicalSystem {
public:
    FoldCubic() {
        states_ = {var("x", -1.0)};
        parameters_ = {var("mu", 0.0)};
    }
    std::string name() const override { return "fold-cubic"; }
    void evaluate(ConstVectorRef x, ConstVectorRef p, VectorRef f) const override {
        f[0] = p[0] + x[0] - x[0] * x[0] * x[0];
    }
};

/// x' = x^2: blows up at t = 1/x0.
class BlowUp : public DynamicalSystem {
public:
    BlowUp() {
        states_ = {var("x", 1.0)};
        parameters_ = {var("k", 1.0)};
    }
    std::string name() const override { return "blow-up"; }
    void evaluate(ConstVectorRef x, ConstVectorRef p, VectorRef f) const override {
        f[0] = p[0] * x[0] * x[0];
    }
};

/// x' = u, y' = 0: the control is visible directly in the state.
class PureIntegrator : public DynamicalSystem {
public:
    PureIntegrator() {
        states_ = {var("x", 1.0), var("y", 0.0)};
        parameters_ = {var("u", 0.0), var("k", 0.0)};
    }
    std::string name() const override { return "integrator"; }
    void evaluate(ConstVectorRef, ConstVectorRef p, VectorRef f) const override {
        f[0] = p[0];
        f[1] = p[1];
    }
    EvaluationFlags flags(ConstVectorRef x, ConstVectorRef) const override {
        EvaluationFlags fl;
        fl.outside_table = x[0] > 2.0;  // a stand-in table edge at x = 2
        if (fl.outside_table) fl.detail = "x above its table";
        return fl;
    }
};

/// Supercritical Hopf normal form above onset: a stable limit cycle r = 1 of period 2 pi
/// and an unstable focus at the origin.
class HopfCycle : public DynamicalSystem {
public:
    HopfCycle() {
        states_ = {var("x", 0.1), var("y", 0.0)};
        parameters_ = {var("mu", 1.0)};
    }
    std::string name() const override { return "hopf"; }
    void evaluate(ConstVectorRef x, ConstVectorRef p, VectorRef f) const override {
        const double r2 = x[0] * x[0] + x[1] * x[1];
        f[0] = p[0] * x[0] - x[1] - x[0] * r2;
        f[1] = x[0] + p[0] * x[1] - x[1] * r2;
    }
};

/// Autonomous rhs of a system at fixed parameters, for integrator-only tests.
class FixedRhs : public OdeRhs {
public:
    FixedRhs(const DynamicalSystem& s, Vector p) : s_(s), p_(std::move(p)) {}
    Eigen::Index dimension() const override { return s_.stateCount(); }
    void operator()(double, ConstVectorRef z, VectorRef dz) const override {
        s_.evaluate(z, p_, dz);
    }

private:
    const DynamicalSystem& s_;
    Vector p_;
};

}  // namespace spinscape::core::test
