#pragma once
// The JSON of one trim solution as `spinscape trim` writes it under "result" (and under
// "equilibria" for --multistart): status, reason, residual norm, condition number,
// iterations, stability, state, parameters, outputs, f and eigenvalues. Shared by the
// command and by `spinscape run`'s trim computations, so both write one format.

#include <nlohmann/json.hpp>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/trim/TrimSolver.h"

namespace spinscape::app {

nlohmann::json trimResultJson(const core::DynamicalSystem& system, const core::TrimResult& result);

}  // namespace spinscape::app
