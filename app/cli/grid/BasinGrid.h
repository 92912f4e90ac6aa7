#pragma once
// `spinscape basin` through runGrid: the job's fixed chunks (--chunk-cells), each computed
// by runBasin on the process's threads, merged cell for cell into one result.

#include <optional>

#include "cli/Arguments.h"
#include "spinscape/core/simulation/Basin.h"

namespace spinscape::app {

/// The whole job's result on the process that writes the outputs; nullopt on other ranks.
std::optional<core::BasinResult> runBasinGrid(const core::DynamicalSystem& system, const core::BasinJob& job,
                                              const Arguments& args);

}  // namespace spinscape::app
