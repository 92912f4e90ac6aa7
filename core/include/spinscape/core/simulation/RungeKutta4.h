#pragma once
// Classical fixed-step Runge-Kutta 4 (BACTM eq. 6.2:
// Y(t0 + dt) = Y0 + 1/6 (K0 + 2K1 + 2K2 + K3)), the seeds' integrator.

#include "spinscape/core/simulation/Integrator.h"

namespace spinscape::core {

class RungeKutta4 final : public Integrator {
public:
    /// dt > 0 [s]; the last step is shortened to land on t_stop.
    explicit RungeKutta4(double dt);
    void reset(const OdeRhs& rhs, double t0, ConstVectorRef z0) override;
    StepStatus step(double t_stop) override;
    /// Cubic Hermite through (z, F) at both ends of the step (3rd order in the step).
    void interpolate(double t, VectorRef out) const override;

private:
    double dt_;
    double t0_ = 0.0;
    long n_ = 0;  ///< full steps from t0_, so t does not drift by round-off
    Vector k2_, k3_, k4_, tmp_;
    Vector f_end_;  ///< F at the step end as the step saw it (left limit at a breakpoint)
};

}  // namespace spinscape::core
