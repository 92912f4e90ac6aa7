#include "spinscape/core/continuation/NormalForms.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>

#include "spinscape/core/continuation/Stability.h"

namespace spinscape::core::continuation {

namespace {
using Complex = std::complex<double>;
using CVector = Eigen::VectorXcd;

double stepAlong(const Vector& x, const Vector& d, double root_of_eps) {
    const double size = d.norm();
    return size > 0.0 ? root_of_eps * (1.0 + x.lpNorm<Eigen::Infinity>()) / size : 0.0;
}

Matrix jacobianAt(const DynamicalSystem& system, const Vector& x, const Vector& p) {
    Matrix J(system.stateCount(), system.stateCount());
    system.jacobianState(x, p, J);
    return J;
}

CVector complexB(const DynamicalSystem& s, const Vector& x, const Vector& p, const CVector& u,
                 const CVector& v) {
    const Vector ur = u.real(), ui = u.imag(), vr = v.real(), vi = v.imag();
    const Vector re = multilinearB(s, x, p, ur, vr) - multilinearB(s, x, p, ui, vi);
    const Vector im = multilinearB(s, x, p, ur, vi) + multilinearB(s, x, p, ui, vr);
    return re.cast<Complex>() + Complex(0.0, 1.0) * im.cast<Complex>();
}

CVector complexC(const DynamicalSystem& s, const Vector& x, const Vector& p, const CVector& u,
                 const CVector& v, const CVector& w) {
    // Trilinear expansion over real and imaginary parts; i^m for m imaginary factors.
    static const Complex kPowers[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    CVector sum = CVector::Zero(u.size());
    for (int mask = 0; mask < 8; ++mask) {
        const Vector a = (mask & 1) ? Vector(u.imag()) : Vector(u.real());
        const Vector b = (mask & 2) ? Vector(v.imag()) : Vector(v.real());
        const Vector c = (mask & 4) ? Vector(w.imag()) : Vector(w.real());
        const int m = ((mask & 1) ? 1 : 0) + ((mask & 2) ? 1 : 0) + ((mask & 4) ? 1 : 0);
        sum += kPowers[m] * multilinearC(s, x, p, a, b, c).cast<Complex>();
    }
    return sum;
}
}  // namespace

Vector multilinearB(const DynamicalSystem& system, const Vector& x, const Vector& p,
                    const Vector& u, const Vector& v) {
    static const double kCubeRootEps = std::cbrt(std::numeric_limits<double>::epsilon());
    const double h = stepAlong(x, v, kCubeRootEps);
    if (h == 0.0 || u.norm() == 0.0) return Vector::Zero(x.size());
    const Matrix Jp = jacobianAt(system, x + h * v, p);
    const Matrix Jm = jacobianAt(system, x - h * v, p);
    return (Jp - Jm) * u / (2.0 * h);
}

Vector multilinearC(const DynamicalSystem& system, const Vector& x, const Vector& p,
                    const Vector& u, const Vector& v, const Vector& w) {
    // Second differences of an (analytic) Jacobian: error O(h^2) + O(eps/h^2), h ~ eps^(1/4).
    static const double kFourthRootEps = std::pow(std::numeric_limits<double>::epsilon(), 0.25);
    const double hv = stepAlong(x, v, kFourthRootEps), hw = stepAlong(x, w, kFourthRootEps);
    if (hv == 0.0 || hw == 0.0 || u.norm() == 0.0) return Vector::Zero(x.size());
    const Matrix D = jacobianAt(system, x + hv * v + hw * w, p) -
                     jacobianAt(system, x + hv * v - hw * w, p) -
                     jacobianAt(system, x - hv * v + hw * w, p) +
                     jacobianAt(system, x - hv * v - hw * w, p);
    return D * u / (4.0 * hv * hw);
}

FoldNormalForm foldNormalForm(const DynamicalSystem& system, const Vector& x, const Vector& p) {
    FoldNormalForm nf;
    const Eigen::Index n = system.stateCount();
    const Matrix J = jacobianAt(system, x, p);
    Eigen::JacobiSVD<Matrix> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
    nf.v = svd.matrixV().col(n - 1);
    nf.w = svd.matrixU().col(n - 1);
    const double wv = nf.w.dot(nf.v);
    if (std::abs(wv) < 1e-10) return nf;  // double zero (BT-like): a is undefined
    nf.w /= wv;
    nf.a = 0.5 * nf.w.dot(multilinearB(system, x, p, nf.v, nf.v));
    nf.valid = std::isfinite(nf.a);
    return nf;
}

HopfNormalForm hopfNormalForm(const DynamicalSystem& system, const Vector& x, const Vector& p) {
    HopfNormalForm nf;
    const Eigen::Index n = system.stateCount();
    const Matrix A = jacobianAt(system, x, p);
    Eigen::EigenSolver<Matrix> right(A, true);
    Eigen::EigenSolver<Matrix> left(A.transpose(), true);
    if (right.info() != Eigen::Success || left.info() != Eigen::Success) return nf;
    Eigen::Index best = -1;
    for (Eigen::Index i = 0; i < n; ++i) {
        const Complex mu = right.eigenvalues()[i];
        if (mu.imag() <= kRealEigenvalueTolerance * (1.0 + std::abs(mu))) continue;
        if (best < 0 || std::abs(mu.real()) < std::abs(right.eigenvalues()[best].real())) best = i;
    }
    if (best < 0) return nf;
    const Complex mu = right.eigenvalues()[best];
    const double omega = mu.imag();
    Eigen::Index adj = 0;
    for (Eigen::Index i = 1; i < n; ++i) {
        if (std::abs(left.eigenvalues()[i] - std::conj(mu)) <
            std::abs(left.eigenvalues()[adj] - std::conj(mu))) {
            adj = i;
        }
    }
    CVector q = right.eigenvectors().col(best);
    q /= q.norm();
    CVector pv = left.eigenvectors().col(adj);  // A^T p = -i omega p
    const Complex pq = pv.dot(q);               // conj(p)^T q
    if (std::abs(pq) < 1e-12) return nf;
    pv *= std::conj(1.0 / pq);                  // now <p, q> = 1
    const CVector qbar = q.conjugate();
    const Eigen::MatrixXcd Ac = A.cast<Complex>();
    const CVector h11 = Eigen::PartialPivLU<Eigen::MatrixXcd>(Ac).solve(
        complexB(system, x, p, q, qbar));
    const Eigen::MatrixXcd shifted =
        Complex(0.0, 2.0 * omega) * Eigen::MatrixXcd::Identity(n, n) - Ac;
    const CVector h20 = Eigen::PartialPivLU<Eigen::MatrixXcd>(shifted).solve(
        complexB(system, x, p, q, q));
    // Kuznetsov (2004) eq. 3.20.
    const Complex c = pv.dot(complexC(system, x, p, q, q, qbar)) -
                      2.0 * pv.dot(complexB(system, x, p, q, h11)) +
                      pv.dot(complexB(system, x, p, qbar, h20));
    nf.frequency = omega;
    nf.lyapunov = c.real() / (2.0 * omega);
    nf.q = q;
    nf.p = pv;
    nf.valid = std::isfinite(nf.lyapunov);
    return nf;
}

}  // namespace spinscape::core::continuation
