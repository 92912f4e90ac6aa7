#include "spinscape/core/analysis/EquilibriumSolver.h"

#include <Eigen/LU>
#include <algorithm>
#include <utility>
#include <cmath>
#include <limits>
#include <string>

#include "spinscape/core/Error.h"

namespace spinscape::core::analysis {

namespace {

/// A plain loop: Eigen's allFinite on these 5-12 entry dynamic vectors cost more than the
/// elimination's pivot search (a tenth of a Newton iteration in discovery).
bool allFinite(const Vector& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}

/// A x = b for the small dense systems of equilibria (n <= 12): Gaussian elimination with
/// partial pivoting, in place (A, column-major, is overwritten, b becomes x). Eigen's LU on
/// dynamic-size matrices spent most of its time in block bookkeeping at these sizes (the LU
/// was over half of `continue --discover`), and even this loop on dynamic sizes was a fifth
/// of it: N > 0 compiles it for one size (the same operations in the same order, so the
/// same bits). A pivot at or below n eps times the largest entry of A counts as singular
/// (FullPivLU::isInvertible's threshold).
template <int N>
bool eliminate(double* A, double* b, Eigen::Index n_runtime) {
    const Eigen::Index n = N > 0 ? N : n_runtime;
    auto a = [A, n](Eigen::Index i, Eigen::Index j) -> double& { return A[i + j * n]; };
    // The singular threshold's scan also refuses a non-finite A (one pass instead of two).
    double largest = 0.0;
    for (Eigen::Index k = 0; k < n * n; ++k) {
        if (!std::isfinite(A[k])) return false;
        largest = std::max(largest, std::abs(A[k]));
    }
    const double threshold = largest * static_cast<double>(n) * std::numeric_limits<double>::epsilon();
    if (!(threshold > 0.0)) return false;
    for (Eigen::Index k = 0; k < n; ++k) {
        Eigen::Index pivot = k;
        for (Eigen::Index i = k + 1; i < n; ++i)
            if (std::abs(a(i, k)) > std::abs(a(pivot, k))) pivot = i;
        if (!(std::abs(a(pivot, k)) > threshold)) return false;
        if (pivot != k) {
            for (Eigen::Index j = k; j < n; ++j) std::swap(a(k, j), a(pivot, j));
            std::swap(b[k], b[pivot]);
        }
        for (Eigen::Index i = k + 1; i < n; ++i) {
            const double factor = a(i, k) / a(k, k);
            if (factor == 0.0) continue;
            for (Eigen::Index j = k + 1; j < n; ++j) a(i, j) -= factor * a(k, j);
            b[i] -= factor * b[k];
        }
    }
    for (Eigen::Index k = n - 1; k >= 0; --k) {
        double sum = b[k];
        for (Eigen::Index j = k + 1; j < n; ++j) sum -= a(k, j) * b[j];
        b[k] = sum / a(k, k);
    }
    return true;
}

bool solveInPlace(Matrix& A, Vector& b) {
    double* m = A.data();
    double* v = b.data();
    switch (A.rows()) {
        case 1: return eliminate<1>(m, v, 1);
        case 2: return eliminate<2>(m, v, 2);
        case 3: return eliminate<3>(m, v, 3);
        case 4: return eliminate<4>(m, v, 4);
        case 5: return eliminate<5>(m, v, 5);
        case 6: return eliminate<6>(m, v, 6);
        case 7: return eliminate<7>(m, v, 7);
        case 8: return eliminate<8>(m, v, 8);
        case 9: return eliminate<9>(m, v, 9);
        case 10: return eliminate<10>(m, v, 10);
        case 11: return eliminate<11>(m, v, 11);
        case 12: return eliminate<12>(m, v, 12);
        default: return eliminate<0>(m, v, A.rows());
    }
}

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
}

double EquilibriumSolver::scaledNorm(const Vector& v) const {
    return v.cwiseQuotient(scale_).norm();
}

double EquilibriumSolver::distance(const Vector& a, const Vector& b) const {
    return (a - b).cwiseQuotient(scale_).norm();
}

bool EquilibriumSolver::newtonDirection(const Vector& x, const Vector& p) {
    system_.evaluateWithJacobian(x, p, f_, J_);
    if (!allFinite(f_)) return false;  // a non-finite J_ is refused by the elimination
    dx_ = -f_;
    if (!solveInPlace(J_, dx_)) return false;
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
    for (int it = 1; it <= options_.max_iterations; ++it) {
        result.iterations = it;
        if (!newtonDirection(x, p)) return result;
        // Deflation: the Newton step of g = M f is c * (Newton step of f) with
        // c = 1 / (1 - <grad log M, dx>) (Farrell et al. 2015, sec. 3.2). Only the scalar
        // <grad log M, dx> is needed: summed root by root in Eigen expressions, so an
        // iteration allocates nothing (it runs for every known root at every iteration of
        // every deflated start, most of discovery's time).
        if (!roots.empty()) {
            double grad_dot_dx = 0.0;
            for (const Vector& r : roots) {
                const double dist2 = (x - r).cwiseQuotient(scale_).squaredNorm();
                if (dist2 == 0.0) return result;
                const double dist_p = deflation.power == 2.0 ? dist2 : std::pow(dist2, 0.5 * deflation.power);
                const double m = 1.0 / dist_p + deflation.shift;
                // grad m = -power |d|^(-power-2) d / s  (chain rule through the scaled norm)
                grad_dot_dx += (-deflation.power / (dist_p * dist2) / m) *
                               (x - r).cwiseQuotient(scale_).cwiseQuotient(scale_).dot(dx_);
            }
            const double denom = 1.0 - grad_dot_dx;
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
