// The numbers documented in hopf.json and bautin.json for the continuation engineer: polar
// form of the Hopf normal form, and its first Lyapunov coefficient by the invariant formula
// l1 = Re[<p,C(q,q,qbar)> - 2<p,B(q,A^-1 B(q,qbar))> + <p,B(qbar,(2 i w I - A)^-1 B(q,q))>]/(2w)
// (Kuznetsov 2004, sec. 3.5), computed from the loaded model alone.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <complex>
#include <random>

#include "spinscape/core/equations/EquationModel.h"
#include "SpinscapeTestPaths.h"

namespace spinscape::core {
namespace {

using Complex = std::complex<double>;
using CVector = Eigen::VectorXcd;
using CMatrix = Eigen::MatrixXcd;

std::filesystem::path normalForm(const std::string& name) {
    return std::filesystem::path(SPINSCAPE_RESOURCE_DIR) / "models" / "normal_forms" /
           (name + ".json");
}

// Multilinear forms of f at x0 from differences of the model's Jacobian: B from first and C
// from second differences of J (exact for J quadratic, O(h^2) otherwise).
class MultilinearForms {
  public:
    MultilinearForms(const DynamicalSystem& sys, const Vector& x0, const Vector& p)
        : n_(sys.stateCount()) {
        const double h = 1e-4;
        const auto J = [&](const Vector& x) {
            Matrix out(n_, n_);
            sys.jacobianState(x, p, out);
            return out;
        };
        const auto shifted = [&](Eigen::Index k, double a, Eigen::Index l, double b) {
            Vector x = x0;
            x[k] += a;
            x[l] += b;
            return J(x);
        };
        dJ_.resize(static_cast<std::size_t>(n_));
        d2J_.assign(static_cast<std::size_t>(n_ * n_), Matrix());
        for (Eigen::Index k = 0; k < n_; ++k) {
            dJ_[static_cast<std::size_t>(k)] =
                (shifted(k, h, k, 0) - shifted(k, -h, k, 0)) / (2 * h);
            for (Eigen::Index l = 0; l < n_; ++l) {
                d2J_[static_cast<std::size_t>(k * n_ + l)] =
                    (shifted(k, h, l, h) - shifted(k, h, l, -h) - shifted(k, -h, l, h) +
                     shifted(k, -h, l, -h)) /
                    (4 * h * h);
            }
        }
    }
    CVector B(const CVector& u, const CVector& v) const {
        CVector out = CVector::Zero(n_);
        for (Eigen::Index k = 0; k < n_; ++k)
            out += dJ_[static_cast<std::size_t>(k)].cast<Complex>() * u * v[k];
        return out;
    }
    CVector C(const CVector& u, const CVector& v, const CVector& w) const {
        CVector out = CVector::Zero(n_);
        for (Eigen::Index k = 0; k < n_; ++k) {
            for (Eigen::Index l = 0; l < n_; ++l) {
                out += d2J_[static_cast<std::size_t>(k * n_ + l)].cast<Complex>() * u * v[k] * w[l];
            }
        }
        return out;
    }

