#pragma once
// Starting a command from a point of an earlier result (docs/pipeline.md): FILE[#SELECTOR]
// or inline JSON names the point (core/io/ResultSelector.h); its states and parameters
// replace the model's defaults, except the values the command line assigned (--set,
// --state); the record says which value came from where. Also the flight-condition options
// that `trim` and `--start trim` share.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/Arguments.h"
#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/io/ResultSelector.h"
#include "spinscape/core/trim/TrimConditions.h"

namespace spinscape::app {

struct ResultStart {
    core::SelectedPoint point;
    core::Vector state, parameters;  ///< internal units, command-line values kept
    /// {"option", "reference", "file" (absolute), "selector", "point", "label", "t",
    ///  "state", "parameters" (internal units, as used), "values": {name: "start" |
    ///  "command line" | "default"}}
    nlohmann::json record;
};

/// Reads the point `reference` names (the option names it in errors). A result file (not a
/// plain {"state": ...} object) must give every state of the system, so that a point of
/// another formulation is refused rather than half applied.
ResultStart startFromResult(const std::string& option, const std::string& reference,
                            const core::DynamicalSystem& system, const core::Vector& state,
                            const core::Vector& parameters,
                            const std::vector<std::string>& assigned);

/// {"state", "parameters"} (internal units) and {"state_display", "parameters_display"}
/// ({"name[unit]": value}) of a start as used, for its record.
nlohmann::json startValues(const core::DynamicalSystem& system, const core::Vector& state,
                           const core::Vector& parameters);

/// --condition, --gamma, --bank, --load-factor, --roll-rate.
std::vector<OptionSpec> trimConditionSpecs();
extern const char* const kTrimConditionHelp;
/// The trim those options ask for (`fallback` when --condition is absent); V is held at the
/// state's value when the command line assigned it.
core::TrimSpec trimSpecFrom(const Arguments& args, const core::DynamicalSystem& system,
                            const core::Vector& state, bool v_assigned,
                            const std::string& fallback);

}  // namespace spinscape::app
