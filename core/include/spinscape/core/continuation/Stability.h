#pragma once
// Local stability of an equilibrium from the eigenvalues of F = df/dx, with the seed's labels
// (BACTM ch. VI-B: S = all stable, U = one real unstable eigenvalue, L = one unstable complex
// pair; combinations list every U before every L, e.g. "UUL"). An eigenvalue or pair on the
// imaginary axis (a point exactly at a fold, BP or Hopf point) is neither: it is labelled C
// (critical) after the U's and L's, so such a point never claims S.

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <string>

#include "spinscape/core/DynamicalSystem.h"

namespace spinscape::core::continuation {

struct Stability {
    std::string label = "S";    ///< "S", "U", "L", "UUL", "C", "UC", ...; "" when not computed
    int n_unstable_real = 0;     ///< real eigenvalues with Re > 0 (not critical)
    int n_unstable_complex = 0;  ///< complex pairs with Re > 0 (each pair counted once)
    int n_critical_real = 0;     ///< real eigenvalues on the axis (|lambda| <= critical tol)
    int n_critical_complex = 0;  ///< complex pairs on the axis (each pair counted once)
};

/// Relative size below which an imaginary part counts as zero (eigenvalue is real).
inline constexpr double kRealEigenvalueTolerance = 1e-10;

/// Relative size below which a real part counts as zero (eigenvalue on the imaginary axis):
/// an exact zero, or rounding at a point landed on or located at a bifurcation.
inline constexpr double kCriticalEigenvalueTolerance = 1e-12;

/// Classifies eigenvalues (any order; complex ones in conjugate pairs). An eigenvalue is
/// critical when |Re| <= kCriticalEigenvalueTolerance * (1 + |lambda|), else unstable when
/// Re > 0; real when |Im| <= kRealEigenvalueTolerance * (1 + |lambda|).
Stability classifyStability(const Eigen::VectorXcd& eigenvalues);

/// Eigenvalues (optionally eigenvectors) of a real n x n matrix with storage allocated once,
/// so repeated calls at fixed n do not touch the heap (real Schur via Eigen::EigenSolver).
class EigenvalueSolver {
public:
    explicit EigenvalueSolver(Eigen::Index n = 0);
    /// Returns false if the QR iteration failed (eigenvalues are then NaN).
    bool compute(const Matrix& F, bool with_eigenvectors);
    const Eigen::VectorXcd& eigenvalues() const { return values_; }
    /// Columns are eigenvectors; valid only after compute(F, true).
    Eigen::MatrixXcd eigenvectors() const { return solver_.eigenvectors(); }

private:
    Eigen::EigenSolver<Matrix> solver_;
    Eigen::VectorXcd values_;
};

/// Hopf crossing test, continuous through a crossing: minus the distance of the nearest
/// complex pair to the imaginary axis while the number of unstable pairs equals
/// `unstable_pairs_before`, plus that distance once it differs; NaN without complex pairs.
/// Real pairs (+k, -k) of a neutral saddle never change the count, so they never trigger it.
double hopfCrossingTest(EigenvalueSolver& solver, const Matrix& F, int unstable_pairs_before);

/// True when a complex pair may have crossed the imaginary axis between stabilities a and b:
/// the unstable pair count changes AND the total count of eigenvalues with Re > 0
/// (n_unstable_real + 2 n_unstable_complex) changes. Two unstable real eigenvalues colliding
/// into an unstable pair (UU -> L) change the pair count but not the total: no eigenvalue
/// crosses Re = 0 there, so it is not a Hopf point.
bool complexPairMayHaveCrossed(const Stability& a, const Stability& b);

/// Smallest |Re lambda| / |lambda| over the complex eigenvalues of F with |Im lambda| >
/// 1e-6 (1 + ||F||) (a pair +-i omega with omega clearly nonzero on F's scale); +infinity
/// when there is none (e.g. at a collision of two real eigenvalues, omega ~ 0). A true Hopf
/// point has a value ~0.
double criticalPairOffset(const Eigen::VectorXcd& eigenvalues, const Matrix& F);

}  // namespace spinscape::core::continuation
