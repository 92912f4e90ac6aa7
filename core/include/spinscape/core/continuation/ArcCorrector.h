#pragma once
// Building blocks shared by one- and two-parameter continuation: a curve G(u) = 0 with
// G: R^m -> R^(m-1), a Newton corrector on the bordered system [G; <row, u - u_ref> - target]
// (pseudo-arclength when row = W t, Kubicek's local parameter when row = e_j), tangents, and
// the step controller. Storage is allocated once; steps do not touch the heap.

#include <Eigen/LU>
#include <atomic>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/continuation/ContinuationOptions.h"

namespace spinscape::core::continuation {

/// Equations continued along their one-dimensional solution set.
class CurveEquations {
public:
    virtual ~CurveEquations() = default;
    /// m: the number of unknowns (the equations number m - 1, or m for a square system).
    virtual Eigen::Index unknownCount() const = 0;
    virtual Eigen::Index equationCount() const = 0;
    /// G(u) and DG(u) (equationCount x m). Returns false when not evaluable (non-finite).
    virtual bool evaluate(const Vector& u, Vector& G, Matrix& DG) = 0;
    /// Called after a point is accepted (e.g. to update bordering vectors).
    virtual void accept(const Vector& /*u*/) {}
};

struct CorrectorResult {
    bool converged = false;
    int iterations = 0;
};

class ArcCorrector {
public:
    /// weights: w_i = 1 / s_i^2 of the scaled inner product <a, b>_W = sum w_i a_i b_i.
    ArcCorrector(CurveEquations& equations, Vector weights, double tolerance, int max_iterations);

    /// Newton on [G(u); <row, u - u_ref> - target] = 0 from u (in/out). Converged when the
    /// scaled correction is below tolerance * (1 + |u|_W); G and DG are then evaluated at u.
    CorrectorResult correct(const Vector& u_ref, const Vector& row, double target, Vector& u);
    /// Newton on a square system (equationCount == unknownCount).
    CorrectorResult solveSquare(Vector& u);
    /// Evaluates G and DG at u; false if not evaluable.
    bool evaluateAt(const Vector& u);
    /// Tangent at the last evaluated point: [DG; (W t_prev)^T] t = e_m, scaled to |t|_W = 1, so
    /// <t, t_prev>_W > 0 (orientation continuity through folds). det is the determinant of
    /// that matrix: regular at folds, it changes sign at simple branch points (BP test
    /// function). False if singular.
    bool tangent(const Vector& t_prev, Vector& t, double& det);

    double dot(const Vector& a, const Vector& b) const;
    double norm(const Vector& a) const;
    /// Convergence after a Newton step du_ to u (tolerance relative to 1 + |u|).
    bool converged(const Vector& u) const;
    const Vector& weights() const { return weights_; }
    const Vector& residual() const { return G_; }
    const Matrix& jacobian() const { return DG_; }
    CurveEquations& equations() { return equations_; }

private:
    bool factorAndSolve(const Vector& rhs, Vector& x);
    CurveEquations& equations_;
    Vector weights_;
    double tolerance_;
    int max_iterations_;
    Eigen::Index m_;
    Vector G_, rhs_, du_, row_;
    Matrix DG_, A_;
    Eigen::PartialPivLU<Matrix> lu_;
};

/// Outcome of ArcStepper::advance.
enum class ArcStatus { Accepted, Underflow, Singular, Cancelled };

/// Predictor-corrector stepping with adaptive step length (from Newton iterations and the
/// angle between successive tangents) for either method.
class ArcStepper {
public:
    ArcStepper(CurveEquations& equations, Vector weights, const ContinuationOptions& options);

    /// Sets the current (corrected) point, its tangent and the next step length.
    void reset(const Vector& u, const Vector& t, double ds);
    /// Computes the next point from the current one; on Accepted the candidate is available
    /// via next*() until commit(). A step is redone with half the length on Newton failure or
    /// when the tangent turns more than max_angle_rad; below ds_min it gives Underflow.
    ArcStatus advance(const std::atomic<bool>* cancel = nullptr);
    void commit();

    const Vector& u() const { return u_; }
    const Vector& t() const { return t_; }
    const Vector& nextU() const { return u_next_; }
    const Vector& nextT() const { return t_next_; }
    double nextDet() const { return det_next_; }
    double lastStep() const { return ds_used_; }
    double stepLength() const { return ds_; }
    int lastIterations() const { return iterations_; }
    int lastVariable() const { return variable_; }

    /// The point at arc distance sigma from u() along t() (pseudo-arclength corrector): for
    /// locating events between u() and nextU(). Leaves the corrector evaluated there.
    bool pointOnArc(double sigma, Vector& out);
    /// The point near guess (in/out) with unknown j held at value (bound end points).
    bool pointWithFixedUnknown(Eigen::Index j, double value, Vector& guess);
    ArcCorrector& corrector() { return corrector_; }

private:
    Eigen::Index chooseKubicekVariable() const;
    ArcCorrector corrector_;
    ContinuationOptions options_;
    Vector u_, t_, u_next_, t_next_, u_ref_, row_;
    double ds_ = 0.0, ds_used_ = 0.0, det_next_ = 0.0;
    int iterations_ = 0;
    int variable_ = -1;
};

}  // namespace spinscape::core::continuation
