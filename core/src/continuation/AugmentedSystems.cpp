#include "spinscape/core/continuation/AugmentedSystems.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <limits>

namespace spinscape::core::continuation {

namespace {
// Step for a difference of the Jacobian along a direction d: cube root of eps, relative to
// the size of x, measured along d (second derivatives B(u, d) = [J(x + h d) - J(x - h d)]u/2h).
double directionalStep(const Vector& x, const Vector& d) {
    static const double kCubeRootEps = std::cbrt(std::numeric_limits<double>::epsilon());
    const double size = d.norm();
    if (!(size > 0.0)) return 0.0;
    return kCubeRootEps * (1.0 + x.lpNorm<Eigen::Infinity>()) / size;
}
}  // namespace

// ---------------------------------------------------------------- equilibria

BranchEquations::BranchEquations(const DynamicalSystem& system, Eigen::Index free_parameter,
                                 Vector parameters)
    : system_(system),
      n_(system.stateCount()),
      k_(free_parameter),
      p_(std::move(parameters)),
      x_(system.stateCount()) {}

bool BranchEquations::evaluate(const Vector& u, Vector& G, Matrix& DG) {
    x_ = u.head(n_);
    p_[k_] = u[n_];
    system_.evaluateWithJacobian(x_, p_, G, DG.leftCols(n_));
    system_.jacobianParameter(x_, p_, k_, DG.col(n_));
    return true;
}

const Vector& BranchEquations::parametersFor(const Vector& u) {
    p_[k_] = u[n_];
    return p_;
}
const Vector& BranchEquations::stateFor(const Vector& u) {
    x_ = u.head(n_);
    return x_;
}

// ---------------------------------------------------------------- folds

FoldEquations::FoldEquations(const DynamicalSystem& system,
                             std::vector<Eigen::Index> free_parameters, Vector parameters)
    : system_(system), n_(system.stateCount()), k_(std::move(free_parameters)),
      p_(std::move(parameters)) {
    const Eigen::Index nz = n_ + static_cast<Eigen::Index>(k_.size());
    x_ = b_ = c_ = v_ = w_ = xh_ = col_ = Vector::Zero(n_);
    rhs_ = sol_ = Vector::Zero(n_ + 1);
    J_ = Matrix::Zero(n_, n_);
    M_ = Matrix::Zero(n_ + 1, n_ + 1);
    Jplus_ = Jminus_ = Matrix::Zero(n_, nz);
    G_tmp_ = Vector::Zero(n_ + 1);
    DG_tmp_ = Matrix::Zero(n_ + 1, nz);
    lu_ = Eigen::PartialPivLU<Matrix>(n_ + 1);
    c_[0] = b_[0] = 1.0;
}

void FoldEquations::initialize(const Vector& x, const Vector& p) {
    p_ = p;
    system_.jacobianState(x, p_, J_);
    Eigen::JacobiSVD<Matrix> svd(J_, Eigen::ComputeFullU | Eigen::ComputeFullV);
    c_ = svd.matrixV().col(n_ - 1);
    b_ = svd.matrixU().col(n_ - 1);
}

const Vector& FoldEquations::parametersFor(const Vector& u) {
    for (size_t i = 0; i < k_.size(); ++i) p_[k_[i]] = u[n_ + static_cast<Eigen::Index>(i)];
    return p_;
}

void FoldEquations::fullJacobian(const Vector& x, Matrix& out) {
    system_.jacobianState(x, p_, out.leftCols(n_));
    for (size_t i = 0; i < k_.size(); ++i) {
        system_.jacobianParameter(x, p_, k_[i], out.col(n_ + static_cast<Eigen::Index>(i)));
    }
}

bool FoldEquations::evaluate(const Vector& u, Vector& G, Matrix& DG) {
    x_ = u.head(n_);
    parametersFor(u);
    system_.evaluate(x_, p_, G.head(n_));
    fullJacobian(x_, Jplus_);
    DG.topRows(n_) = Jplus_;
    J_ = Jplus_.leftCols(n_);
    M_.topLeftCorner(n_, n_) = J_;
    M_.col(n_).head(n_) = b_;
    M_.row(n_).head(n_) = c_.transpose();
    M_(n_, n_) = 0.0;
    lu_.compute(M_);
    rhs_.setZero();
    rhs_[n_] = 1.0;
    sol_ = lu_.solve(rhs_);
    v_ = sol_.head(n_);
    G[n_] = sol_[n_];
    sol_ = lu_.transpose().solve(rhs_);
    w_ = sol_.head(n_);
    if (!v_.allFinite() || !w_.allFinite()) return false;
    // g_z = -w^T (F v)_z, and (F v)_z = d/de [f_z(x + e v)] (one Jacobian difference).
    const double h = directionalStep(x_, v_);
    if (!(h > 0.0)) return false;
    xh_ = x_ + h * v_;
    fullJacobian(xh_, Jplus_);
    xh_ = x_ - h * v_;
    fullJacobian(xh_, Jminus_);
    Jplus_ -= Jminus_;
    Jplus_ /= 2.0 * h;
    DG.row(n_) = -(w_.transpose() * Jplus_);
    col_.noalias() = Jplus_.leftCols(n_) * v_;  // B(v, v)
    const double wv = w_.dot(v_);
    fold_coefficient_ = 0.5 * w_.dot(col_) / (v_.norm() * wv);
    bt_test_ = wv / (w_.norm() * v_.norm());
    cp_test_ = w_.dot(col_) / (w_.norm() * v_.squaredNorm());
    return true;
}

void FoldEquations::accept(const Vector& u) {
    if (!evaluate(u, G_tmp_, DG_tmp_)) return;
    c_ = v_ / v_.norm();
    b_ = w_ / w_.norm();
}

// ---------------------------------------------------------------- Hopf

HopfEquations::HopfEquations(const DynamicalSystem& system,
                             std::vector<Eigen::Index> free_parameters, Vector parameters)
    : system_(system), n_(system.stateCount()), k_(std::move(free_parameters)),
      p_(std::move(parameters)) {
    const Eigen::Index nk = static_cast<Eigen::Index>(k_.size());
    x_ = v_ = v0_ = Fv_ = xh_ = col_ = w_ = Vector::Zero(n_);
    J_ = Matrix::Zero(n_, n_);
    Jp_ = Matrix::Zero(n_, nk);
    D1_ = D2_ = Jplus_ = Jminus_ = Matrix::Zero(n_, n_ + nk);
}

const Vector& HopfEquations::parametersFor(const Vector& u) {
    for (size_t i = 0; i < k_.size(); ++i) p_[k_[i]] = u[2 * n_ + 1 + static_cast<Eigen::Index>(i)];
    return p_;
}

Vector HopfEquations::initialize(const Vector& x, const Vector& p) {
    p_ = p;
    system_.jacobianState(x, p_, J_);
    Eigen::EigenSolver<Matrix> eig(J_, true);
    if (eig.info() != Eigen::Success) return {};
    Eigen::Index best = -1;
    for (Eigen::Index i = 0; i < n_; ++i) {
        const auto mu = eig.eigenvalues()[i];
        if (mu.imag() <= 1e-8 * (1.0 + std::abs(mu))) continue;
        if (best < 0 || std::abs(mu.real()) < std::abs(eig.eigenvalues()[best].real())) best = i;
    }
    if (best < 0) return {};
    const Eigen::VectorXcd q = eig.eigenvectors().col(best);
    Vector a = q.real(), b = q.imag();
    // Rotate q by a phase so Re q is orthogonal to Im q; then <v, F v> = Re(mu)|v|^2 ~ 0.
    const double theta = 0.5 * std::atan2(-2.0 * a.dot(b), a.squaredNorm() - b.squaredNorm());
    Vector a_rot = a * std::cos(theta) - b * std::sin(theta);
    a_rot /= a_rot.norm();
    // The linear closure <w, v> = 0 from the start as well: <v0, F v> = 0 is singular at a
    // BT, where a Hopf curve from an HB then crawls at the smallest step (issue 10).
    v_ = a_rot;
    Fv_.noalias() = J_ * v_;
    if (!updateReferences()) return {};
    const double omega = eig.eigenvalues()[best].imag();
    Vector u(unknownCount());
    u.head(n_) = x;
    u.segment(n_, n_) = a_rot;
    u[2 * n_] = omega * omega;
    for (size_t i = 0; i < k_.size(); ++i) u[2 * n_ + 1 + static_cast<Eigen::Index>(i)] = p[k_[i]];
    return u;
}

void HopfEquations::directional(const Vector& dir, Matrix& out) {
    const double h = directionalStep(x_, dir);
    if (!(h > 0.0)) {
        out.setZero();
        return;
    }
    const Eigen::Index nk = static_cast<Eigen::Index>(k_.size());
    for (int sign : {1, -1}) {
        Matrix& target = sign > 0 ? Jplus_ : Jminus_;
        xh_ = x_ + (sign * h) * dir;
        system_.jacobianState(xh_, p_, target.leftCols(n_));
        for (Eigen::Index i = 0; i < nk; ++i) {
            system_.jacobianParameter(xh_, p_, k_[static_cast<size_t>(i)], target.col(n_ + i));
        }
    }
    out = (Jplus_ - Jminus_) / (2.0 * h);
}

bool HopfEquations::evaluate(const Vector& u, Vector& G, Matrix& DG) {
    const Eigen::Index n = n_, nk = static_cast<Eigen::Index>(k_.size());
    x_ = u.head(n);
    v_ = u.segment(n, n);
    const double kappa = u[2 * n];
    parametersFor(u);
    system_.evaluate(x_, p_, G.head(n));
    system_.jacobianState(x_, p_, J_);
    for (Eigen::Index i = 0; i < nk; ++i) {
        system_.jacobianParameter(x_, p_, k_[static_cast<size_t>(i)], Jp_.col(i));
    }
    Fv_.noalias() = J_ * v_;
    col_.noalias() = J_ * Fv_;
    G.segment(n, n) = col_ + kappa * v_;
    G[2 * n] = v0_.dot(v_) - 1.0;
    G[2 * n + 1] = w_.dot(v_);
    directional(v_, D2_);   // (F v)_z
    directional(Fv_, D1_);  // (F u)_z at fixed u = F v
    D1_.noalias() += J_ * D2_;  // (F F v)_z = F_z (F v) + F (F_z v)
    DG.setZero();
    DG.block(0, 0, n, n) = J_;
    DG.block(0, 2 * n + 1, n, nk) = Jp_;
    DG.block(n, 0, n, n) = D1_.leftCols(n);
    DG.block(n, 2 * n + 1, n, nk) = D1_.rightCols(nk);
    DG.block(n, n, n, n).noalias() = J_ * J_;
    DG.block(n, n, n, n).diagonal().array() += kappa;
    DG.block(n, 2 * n, n, 1) = v_;
    DG.block(2 * n, n, 1, n) = v0_.transpose();
    DG.block(2 * n + 1, n, 1, n) = w_.transpose();
    return true;
}

void HopfEquations::accept(const Vector& u) {
    x_ = u.head(n_);
    v_ = u.segment(n_, n_);
    parametersFor(u);
    system_.jacobianState(x_, p_, J_);
    Fv_.noalias() = J_ * v_;
    updateReferences();
}

}  // namespace spinscape::core::continuation
