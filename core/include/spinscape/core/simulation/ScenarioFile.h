#pragma once
// The schedule/scenario file (JSON, format "spinscape-scenario" version 1; docs/simulation.md):
// model, parameter settings, initial condition, duration, integrator, control channels,
// events and a spin reference state. Read in two phases: readScenarioFile checks the
// structure; the build* functions resolve names and display units against a system.
// Every error names the file and the JSON path.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/simulation/ControlSchedule.h"
#include "spinscape/core/simulation/DerivedOutputs.h"
#include "spinscape/core/simulation/Events.h"
#include "spinscape/core/simulation/Integrator.h"

namespace spinscape::core {

struct ScenarioFile {
    std::string file;         ///< path, for messages
    nlohmann::json document;  ///< the parsed file
    std::string description;
    std::string model;        ///< registry name or model file (may be empty)
    std::string formulation;  ///< may be empty (model default)
    std::vector<std::pair<std::string, double>> set;  ///< parameters, display units
    std::optional<double> duration;         ///< [s]
    std::optional<double> output_interval;  ///< [s]
    std::optional<IntegratorOptions> integrator;
};

/// Parses and checks the structure (keys, types, input types). Throws InputError.
ScenarioFile readScenarioFile(const std::string& path);
/// Same from a document already in memory; `file` names it in messages.
ScenarioFile parseScenario(const nlohmann::json& document, const std::string& file);

/// The "controls" section resolved against a system (display units -> internal).
ControlSchedule buildSchedule(const ScenarioFile& scenario, const DynamicalSystem& system);
/// Applies the "events" section onto options (defaults stay where keys are absent).
void applyEvents(const ScenarioFile& scenario, const DynamicalSystem& system,
                 EventOptions& options);
/// The "spin_state" section (BACTM E.13 DSPIN reference), if present.
std::optional<SpinReference> buildSpinReference(const ScenarioFile& scenario,
                                                const DynamicalSystem& system);
/// The "initial" section as given (trim spec / state values / file), or null.
const nlohmann::json* initialSection(const ScenarioFile& scenario);

/// display_per_internal of a state, parameter or derived column name (deg for angles and
/// rates, the model's speed/length units for V/h/x/y, 1 otherwise).
double displayScale(const DynamicalSystem& system, const std::string& name);

}  // namespace spinscape::core
