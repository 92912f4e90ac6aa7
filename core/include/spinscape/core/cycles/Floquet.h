#pragma once
// Floquet multipliers of a periodic orbit from its monodromy matrix (the condensed product
// of the collocation interval blocks, see CollocationSystem), the cycle's stability label
// and the test functions of its bifurcations (Kuznetsov 2004, sec. 10.3; AUTO-07p).

#include <Eigen/Core>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/continuation/Stability.h"

namespace spinscape::core::cycles {

struct FloquetAnalysis {
    /// All n multipliers: the trivial one (closest to 1) first, the others by decreasing
    /// modulus.
    Eigen::VectorXcd multipliers;
    /// |mu_trivial - 1|: the multiplier 1 of the orbit's own direction u' (a check).
    double trivial_error = 0.0;
    /// As for equilibria, counting nontrivial multipliers with |mu| > 1: "S" stable, one
    /// U per real one outside the unit circle, one L per complex pair outside.
    continuation::Stability stability;
    /// Test functions: PD: prod (mu + 1) over the nontrivial multipliers (a real crossing
    /// of -1 changes its sign); NS: prod (|mu|^2 - 1) over the nontrivial complex pairs.
    double pd_test = 0.0;
    double ns_test = 0.0;
    int n_real_below_minus_one = 0;  ///< nontrivial real multipliers < -1 (PD count)
};

/// Relative imaginary part below which a multiplier counts as real.
inline constexpr double kRealMultiplierTolerance = 1e-8;

FloquetAnalysis analyseMonodromy(const Matrix& monodromy);

/// exp(T lambda_i) from the eigenvalues of an equilibrium: the multipliers of the constant
/// "orbit" of period T at a Hopf point (the family's zero-amplitude end).
FloquetAnalysis analyseEquilibrium(const Eigen::VectorXcd& eigenvalues, double period);

}  // namespace spinscape::core::cycles
