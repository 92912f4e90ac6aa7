#include "spinscape/core/continuation/EventLocator.h"

#include <cmath>

namespace spinscape::core::continuation {

namespace {
bool sameSign(double a, double b) { return (a > 0.0) == (b > 0.0); }
}  // namespace

LocatedZero locateOnArc(ArcStepper& stepper, double sigma_end, double psi_start, double psi_end,
                        const ArcTestFunction& psi, Eigen::Index parameter_index, double tolerance,
                        int max_iterations, const std::atomic<bool>* cancel) {
    LocatedZero best;
    double lo = 0.0, hi = sigma_end, f_lo = psi_start, f_hi = psi_end;
    Vector u_lo = stepper.u(), u_hi = stepper.nextU(), u = stepper.u();
    int side = 0;
    const double size = 1.0 + stepper.corrector().norm(stepper.u());
    for (int it = 1; it <= max_iterations; ++it) {
        if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) break;
        double sigma = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        const double width = hi - lo;
        // Safeguard: bisect when the secant falls outside or hugs an end, and every 4th step.
        if (!std::isfinite(sigma) || sigma <= lo + 0.01 * width || sigma >= hi - 0.01 * width ||
            it % 4 == 0) {
            sigma = 0.5 * (lo + hi);
        }
        double f = std::numeric_limits<double>::quiet_NaN();
        if (stepper.pointOnArc(sigma, u)) f = psi(u);
        if (!std::isfinite(f)) {
            // Not evaluable there: bisect towards the start side, which is known good.
            hi = sigma;
            continue;
        }
        best.iterations = it;
        if (f == 0.0) {
            lo = hi = sigma;
            u_lo = u_hi = u;
            f_lo = f_hi = 0.0;
            break;
        }
        if (sameSign(f, f_hi)) {
            hi = sigma;
            f_hi = f;
            u_hi = u;
            if (side == 1) f_lo *= 0.5;
            side = 1;
        } else {
            lo = sigma;
            f_lo = f;
            u_lo = u;
            if (side == -1) f_hi *= 0.5;
            side = -1;
        }
        // Converged when the arclength bracket is narrow; the parameter bracket alone is not
        // enough (at a fold or on a curve where this parameter is stationary it is tiny long
        // before the state is located).
        const double p_scale = std::max(1.0, std::abs(u[parameter_index]));
        const bool narrow = (hi - lo) <= tolerance * size &&
                            std::abs(u_hi[parameter_index] - u_lo[parameter_index]) <=
                                tolerance * p_scale;
        if (narrow) {
            best.converged = true;
            break;
        }
    }
    if (lo == hi) best.converged = true;
    // Report the bracket end with the smaller |psi| (the unhalved values are not kept, so
    // re-evaluate both ends cheaply only when needed: use the interpolated estimate).
    const bool take_lo = std::abs(f_lo) <= std::abs(f_hi);
    best.sigma = take_lo ? lo : hi;
    best.u = take_lo ? u_lo : u_hi;
    best.test_value = take_lo ? f_lo : f_hi;
    return best;
}

}  // namespace spinscape::core::continuation
