#pragma once
// A periodic orbit discretised for collocation: time scaled to t in [0, 1] (physical time
// T t), NTST mesh intervals, and the orbit's values at the NCOL + 1 nodes of each interval
// (shared end nodes), plus the period T and the free parameter.

#include <Eigen/Core>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/cycles/CollocationBasis.h"

namespace spinscape::core::cycles {

struct PeriodicOrbit {
    Vector mesh;             ///< NTST + 1 points, mesh[0] = 0 < ... < mesh[NTST] = 1
    Matrix nodes;            ///< n x (NTST NCOL + 1); column j NCOL + i is node i of interval j
    double period = 0.0;     ///< T [s]
    double parameter = 0.0;  ///< the free parameter, internal units

    int ntst() const { return static_cast<int>(mesh.size()) - 1; }
    int ncol() const { return ntst() > 0 ? static_cast<int>((nodes.cols() - 1) / ntst()) : 0; }
    Eigen::Index dimension() const { return nodes.rows(); }

    /// u(t) for t in [0, 1] (wrapped periodically), from the interval's polynomial.
    Vector at(const CollocationBasis& basis, double t) const;
    /// Node times t of every column of nodes.
    Vector nodeTimes() const;
};

/// The same orbit on a new mesh (same NCOL), by evaluating its polynomials at the new nodes.
PeriodicOrbit remesh(const PeriodicOrbit& orbit, const CollocationBasis& basis,
                     const Vector& new_mesh);

/// AUTO's mesh adaptation: the mesh that equidistributes the integral of
/// |u^(NCOL+1)|^(1/(NCOL+1)), the (NCOL+1)-th derivative estimated from the jumps of the
/// piecewise constant NCOL-th derivative between neighbouring intervals (Russell &
/// Christiansen 1978; AUTO-07p, subroutine ADAPT). `state_scale` weighs the states.
/// Returns a mesh with `ntst` intervals.
Vector adaptedMesh(const PeriodicOrbit& orbit, const CollocationBasis& basis,
                   const Vector& state_scale, int ntst);

/// Uniform mesh with ntst intervals.
Vector uniformMesh(int ntst);

}  // namespace spinscape::core::cycles
