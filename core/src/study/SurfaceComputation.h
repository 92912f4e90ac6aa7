#pragma once
// The equilibrium surface as a study computation (ComputationRunner's Surface case).

#include "spinscape/core/study/ComputationRunner.h"

namespace spinscape::core::study {

/// The surface's rows on the machine's threads, as `spinscape map` runs them (the seeds
/// carried row to row first, then each row's continuation from its own starts, so any
/// partition gives the same rows bit for bit: SurfaceRows.h); the cancel flag is seen before
/// each row and the rows done before the first one missing are kept. Then, with
/// surface_counts, the count grid row by row (each row its own warm-start chain, as the CLI's
/// chunks, so the counts equal `map --counts`).
void runSurfaceComputation(const Computation& computation, const RunControl& control, Result& result);

}  // namespace spinscape::core::study
