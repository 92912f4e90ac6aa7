#pragma once
// Orthogonal collocation on one mesh interval (de Boor & Swartz; AUTO's method): the orbit
// is a polynomial of degree NCOL on each interval, given by its values at NCOL + 1 equally
// spaced nodes, and the ODE holds exactly at the NCOL Gauss-Legendre points.

#include <Eigen/Core>

#include "spinscape/core/DynamicalSystem.h"

namespace spinscape::core::cycles {

/// Basis on the local coordinate s in [0, 1] of one interval.
class CollocationBasis {
  public:
    /// ncol in [1, 7]; throws InputError otherwise.
    explicit CollocationBasis(int ncol);

    int ncol() const { return ncol_; }
    /// Gauss-Legendre points z_k on [0, 1] (ncol) and their weights (sum 1).
    const Vector& gaussPoints() const { return gauss_; }
    const Vector& gaussWeights() const { return weights_; }
    /// values(k, i) = l_i(z_k): Lagrange polynomial of node i = s_i = i / ncol at z_k.
    const Matrix& values() const { return values_; }
    /// derivatives(k, i) = l_i'(z_k) (per unit of s).
    const Matrix& derivatives() const { return derivatives_; }

    /// l_i(s) for all nodes i, at any s (for interpolation and mesh transfer).
    Vector lagrangeAt(double s) const;
    /// d^ncol/ds^ncol of the interpolating polynomial has coefficient c_i on node i (constant).
    const Vector& highestDerivative() const { return highest_; }

  private:
    int ncol_;
    Vector nodes_, gauss_, weights_, highest_;
    Matrix values_, derivatives_;
};

}  // namespace spinscape::core::cycles
