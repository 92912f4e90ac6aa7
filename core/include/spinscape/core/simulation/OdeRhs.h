#pragma once
// The right-hand side an integrator advances: dz/dt = F(t, z). The simulation wraps a
// DynamicalSystem, its control schedule, actuators and auxiliary kinematics into one of these.

#include <Eigen/Core>

#include "spinscape/core/DynamicalSystem.h"

namespace spinscape::core {

/// dz/dt = F(t, z), z in internal units. Implementations must not allocate in operator()
/// (the integrators call it 4-7 times per step in the hot loop).
class OdeRhs {
public:
    virtual ~OdeRhs() = default;
    /// Length of z.
    virtual Eigen::Index dimension() const = 0;
    /// F(t, z) into dz (pre-sized to dimension()).
    virtual void operator()(double t, ConstVectorRef z, VectorRef dz) const = 0;
};

}  // namespace spinscape::core