  private:
    Eigen::Index n_;
    std::vector<Matrix> dJ_;
    std::vector<Matrix> d2J_;
};

// l1 with <p,q> = 1 and <q,q> = q_norm2.
double firstLyapunov(const DynamicalSystem& sys, const Vector& x0, const Vector& p,
                     double q_norm2) {
    const Eigen::Index n = sys.stateCount();
    Matrix A(n, n);
    sys.jacobianState(x0, p, A);
    Eigen::EigenSolver<Matrix> right(A), left(A.transpose());
    Eigen::Index i = 0, j = 0;
    right.eigenvalues().imag().maxCoeff(&i);
    left.eigenvalues().imag().minCoeff(&j);
    const double omega = right.eigenvalues()[i].imag();
    CVector q = right.eigenvectors().col(i);
    q *= std::sqrt(q_norm2) / q.norm();
    CVector pv = left.eigenvectors().col(j);
    pv /= std::conj(pv.dot(q));  // dot is conjugate-linear in pv: now pv^H q = 1
    const MultilinearForms forms(sys, x0, p);
    const CMatrix Ac = A.cast<Complex>();
    const CVector qbar = q.conjugate();
    const CVector a = Ac.partialPivLu().solve(forms.B(q, qbar));
    const CMatrix shifted = Complex(0.0, 2.0 * omega) * CMatrix::Identity(n, n) - Ac;
    const CVector b = shifted.partialPivLu().solve(forms.B(q, q));
    const Complex value =
        pv.dot(forms.C(q, q, qbar)) - 2.0 * pv.dot(forms.B(q, a)) + pv.dot(forms.B(qbar, b));
    return value.real() / (2.0 * omega);
}

TEST(HopfNormalForm, PolarFormIsExact) {
    // r r' = x x' + y y' = mu r^2 + s r^4 and x y' - y x' = omega r^2 at any point.
    const auto hopf = loadEquationModel(normalForm("hopf"));
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int trial = 0; trial < 100; ++trial) {
        Vector x(2), p(3);
        x << u(rng), u(rng);
        p << u(rng), u(rng), u(rng);
        const Vector f = (*hopf)(x, p);
        const double r2 = x.squaredNorm();
        EXPECT_NEAR(x.dot(f), p[0] * r2 + p[2] * r2 * r2, 1e-12 * (1 + r2 * r2));
        EXPECT_NEAR(x[0] * f[1] - x[1] * f[0], p[1] * r2, 1e-12 * (1 + r2));
    }
}

TEST(HopfNormalForm, FirstLyapunovCoefficientInBothNormalisations) {
    const auto hopf = loadEquationModel(normalForm("hopf"));
    const Vector origin = Vector::Zero(2);
    for (double s : {-1.0, 1.0}) {
        for (double omega : {1.0, 1.7}) {
            Vector p(3);
            p << 0.0, omega, s;
            // <q,q> = 1 (MatCont, Kuznetsov's n-dimensional formula): l1 = 2 s / omega.
            EXPECT_NEAR(firstLyapunov(*hopf, origin, p, 1.0), 2.0 * s / omega, 1e-6)
                << s << " " << omega;
            // <q,q> = 1/2, i.e. complex coordinate z = x + i y: l1 = s / omega.
            EXPECT_NEAR(firstLyapunov(*hopf, origin, p, 0.5), s / omega, 1e-6) << s << " " << omega;
        }
    }
}

TEST(BautinNormalForm, FirstLyapunovCoefficientIsProportionalToBeta2) {
    const auto bautin = loadEquationModel(normalForm("bautin"));
    const Vector origin = Vector::Zero(2);
    for (double beta2 : {-0.7, 0.0, 0.4}) {
        Vector p(3);
        p << 0.0, beta2, -1.0;
        EXPECT_NEAR(firstLyapunov(*bautin, origin, p, 0.5), beta2, 1e-6);
        EXPECT_NEAR(firstLyapunov(*bautin, origin, p, 1.0), 2.0 * beta2, 1e-6);
    }
}

TEST(BogdanovTakensNormalForm, DoubleZeroEigenvalueAtTheOrigin) {
    const auto bt = loadEquationModel(normalForm("bogdanov_takens"));
    Vector x = Vector::Zero(2), p(3);
    p << 0.0, 0.0, -1.0;
    Matrix J(2, 2);
    bt->jacobianState(x, p, J);
    Matrix nilpotent(2, 2);
    nilpotent << 0, 1, 0, 0;
    EXPECT_EQ(J, nilpotent);
    // On the Hopf curve beta1 = 0, beta2 < 0 the origin has eigenvalues +- i sqrt(-beta2).
    p << 0.0, -2.25, -1.0;
    bt->jacobianState(x, p, J);
    const auto eigenvalues = Eigen::EigenSolver<Matrix>(J).eigenvalues();
    EXPECT_NEAR(std::abs(eigenvalues[0].real()), 0.0, 1e-14);
    EXPECT_NEAR(std::abs(eigenvalues[0].imag()), 1.5, 1e-14);
}

}  // namespace
}  // namespace spinscape::core
