#pragma once
// What the branch iterator and the curve iterator share: the step() state machine over their
// implementation (finished, cancelled, first point, next point) and the complex-pair crossing
// test on counts of unstable eigenvalues (Hopf on a branch, zero-Hopf on a fold curve).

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

}  // namespace spinscape::core::continuation::detail
