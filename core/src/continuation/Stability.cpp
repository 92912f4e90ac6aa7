#include "spinscape/core/continuation/Stability.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spinscape::core::continuation {

Stability classifyStability(const Eigen::VectorXcd& eigenvalues) {
    Stability s;
    int complex_unstable_members = 0;  // both members of a pair are counted here
    int complex_critical_members = 0;
    for (Eigen::Index i = 0; i < eigenvalues.size(); ++i) {
        const std::complex<double> mu = eigenvalues[i];
        const double size = 1.0 + std::abs(mu);
        const bool is_real = std::abs(mu.imag()) <= kRealEigenvalueTolerance * size;
        if (std::abs(mu.real()) <= kCriticalEigenvalueTolerance * size) {
            if (is_real) {
                ++s.n_critical_real;
            } else {
                ++complex_critical_members;
            }
        } else if (mu.real() > 0.0) {
            if (is_real) {
                ++s.n_unstable_real;
            } else {
                ++complex_unstable_members;
            }
        }
    }
    s.n_unstable_complex = (complex_unstable_members + 1) / 2;
    s.n_critical_complex = (complex_critical_members + 1) / 2;
    // BACTM ch. VI-B: U per real unstable root, L per unstable complex pair, U's first; then C
    // per eigenvalue or pair on the axis (not in the seed: its S means "all stable").
    // (Built character by character: GCC 12's -Wrestrict misfires on string::append(n, c).)
    s.label.clear();
    for (int i = 0; i < s.n_unstable_real; ++i) s.label.push_back('U');
    for (int i = 0; i < s.n_unstable_complex; ++i) s.label.push_back('L');
    for (int i = 0; i < s.n_critical_real + s.n_critical_complex; ++i) s.label.push_back('C');
    if (s.label.empty()) s.label.push_back('S');
    return s;
}

EigenvalueSolver::EigenvalueSolver(Eigen::Index n) : solver_(n), values_(n) {
    // Eigen 3.4 leaves RealSchur::m_info unset until the first compute(), so copying a fresh
    // solver reads an indeterminate enum (UBSan). One compute on zeros sets every member.
    const Eigen::Index size = std::max<Eigen::Index>(n, 1);
    solver_.compute(Matrix::Zero(size, size), false);
    values_.setZero();
}

bool EigenvalueSolver::compute(const Matrix& F, bool with_eigenvectors) {
    if (values_.size() != F.rows()) values_.resize(F.rows());
    if (!F.allFinite()) {
        values_.setConstant(std::complex<double>(std::numeric_limits<double>::quiet_NaN(), 0.0));
        return false;
    }
    solver_.compute(F, with_eigenvectors);
    if (solver_.info() != Eigen::Success) {
        values_.setConstant(std::complex<double>(std::numeric_limits<double>::quiet_NaN(), 0.0));
        return false;
    }
    values_ = solver_.eigenvalues();
    return true;
}

double hopfCrossingTest(EigenvalueSolver& solver, const Matrix& F, int unstable_pairs_before) {
    if (!solver.compute(F, false)) return std::numeric_limits<double>::quiet_NaN();
    const Eigen::VectorXcd& mu = solver.eigenvalues();
    double nearest = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < mu.size(); ++i) {
        if (std::abs(mu[i].imag()) <= kRealEigenvalueTolerance * (1.0 + std::abs(mu[i]))) continue;
        nearest = std::min(nearest, std::abs(mu[i].real()));
    }
    if (!std::isfinite(nearest)) return std::numeric_limits<double>::quiet_NaN();
    const int count = classifyStability(mu).n_unstable_complex;
    return count == unstable_pairs_before ? -nearest : nearest;
}

bool complexPairMayHaveCrossed(const Stability& a, const Stability& b) {
    const int total_a = a.n_unstable_real + 2 * a.n_unstable_complex;
    const int total_b = b.n_unstable_real + 2 * b.n_unstable_complex;
    return a.n_unstable_complex != b.n_unstable_complex && total_a != total_b;
}

double criticalPairOffset(const Eigen::VectorXcd& eigenvalues, const Matrix& F) {
    const double omega_min = 1e-6 * (1.0 + F.norm());
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < eigenvalues.size(); ++i) {
        const std::complex<double> mu = eigenvalues[i];
        if (!(std::abs(mu.imag()) > omega_min)) continue;
        best = std::min(best, std::abs(mu.real()) / std::abs(mu));
    }
    return best;
}

}  // namespace spinscape::core::continuation
