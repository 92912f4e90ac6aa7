#pragma once
// The equations continued: equilibria f(x, lambda) = 0, and the defining systems of fold and
// Hopf points in one (location) or two (curves) free parameters. Each is a CurveEquations
// with analytic structure and second derivatives from differences of the Jacobian.

#include <Eigen/LU>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/continuation/ArcCorrector.h"

namespace spinscape::core::continuation {

/// u = (x, lambda): G = f(x, p with p[k] = lambda), DG = [F, f_lambda].
class BranchEquations final : public CurveEquations {
public:
    BranchEquations(const DynamicalSystem& system, Eigen::Index free_parameter, Vector parameters);
    Eigen::Index unknownCount() const override { return n_ + 1; }
    Eigen::Index equationCount() const override { return n_; }
    bool evaluate(const Vector& u, Vector& G, Matrix& DG) override;
    /// Parameters with the free one set from u.
    const Vector& parametersFor(const Vector& u);
    const Vector& stateFor(const Vector& u);

private:
    const DynamicalSystem& system_;
    Eigen::Index n_, k_;
    Vector p_, x_;
};

/// Minimally augmented fold system (Govaerts 2000; MatCont): u = (x, p_free...),
/// G = (f, g) with [F b; c^T 0][v; g] = [0; 1] and g_z = -w^T F_z v from the adjoint
/// [F^T c; b^T 0][w; g] = [0; 1]. One free parameter: square (fold location); two: a curve.
/// The borders b, c follow the null vectors of the accepted points.
class FoldEquations final : public CurveEquations {
public:
    FoldEquations(const DynamicalSystem& system, std::vector<Eigen::Index> free_parameters,
                  Vector parameters);
    /// Borders from the singular vectors of F at (x, p) (p includes the free values).
    void initialize(const Vector& x, const Vector& p);
    Eigen::Index unknownCount() const override { return n_ + static_cast<Eigen::Index>(k_.size()); }
    Eigen::Index equationCount() const override { return n_ + 1; }
    bool evaluate(const Vector& u, Vector& G, Matrix& DG) override;
    void accept(const Vector& u) override;
    /// From the last evaluation: fold coefficient a = <w, B(v,v)>/2 with |v| = 1, <w,v> = 1.
    double foldCoefficient() const { return fold_coefficient_; }
    /// From the last evaluation: <w, B(v,v)>/(|w||v|^2), the cusp test (MatCont's psi_CP);
    /// unlike a it stays finite through a BT point, where <w, v> = 0.
    double cpTest() const { return cp_test_; }
    /// From the last evaluation: <w, v>/(|w||v|), zero at a Bogdanov-Takens point.
    double btTest() const { return bt_test_; }
    const Vector& nullVector() const { return v_; }
    const Vector& parametersFor(const Vector& u);

private:
    void fullJacobian(const Vector& x, Matrix& out);
    const DynamicalSystem& system_;
    Eigen::Index n_;
    std::vector<Eigen::Index> k_;
    Vector p_, x_, b_, c_, v_, w_, rhs_, sol_, xh_, col_;
    Matrix J_, M_, Jplus_, Jminus_, G_scratch_;
    Vector G_tmp_;
    Matrix DG_tmp_;
    Eigen::PartialPivLU<Matrix> lu_;
    double fold_coefficient_ = 0.0, bt_test_ = 0.0, cp_test_ = 0.0;
};

/// Standard augmented Hopf system (Kuznetsov 3rd ed. sec. 10.2.2): u = (x, v, kappa, p_free..)
/// G = (f, (F^2 + kappa I) v, <v0, v> - 1, <w, v>), kappa = omega^2, w the part of F v
/// orthogonal to v at the last accepted point. This linear closure replaces Kuznetsov's
/// <v0, F v> = 0, which is singular at a BT (kappa = 0); with it the curve passes the BT
/// into neutral saddles (kappa < 0).
class HopfEquations final : public CurveEquations {
public:
    HopfEquations(const DynamicalSystem& system, std::vector<Eigen::Index> free_parameters,
                  Vector parameters);
    /// Initial (v, kappa) from the complex pair of F nearest the imaginary axis at (x, p);
    /// returns the unknown vector u, or an empty vector if F has no complex pair.
    Vector initialize(const Vector& x, const Vector& p);
    /// Start at a Bogdanov-Takens point (a double zero eigenvalue of F at (x, p), e.g. the BT
    /// of a fold curve): kappa = 0 and v the generalised null vector q1 (F q1 = q0, F q0 = 0,
    /// q1 orthogonal to q0), w the part of F v orthogonal to v (why this closure is regular
    /// there: HopfBogdanovTakensStart.cpp). Empty if F has no double zero eigenvalue there.
    Vector initializeAtBogdanovTakens(const Vector& x, const Vector& p);
    Eigen::Index unknownCount() const override {
        return 2 * n_ + 1 + static_cast<Eigen::Index>(k_.size());
    }
    Eigen::Index equationCount() const override { return 2 * n_ + 2; }
    bool evaluate(const Vector& u, Vector& G, Matrix& DG) override;
    void accept(const Vector& u) override;
    const Vector& parametersFor(const Vector& u);
    Eigen::Index stateCount() const { return n_; }

private:
    void directional(const Vector& dir, Matrix& out);
    /// The closure's references from v_ and Fv_ (= F v): v0 = v / |v|^2, w = the part of F v
    /// orthogonal to v, normalised; false (nothing changed) when F v is parallel to v.
    bool updateReferences();
    const DynamicalSystem& system_;
    Eigen::Index n_;
    std::vector<Eigen::Index> k_;
    Vector p_, x_, v_, v0_, Fv_, xh_, col_;
    Matrix J_, Jp_, D1_, D2_, Jplus_, Jminus_;
    Vector w_;  ///< the closure <w, v> = 0: the part of F v orthogonal to v, last accepted
};

}  // namespace spinscape::core::continuation
