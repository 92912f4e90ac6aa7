#pragma once
// Runs one computation of a study: the single way the workstation's worker threads (and any
// batch caller) execute a continuation, curve, simulation or basin. Progress is streamed as
// partial results; a cancel flag stops the run within a step (continuation and curves check
// it before every step and inside event location), and the points computed so far are kept
// with status Cancelled. Numerical trouble and bad input come back as a Failed result with
// the reason: nothing is thrown.

#include <atomic>
#include <functional>

#include "spinscape/core/study/Computation.h"
#include "spinscape/core/study/Result.h"

namespace spinscape::core::study {

struct RunControl {
    const std::atomic<bool>* cancel = nullptr;
    /// Called on the running thread with the result so far (status Running), at most every
    /// `partial_interval_s` and after each finished branch direction.
    std::function<void(const Result&)> on_partial;
    double partial_interval_s = 0.05;
};

Result runComputation(const Computation& computation, const RunControl& control = {});

}  // namespace spinscape::core::study
