#include <algorithm>
#include <cmath>

#include "spinscape/core/continuation/ArcCorrector.h"

namespace spinscape::core::continuation {

namespace {
// Kubicek keeps its continuation variable until another tangent component is clearly larger:
// BACTM ch. VI-C weights the current variable's column so it "remains as the continuation
// parameter unless an actual singularity is encountered".
constexpr double kKubicekHysteresis = 1.5;
}  // namespace

ArcStepper::ArcStepper(CurveEquations& equations, Vector weights,
                       const ContinuationOptions& options)
    : corrector_(equations, std::move(weights), options.newton_tolerance,
                 options.newton_max_iterations),
      options_(options) {
    const Eigen::Index m = equations.unknownCount();
    u_ = t_ = u_next_ = t_next_ = u_ref_ = row_ = Vector::Zero(m);
}

void ArcStepper::reset(const Vector& u, const Vector& t, double ds) {
    u_ = u;
    t_ = t / corrector_.norm(t);
    ds_ = std::clamp(ds, options_.ds_min, options_.ds_max);
    variable_ = -1;
}

Eigen::Index ArcStepper::chooseKubicekVariable() const {
    // The largest scaled tangent component marks the column whose removal leaves the
    // best-conditioned G_k (by Cramer's rule t_k is proportional to det G_k, BACTM eq. 5.8).
    const Vector& w = corrector_.weights();
    Eigen::Index best = 0;
    double best_size = -1.0;
    for (Eigen::Index j = 0; j < t_.size(); ++j) {
        const double size = std::abs(t_[j]) * std::sqrt(w[j]);
        if (size > best_size) {
            best_size = size;
            best = j;
        }
    }
    if (variable_ >= 0 && variable_ < t_.size()) {
        const double current = std::abs(t_[variable_]) * std::sqrt(w[variable_]);
        if (kKubicekHysteresis * current >= best_size) return variable_;
    }
    return best;
}

ArcStatus ArcStepper::advance(const std::atomic<bool>* cancel) {
    while (true) {
        if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) {
            return ArcStatus::Cancelled;
        }
        const double ds = ds_;
        u_next_ = u_ + ds * t_;
        double target = ds;
        Eigen::Index chosen = -1;
        if (options_.method == ContinuationMethod::Kubicek) {
            chosen = chooseKubicekVariable();
            row_.setZero();
            row_[chosen] = 1.0;
            target = ds * t_[chosen];
        } else {
            row_ = (t_.array() * corrector_.weights().array()).matrix();
        }
        const CorrectorResult result = corrector_.correct(u_, row_, target, u_next_);
        bool ok = result.converged && corrector_.tangent(t_, t_next_, det_next_);
        double angle = 0.0;
        if (ok) {
            angle = std::acos(std::clamp(corrector_.dot(t_, t_next_), -1.0, 1.0));
            // A large turn means the step jumped too far along a curved branch (or onto
            // another branch): redo it shorter, unless already at the minimum.
            if (angle > options_.max_angle_rad && ds > 2.0 * options_.ds_min) ok = false;
        }
        if (ok) {
            ds_used_ = ds;
            iterations_ = result.iterations;
            variable_ = static_cast<int>(chosen);
            const int slow = std::max(2, options_.newton_max_iterations - 2);
            if (result.iterations <= 3 && angle < 0.5 * options_.max_angle_rad) {
                ds_ = std::min(ds * options_.step_growth, options_.ds_max);
            } else if (result.iterations >= slow || angle > 0.8 * options_.max_angle_rad) {
                ds_ = std::max(0.6 * ds, options_.ds_min);
            }
            return ArcStatus::Accepted;
        }
        if (ds <= options_.ds_min) return ArcStatus::Underflow;
        ds_ = std::max(0.5 * ds, options_.ds_min);
    }
}

void ArcStepper::commit() {
    u_ = u_next_;
    t_ = t_next_;
    corrector_.equations().accept(u_);
}

bool ArcStepper::pointOnArc(double sigma, Vector& out) {
    out = u_ + sigma * t_;
    row_ = (t_.array() * corrector_.weights().array()).matrix();
    return corrector_.correct(u_, row_, sigma, out).converged;
}

bool ArcStepper::pointWithFixedUnknown(Eigen::Index j, double value, Vector& guess) {
    row_.setZero();
    row_[j] = 1.0;
    u_ref_ = guess;
    return corrector_.correct(u_ref_, row_, value - guess[j], guess).converged;
}

}  // namespace spinscape::core::continuation
