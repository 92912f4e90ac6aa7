#pragma once
// The catastrophe map's count grid (`spinscape map --counts`) through runGrid: bands of
// --chunk-rows rows, each row its own warm-start chain (countEquilibriaRow), the rows of a
// band computed on the process's threads, so any partition gives the same counts.

#include <optional>

#include "cli/Arguments.h"
#include "spinscape/core/analysis/CatastropheMap.h"

namespace spinscape::app {

/// The whole grid on the process that writes the outputs; nullopt on other ranks.
std::optional<core::analysis::CountGrid> runCountGrid(const core::DynamicalSystem& system,
                                                      const core::analysis::CountGridOptions& options,
                                                      const Arguments& args);

}  // namespace spinscape::app
