// The Hopf curve's start at a Bogdanov-Takens point (issue 10 item 7: the Hopf curve from a
// fold curve's BT). At a BT, F has a double zero eigenvalue with one Jordan block,
// F q0 = 0, F q1 = q0 (Kuznetsov, Elements of Applied Bifurcation Theory, sec. 8.4), and the
// Hopf curve (kappa = omega^2 -> 0) passes through it tangent to the fold curve in the
// parameter plane.
//
// The standard closure <v0, v> = 1, <v0, F v> = 0 (Kuznetsov sec. 10.2.2) is singular at the
// BT itself for either solution v in span{q0, q1}: for v = q1 the row v0^T F vanishes there
// (v0 = q1 is a left null vector of F restricted to the plane), and for v = q0 (F v = 0) the
// equations (F^2 + kappa I) v = 0 lose the trace condition: curves from an HB crawled up to
// it at the smallest step, and a start on it cannot work. The linear closure <v0, v> = 1, <w, v> = 0 with w the part of
// F v orthogonal to v keeps v = q1 (F v = |q1|^-1 q0 != 0) and is regular through the BT,
// on the Hopf side (a complex pair, never an eigenvector in the plane) and on the
// neutral-saddle side away from the plane's real eigenvectors; every Hopf curve uses it.

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <vector>

#include "spinscape/core/continuation/AugmentedSystems.h"

namespace spinscape::core::continuation {

namespace {
// Both eigenvalues of least modulus below this fraction of |F| (max entry, at least 1):
// a double zero. A BT located to the default tolerance has |lambda| ~ 1e-5 |F| or less;
// a Hopf point with omega this small relative to the system's rates is one in all but name.
constexpr double kDoubleZero = 1e-3;
// Below this fraction of |F| a singular value or eigenvalue is zero in its own right (a
// semisimple zero: a state nothing feeds back from), not the BT pair's.
constexpr double kStructural = 1e-6;
}  // namespace

Vector HopfEquations::initializeAtBogdanovTakens(const Vector& x, const Vector& p) {
    p_ = p;
    system_.jacobianState(x, p_, J_);
    if (n_ < 2 || !J_.allFinite()) return {};
    Eigen::EigenSolver<Matrix> eig(J_, false);
    if (eig.info() != Eigen::Success) return {};
    const double scale = std::max(1.0, J_.cwiseAbs().maxCoeff());
    const double small = kDoubleZero * scale;
    std::vector<double> modulus(static_cast<std::size_t>(n_));
    for (Eigen::Index i = 0; i < n_; ++i) {
        const auto mu = eig.eigenvalues()[i];
        // A pair on the imaginary axis away from 0 is a Hopf point: the standard start.
        if (std::abs(mu.real()) <= small && mu.imag() > small) return {};
        modulus[static_cast<std::size_t>(i)] = std::abs(mu);
    }
    std::sort(modulus.begin(), modulus.end());
    if (modulus[1] > small) return {};
    // A third eigenvalue as small is a degeneracy of higher codimension, not a BT (a slow
    // mode well apart from the pair is not).
    if (n_ > 2 && (modulus[2] <= 10.0 * modulus[1] || modulus[2] <= kStructural * scale)) return {};
    Eigen::JacobiSVD<Matrix> svd(J_, Eigen::ComputeFullU | Eigen::ComputeFullV);
    // One Jordan block (a one-dimensional kernel), not two zero eigenvalues of their own,
    // such as states that feed back into nothing.
    if (svd.singularValues()[n_ - 2] <= kStructural * scale) return {};
    const Vector q0 = svd.matrixV().col(n_ - 1);
    const Vector w0 = svd.matrixU().col(n_ - 1);
    // [F w0; q0^T 0][q1; g] = [q0; 0]: regular for a one-dimensional kernel. q1 is then
    // orthogonal to q0, and g = <w0, q0> is the fold curve's BT test, ~0 here.
    Matrix M = Matrix::Zero(n_ + 1, n_ + 1);
    M.topLeftCorner(n_, n_) = J_;
    M.col(n_).head(n_) = w0;
    M.row(n_).head(n_) = q0.transpose();
    Vector rhs = Vector::Zero(n_ + 1);
    rhs.head(n_) = q0;
    const Vector sol = M.fullPivLu().solve(rhs);
    Vector v = sol.head(n_);
    if (!v.allFinite() || !(v.norm() > 0.0)) return {};
    v_ = v / v.norm();
    Fv_.noalias() = J_ * v_;
    if (!updateReferences()) return {};
    Vector u(unknownCount());
    u.head(n_) = x;
    u.segment(n_, n_) = v_;
    u[2 * n_] = 0.0;
    for (size_t i = 0; i < k_.size(); ++i) u[2 * n_ + 1 + static_cast<Eigen::Index>(i)] = p[k_[i]];
    return u;
}

bool HopfEquations::updateReferences() {
    // v0 = v / |v|^2 and w orthogonal to v: the accepted point solves both closures exactly,
    // and w stays in the moving plane span{v, F v}.
    const double vv = v_.squaredNorm();
    if (!(vv > 0.0)) return false;
    col_ = Fv_ - (Fv_.dot(v_) / vv) * v_;
    const double size = col_.norm();
    if (!(size > 1e-12 * Fv_.norm()) || !(size > 0.0)) return false;
    v0_ = v_ / vv;
    w_ = col_ / size;
    return true;
}

}  // namespace spinscape::core::continuation
