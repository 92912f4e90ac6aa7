#pragma once
// One-step integrators with dense output, so sampling, event location and the simulation
// loop are independent of the internal step (BACTM eq. 6.2: classical RK4; Dormand-Prince
// 5(4) with the 4th-order continuous extension of Hairer, Norsett & Wanner, II.6).

#include <limits>
#include <memory>
#include <string>

#include "spinscape/core/simulation/OdeRhs.h"

namespace spinscape::core {

enum class IntegratorKind {
    RungeKutta4,     ///< fixed step dt, 4 evaluations per step (FSAL reuse of k1)
    DormandPrince54  ///< adaptive, error per step <= atol + rtol |z|, PI step control
};

/// "rk4" / "dp54" (also "dopri5", "dp5"); throws InputError naming `what` otherwise.
IntegratorKind parseIntegratorKind(const std::string& text, const std::string& what);
std::string toString(IntegratorKind kind);

struct IntegratorOptions {
    IntegratorKind kind = IntegratorKind::RungeKutta4;
    double dt = 0.01;        ///< RK4 step [s]
    double rtol = 1e-6;      ///< DP54 relative tolerance
    double atol = 1e-9;      ///< DP54 absolute tolerance (internal units)
    double initial_step = 0.0;  ///< DP54 first step [s]; 0 = automatic (Hairer's estimate)
    double min_step = 1e-12;    ///< DP54 step underflow threshold [s]
    double max_step = std::numeric_limits<double>::infinity();  ///< DP54 largest step [s]
    /// Throws InputError (message prefixed with `where`) for non-positive or NaN values.
    void validate(const std::string& where) const;
};

enum class StepStatus { Ok, StepUnderflow, NonFinite };

/// A stepping integrator. reset() then step() repeatedly; after each accepted step the
/// solution on [tPrevious(), t()] is available by interpolate(). Allocation-free after reset.
class Integrator {
public:
    virtual ~Integrator() = default;
    /// Starts at (t0, z0); evaluates F(t0, z0) once.
    virtual void reset(const OdeRhs& rhs, double t0, ConstVectorRef z0) = 0;
    /// Takes one accepted step that never passes t_stop (> t()).
    /// NonFinite: F or the new state contains NaN/inf; the state stays at the last good step.
    virtual StepStatus step(double t_stop) = 0;
    /// Dense output z(t) for t in [tPrevious(), t()] (RK4: cubic Hermite, 3rd order;
    /// DP54: 4th-order continuous extension).
    virtual void interpolate(double t, VectorRef out) const = 0;
    /// Re-evaluates F at the current point, after the right-hand side jumped there (a step
    /// input); the dense output of the last step is unchanged.
    void refreshDerivative() {
        (*rhs_)(t_, z_, f_);
        ++evaluations_;
    }

    double t() const { return t_; }
    double tPrevious() const { return t_prev_; }
    const Vector& state() const { return z_; }
    const Vector& previousState() const { return z_prev_; }
    /// F(t(), state()).
    const Vector& derivative() const { return f_; }
    long evaluations() const { return evaluations_; }
    long acceptedSteps() const { return accepted_; }
    long rejectedSteps() const { return rejected_; }
    /// Size of the last accepted step [s].
    double lastStep() const { return t_ - t_prev_; }

protected:
    const OdeRhs* rhs_ = nullptr;
    double t_ = 0.0, t_prev_ = 0.0;
    Vector z_, z_prev_, f_, f_prev_;
    long evaluations_ = 0, accepted_ = 0, rejected_ = 0;
};

std::unique_ptr<Integrator> makeIntegrator(const IntegratorOptions& options);

/// Convenience for tests and scripts: z(t1) from z(t0). Returns the status of the last step.
StepStatus integrateTo(const OdeRhs& rhs, const IntegratorOptions& options, double t0,
                       ConstVectorRef z0, double t1, Vector& z1, long* evaluations = nullptr);

}  // namespace spinscape::core
