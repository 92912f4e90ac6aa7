#include "spinscape/core/analysis/EquilibriumSolver.h"

#include <Eigen/LU>
#include <cmath>
#include <string>

#include "spinscape/core/Error.h"

namespace spinscape::core::analysis {

namespace {

bool allFinite(const Vector& v) { return v.allFinite(); }

}  // namespace

Vector displayScale(const DynamicalSystem& system) {
    Vector s(system.stateCount());
    for (Eigen::Index i = 0; i < s.size(); ++i) {
        const double d = system.states()[static_cast<std::size_t>(i)].display_per_internal;
        s[i] = (std::isfinite(d) && d > 0.0) ? 1.0 / d : 1.0;
    }
    return s;
}

EquilibriumSolver::EquilibriumSolver(const DynamicalSystem& system, Vector scale,
                                     NewtonOptions options)
    : system_(system), scale_(std::move(scale)), options_(options) {
    const Eigen::Index n = system.stateCount();
    if (scale_.size() != n)
        throw InputError("equilibrium solver: scale has " + std::to_string(scale_.size()) +
                         " entries, the system has " + std::to_string(n) + " states");
    for (Eigen::Index i = 0; i < n; ++i)
        if (!(std::isfinite(scale_[i]) && scale_[i] > 0.0))
            throw InputError("equilibrium solver: scale of state " + std::to_string(i) +
                             " must be positive and finite");
    if (!(options_.tolerance > 0.0) || options_.max_iterations < 1 || !(options_.max_step > 0.0))
        throw InputError("equilibrium solver: tolerance, max_iterations and max_step must be > 0");
    f_.resize(n);
    dx_.resize(n);
    J_.resize(n, n);
    lu_ = Eigen::FullPivLU<Matrix>(n, n);
}

double EquilibriumSolver::scaledNorm(const Vector& v) const {
    return v.cwiseQuotient(scale_).norm();
}

double EquilibriumSolver::distance(const Vector& a, const Vector& b) const {
    return (a - b).cwiseQuotient(scale_).norm();
}

bool EquilibriumSolver::newtonDirection(const Vector& x, const Vector& p) {
    system_.evaluate(x, p, f_);
    if (!allFinite(f_)) return false;
    system_.jacobianState(x, p, J_);
    if (!J_.allFinite()) return false;
    // Full pivoting: the systems are small (n <= 12) and this tells singular from regular.
    lu_.compute(J_);
    if (!lu_.isInvertible()) return false;
    dx_ = lu_.solve(-f_);
    return allFinite(dx_);
}

NewtonResult EquilibriumSolver::solve(const Vector& x0, const Vector& p) {
    return solveDeflated(x0, p, {}, DeflationOptions{}, 0.0);
}

NewtonResult EquilibriumSolver::solveDeflated(const Vector& x0, const Vector& p,
                                              const std::vector<Vector>& roots,
                                              const DeflationOptions& deflation,
                                              double exclusion) {
    NewtonResult result;
    result.state = x0;
    Vector& x = result.state;
    if (x.size() != system_.stateCount() || !allFinite(x)) return result;
    Vector grad_log_m(x.size());
    for (int it = 1; it <= options_.max_iterations; ++it) {
        result.iterations = it;
        if (!newtonDirection(x, p)) return result;
        // Deflation: the Newton step of g = M f is c * (Newton step of f) with
        // c = 1 / (1 - <grad log M, dx>) (Farrell et al. 2015, sec. 3.2).
        if (!roots.empty()) {
            grad_log_m.setZero();
            for (const Vector& r : roots) {
                const Vector d = (x - r).cwiseQuotient(scale_);
                const double dist2 = d.squaredNorm();
                if (dist2 == 0.0) return result;
                const double dist_p = std::pow(dist2, 0.5 * deflation.power);
                const double m = 1.0 / dist_p + deflation.shift;
                // grad m = -power |d|^(-power-2) d / s  (chain rule through the scaled norm)
                grad_log_m += (-deflation.power / (dist_p * dist2) / m) *
                              d.cwiseQuotient(scale_);
            }
            const double denom = 1.0 - grad_log_m.dot(dx_);
            if (!(std::abs(denom) > 1e-14)) return result;
            dx_ /= denom;
        }
        const double step = scaledNorm(dx_);
        if (step > options_.max_step) dx_ *= options_.max_step / step;
        x += dx_;
        if (!allFinite(x)) return result;
        if (step <= options_.tolerance * (1.0 + scaledNorm(x))) {
            system_.evaluate(x, p, f_);
            result.residual_norm = scaledNorm(f_);
            // The step test alone can pass on a huge Jacobian; demand a small residual too.
            result.converged = std::isfinite(result.residual_norm) &&
                               result.residual_norm <= std::sqrt(options_.tolerance);
            for (const Vector& r : roots)
                if (distance(x, r) <= exclusion) result.converged = false;
            return result;
        }
    }
    system_.evaluate(x, p, f_);
    result.residual_norm = scaledNorm(f_);
    return result;
}

}  // namespace spinscape::core::analysis
