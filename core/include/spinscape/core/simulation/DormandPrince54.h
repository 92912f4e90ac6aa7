#pragma once
// Adaptive Dormand-Prince 5(4) (Dormand & Prince 1980) with FSAL, Hairer's PI step-size
// control (Hairer, Norsett & Wanner, Solving ODEs I, sec. II.4 and IV.2) and the
// 4th-order dense output of their DOPRI5 code (sec. II.6).

#include "spinscape/core/simulation/Integrator.h"

namespace spinscape::core {

class DormandPrince54 final : public Integrator {
public:
    explicit DormandPrince54(const IntegratorOptions& options);
    void reset(const OdeRhs& rhs, double t0, ConstVectorRef z0) override;
    StepStatus step(double t_stop) override;
    void interpolate(double t, VectorRef out) const override;

private:
    double initialStep() const;
    double errorNorm() const;
    void prepareDenseOutput(double h);

    IntegratorOptions options_;
    double h_ = 0.0;
    double err_old_ = 1e-4;
    bool last_rejected_ = false;
    Vector k2_, k3_, k4_, k5_, k6_, k7_, y_new_, tmp_, err_;
    Vector r1_, r2_, r3_, r4_, r5_;  ///< dense-output coefficients of the last step
};

}  // namespace spinscape::core
