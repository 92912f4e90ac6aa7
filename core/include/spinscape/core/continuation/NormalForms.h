#pragma once
// Normal-form coefficients at codimension-one points, from multilinear forms of f computed by
// differences of the Jacobian (Kuznetsov, Elements of Applied Bifurcation Theory, 3rd ed.,
// sec. 3.5 and 8.7): B(u,v) = D^2 f[u,v], C(u,v,w) = D^3 f[u,v,w].

#include <complex>
#include <limits>

#include "spinscape/core/DynamicalSystem.h"

namespace spinscape::core::continuation {

/// D^2 f(x,p)[u, v] (real), by central differences of jacobianState along v.
Vector multilinearB(const DynamicalSystem& system, const Vector& x, const Vector& p,
                    const Vector& u, const Vector& v);
/// D^3 f(x,p)[u, v, w] (real), by second differences of jacobianState along v and w.
Vector multilinearC(const DynamicalSystem& system, const Vector& x, const Vector& p,
                    const Vector& u, const Vector& v, const Vector& w);

struct FoldNormalForm {
    bool valid = false;  ///< false if F has no isolated zero eigenvalue
    double a = std::numeric_limits<double>::quiet_NaN();  ///< <w, B(v,v)>/2, <w,v> = 1
    Vector v;  ///< F v = 0, |v| = 1
    Vector w;  ///< F^T w = 0, <w, v> = 1
};
/// Fold coefficient at an (approximate) fold (Kuznetsov eq. 3.? / 8.?: x' = a x^2 + ...).
FoldNormalForm foldNormalForm(const DynamicalSystem& system, const Vector& x, const Vector& p);

struct HopfNormalForm {
    bool valid = false;  ///< false if F has no complex pair near the imaginary axis
    double frequency = std::numeric_limits<double>::quiet_NaN();  ///< omega > 0
    /// First Lyapunov coefficient l1 = Re c1 / omega (Kuznetsov eq. 3.20):
    /// l1 = 1/(2 omega) Re[<p, C(q,q,qbar)> - 2 <p, B(q, F^-1 B(q,qbar))>
    ///                      + <p, B(qbar, (2 i omega - F)^-1 B(q,q))>].
    /// q is normalised <q, q> = 1 (as MatCont), so for x' + i y' = (mu + i omega) z + c z|z|^2
    /// with z = x + i y, l1 = 2 Re c / omega; only the sign is invariant. Negative:
    /// supercritical (stable cycle), positive: subcritical.
    double lyapunov = std::numeric_limits<double>::quiet_NaN();
    Eigen::VectorXcd q;  ///< F q = i omega q, |q| = 1
    Eigen::VectorXcd p;  ///< F^T p = -i omega p, <p, q> = conj(p)^T q = 1
};
/// Hopf normal form at an (approximate) Hopf point: uses the complex pair with the smallest
/// |Re| among those with Im > 0.
HopfNormalForm hopfNormalForm(const DynamicalSystem& system, const Vector& x, const Vector& p);

}  // namespace spinscape::core::continuation
