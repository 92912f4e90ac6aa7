#include "spinscape/core/continuation/ArcCorrector.h"

#include <cmath>

namespace spinscape::core::continuation {

ArcCorrector::ArcCorrector(CurveEquations& equations, Vector weights, double tolerance,
                           int max_iterations)
    : equations_(equations),
      weights_(std::move(weights)),
      tolerance_(tolerance),
      max_iterations_(max_iterations),
      m_(equations.unknownCount()),
      G_(equations.equationCount()),
      rhs_(m_),
      du_(m_),
      row_(m_),
      DG_(equations.equationCount(), m_),
      A_(m_, m_),
      lu_(m_) {}

double ArcCorrector::dot(const Vector& a, const Vector& b) const {
    return (a.array() * b.array() * weights_.array()).sum();
}
double ArcCorrector::norm(const Vector& a) const { return std::sqrt(dot(a, a)); }

bool ArcCorrector::converged(const Vector& u) const {
    // The last Newton step and the residual are small relative to the iterate's size.
    const double size = 1.0 + norm(u);
    return norm(du_) <= tolerance_ * size && G_.lpNorm<Eigen::Infinity>() <= 1e3 * tolerance_ * size;
}

bool ArcCorrector::evaluateAt(const Vector& u) {
    if (!equations_.evaluate(u, G_, DG_)) return false;
    return G_.allFinite() && DG_.allFinite();
}

bool ArcCorrector::factorAndSolve(const Vector& rhs, Vector& x) {
    lu_.compute(A_);
    // PartialPivLU never fails outright; a zero or tiny pivot shows up as a non-finite or
    // enormous solution, which the callers reject.
    x = lu_.solve(rhs);
    return x.allFinite();
}

CorrectorResult ArcCorrector::correct(const Vector& u_ref, const Vector& row, double target,
                                      Vector& u) {
    CorrectorResult result;
    const Eigen::Index neq = DG_.rows();
    if (!evaluateAt(u)) return result;
    // Already a solution (e.g. a start exactly on a fold or BP, where the system with the
    // parameter held is singular): nothing to correct.
    const double size = 1.0 + norm(u);
    if (G_.lpNorm<Eigen::Infinity>() <= 1e-3 * tolerance_ * size &&
        std::abs(row.dot(u - u_ref) - target) <= 1e-3 * tolerance_ * size) {
        du_.setZero();
        result.converged = true;
        return result;
    }
    for (int it = 1; it <= max_iterations_; ++it) {
        A_.topRows(neq) = DG_;
        A_.row(m_ - 1) = row.transpose();
        rhs_.head(neq) = -G_;
        rhs_[m_ - 1] = -(row.dot(u - u_ref) - target);
        if (!factorAndSolve(rhs_, du_)) return result;
        u += du_;
        result.iterations = it;
        if (!evaluateAt(u)) return result;
        if (converged(u)) {
            result.converged = true;
            return result;
        }
        if (norm(du_) > 1e6 * (1.0 + norm(u))) return result;  // diverging: let the step halve
    }
    return result;
}

CorrectorResult ArcCorrector::solveSquare(Vector& u) {
    CorrectorResult result;
    if (!evaluateAt(u)) return result;
    for (int it = 1; it <= max_iterations_ + 5; ++it) {
        A_ = DG_;
        rhs_ = -G_;
        if (!factorAndSolve(rhs_, du_)) return result;
        u += du_;
        result.iterations = it;
        if (!evaluateAt(u)) return result;
        if (converged(u)) {
            result.converged = true;
            return result;
        }
    }
    return result;
}

bool ArcCorrector::tangent(const Vector& t_prev, Vector& t, double& det) {
    const Eigen::Index neq = DG_.rows();
    A_.topRows(neq) = DG_;
    A_.row(m_ - 1) = (t_prev.array() * weights_.array()).matrix().transpose();
    rhs_.setZero();
    rhs_[m_ - 1] = 1.0;
    if (!factorAndSolve(rhs_, t)) return false;
    det = lu_.determinant();
    const double size = norm(t);
    if (!(size > 0.0) || !std::isfinite(size) || !std::isfinite(det)) return false;
    t /= size;
    return true;
}

}  // namespace spinscape::core::continuation
