#pragma once
// Shared helpers of the limit-cycle tests: loading models, problems, RK4 at fixed
// parameters (an independent integrator of the cycles' ODE).

#include <memory>
#include <string>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/cycles/CycleProblem.h"
#include "spinscape/core/models/ModelRegistry.h"
#include "spinscape/core/simulation/Integrator.h"
#include "spinscape/core/simulation/OdeRhs.h"

namespace spinscape::core::cycles::test {

inline std::shared_ptr<const DynamicalSystem> model(const std::string& name,
                                                    const std::string& formulation = "") {
    return std::shared_ptr<const DynamicalSystem>(loadModel(name, formulation));
}

inline CycleProblem problemFor(std::shared_ptr<const DynamicalSystem> system,
                               const std::string& free, const Vector& parameters, double lo,
                               double hi) {
    CycleProblem p;
    p.free_parameter = system->requireParameterIndex(free);
    p.system = std::move(system);
    p.parameters = parameters;
    p.parameter_min = lo;
    p.parameter_max = hi;
    return p;
}

/// dx/dt = f(x, p) at fixed p, for the RK4 integrator.
class FixedParameterRhs final : public OdeRhs {
  public:
    FixedParameterRhs(const DynamicalSystem& system, Vector p)
        : system_(system), p_(std::move(p)) {}
    Eigen::Index dimension() const override { return system_.stateCount(); }
    void operator()(double, ConstVectorRef z, VectorRef dz) const override {
        system_.evaluate(z, p_, dz);
    }

  private:
    const DynamicalSystem& system_;
    Vector p_;
};

/// x(t1) from x(0) by RK4 with step dt.
inline Vector rk4(const DynamicalSystem& system, const Vector& p, const Vector& x0, double t1,
                  double dt) {
    FixedParameterRhs rhs(system, p);
    IntegratorOptions o;
    o.dt = dt;
    Vector x1;
    integrateTo(rhs, o, 0.0, x0, t1, x1);
    return x1;
}

}  // namespace spinscape::core::cycles::test
