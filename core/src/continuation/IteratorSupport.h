#pragma once
// What the branch iterator and the curve iterator share: the step() state machine over their
// implementation (finished, cancelled, first point, next point) and the complex-pair crossing
// test on counts of unstable eigenvalues (Hopf on a branch, zero-Hopf on a fold curve).

#include <cmath>

#include "spinscape/core/continuation/ContinuationIterator.h"
#include "spinscape/core/continuation/Stability.h"

namespace spinscape::core::continuation::detail {

/// Impl has finished, reason, started, cancelled(), finish(reason), start(), advance().
template <class Impl>
StepOutcome stepIterator(Impl& s) {
    if (s.finished) {
        StepOutcome out;
        out.stop = s.reason;
        return out;
    }
    if (s.cancelled()) return s.finish(StopReason::Cancelled);
    return s.started ? s.advance() : s.start();
}

/// complexPairMayHaveCrossed for two points known by their unstable real and complex counts.
inline bool pairMayHaveCrossed(int real_a, int complex_a, int real_b, int complex_b) {
    Stability a, b;
    a.n_unstable_real = real_a;
    a.n_unstable_complex = complex_a;
    b.n_unstable_real = real_b;
    b.n_unstable_complex = complex_b;
    return complexPairMayHaveCrossed(a, b);
}

/// A test value at a start this small relative to its value one step on counts as zero: the
/// start sits on the special point to the accuracy of its Newton correction.
inline constexpr double kStartZeroRatio = 1e-6;

enum class Crossing { None, AtNext, Inside };

/// The sign rule of every test function between consecutive points a, b: a zero at a belongs
/// to a (reported with it), a zero at b is a crossing at b, else a strict sign change.
inline Crossing crossing(double a, double b) {
    if (!std::isfinite(a) || !std::isfinite(b) || a == 0.0) return Crossing::None;
    if (b == 0.0) return Crossing::AtNext;
    return (a < 0.0) != (b < 0.0) ? Crossing::Inside : Crossing::None;
}

/// True when a start's test value a is a zero at the start (b: the value one step on).
inline bool zeroAtStart(double a, double b) {
    if (!std::isfinite(a)) return false;
    return a == 0.0 || (std::isfinite(b) && std::abs(a) <= kStartZeroRatio * std::abs(b));
}

}  // namespace spinscape::core::continuation::detail
