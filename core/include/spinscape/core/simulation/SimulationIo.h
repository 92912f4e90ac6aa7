#pragma once
// Files of a simulation: the CSV time history (`t[s]` then `name[unit]` columns in display
// units) and the JSON events report (end reason, events with time and state, run figures).

#include <nlohmann/json.hpp>
#include <string>

#include "spinscape/core/simulation/Simulator.h"

namespace spinscape::core {

/// Writes the history atomically; InputError naming the path when it cannot be written.
void writeHistoryCsv(const std::string& path, const SimulationResult& result);
/// The events report; `run` (model, options used, ...) is stored under "run".
nlohmann::json eventsReport(const SimulationResult& result, const nlohmann::json& run);
void writeEventsJson(const std::string& path, const SimulationResult& result,
                     const nlohmann::json& run);
/// A row of a result as {name: display value}.
nlohmann::json rowToJson(const std::vector<Variable>& columns, const std::vector<double>& row);

}  // namespace spinscape::core
