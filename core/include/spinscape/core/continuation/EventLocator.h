#pragma once
// Locating a zero of a test function between two consecutive points of a curve, on the curve
// itself (BifurcationKit-style bracketing): every trial point is corrected onto the arc
// through the previous point, so the located point lies inside its bracket by construction.

#include <atomic>
#include <functional>

#include "spinscape/core/continuation/ArcCorrector.h"

namespace spinscape::core::continuation {

struct LocatedZero {
    bool converged = false;  ///< bracket shrunk to tolerance (false: best point so far)
    double sigma = 0.0;      ///< arc distance from stepper.u() along stepper.t()
    Vector u;                ///< the point
    double test_value = 0.0;
    int iterations = 0;
};

/// Test function at a corrected point u; NaN if it cannot be evaluated there.
using ArcTestFunction = std::function<double(const Vector& u)>;

/// Illinois (modified regula falsi) with bisection safeguards on sigma in (0, sigma_end),
/// where psi(0) = psi_start and psi(sigma_end) = psi_end have opposite signs. Converged when
/// the bracket is below tolerance * (1 + |u|_W) in arclength and |Delta p| between the bracket
/// ends is below tolerance * max(1, |p|) for the unknown `parameter_index`.
LocatedZero locateOnArc(ArcStepper& stepper, double sigma_end, double psi_start, double psi_end,
                        const ArcTestFunction& psi, Eigen::Index parameter_index, double tolerance,
                        int max_iterations, const std::atomic<bool>* cancel);

}  // namespace spinscape::core::continuation
