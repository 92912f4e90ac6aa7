#include "spinscape/core/cycles/CollocationBasis.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>

#include "spinscape/core/Error.h"

namespace spinscape::core::cycles {

namespace {
// Golub-Welsch: the Gauss-Legendre points on [-1, 1] are the eigenvalues of the symmetric
// Jacobi matrix with off-diagonal k / sqrt(4k^2 - 1); the weights are 2 v_0^2.
void gaussLegendre(int m, Vector& points, Vector& weights) {
    Matrix jacobi = Matrix::Zero(m, m);
    for (int k = 1; k < m; ++k) {
        const double b = k / std::sqrt(4.0 * k * k - 1.0);
        jacobi(k, k - 1) = b;
        jacobi(k - 1, k) = b;
    }
    Eigen::SelfAdjointEigenSolver<Matrix> solver(jacobi);
    points.resize(m);
    weights.resize(m);
    for (int k = 0; k < m; ++k) {
        points[k] = 0.5 * (solver.eigenvalues()[k] + 1.0);  // ascending, mapped to [0, 1]
        const double v0 = solver.eigenvectors()(0, k);
        weights[k] = v0 * v0;  // 2 v0^2 on [-1, 1], halved on [0, 1]
    }
}
}  // namespace

CollocationBasis::CollocationBasis(int ncol) : ncol_(ncol) {
    if (ncol < 1 || ncol > 7) {
        throw InputError("cycle options: ncol must lie in [1, 7], got " + std::to_string(ncol));
    }
    nodes_ = Vector::LinSpaced(ncol + 1, 0.0, 1.0);
    gaussLegendre(ncol, gauss_, weights_);
    values_.resize(ncol, ncol + 1);
    derivatives_.resize(ncol, ncol + 1);
    for (int k = 0; k < ncol; ++k) {
        const double z = gauss_[k];
        for (int i = 0; i <= ncol; ++i) {
            double value = 1.0, slope = 0.0;
            for (int r = 0; r <= ncol; ++r) {
                if (r == i) continue;
                double term = 1.0 / (nodes_[i] - nodes_[r]);
                for (int q = 0; q <= ncol; ++q) {
                    if (q != i && q != r) term *= (z - nodes_[q]) / (nodes_[i] - nodes_[q]);
                }
                slope += term;
                value *= (z - nodes_[r]) / (nodes_[i] - nodes_[r]);
            }
            values_(k, i) = value;
            derivatives_(k, i) = slope;
        }
    }
    // The leading coefficient of l_i is 1 / prod_{r != i}(s_i - s_r); times ncol!.
    highest_.resize(ncol + 1);
    double factorial = 1.0;
    for (int k = 2; k <= ncol; ++k) factorial *= k;
    for (int i = 0; i <= ncol; ++i) {
        double denominator = 1.0;
        for (int r = 0; r <= ncol; ++r) {
            if (r != i) denominator *= nodes_[i] - nodes_[r];
        }
        highest_[i] = factorial / denominator;
    }
}

Vector CollocationBasis::lagrangeAt(double s) const {
    Vector l(ncol_ + 1);
    for (int i = 0; i <= ncol_; ++i) {
        double value = 1.0;
        for (int r = 0; r <= ncol_; ++r) {
            if (r != i) value *= (s - nodes_[r]) / (nodes_[i] - nodes_[r]);
        }
        l[i] = value;
    }
    return l;
}

}  // namespace spinscape::core::cycles
