#pragma once
// The model options every model command shares (trim, eval, describe, continuation,
// simulation): --model NAME|FILE, --formulation F, --set NAME=VALUE (parameters or states)
// and --state NAME=VALUE (states only), values in the display units `describe` lists.
// Also JSON helpers that write named values in display units and `--output FILE` atomically.

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/Arguments.h"
#include "spinscape/core/DynamicalSystem.h"

namespace spinscape::app {

/// A loaded model with the command line's values applied.
struct ModelSelection {
    std::shared_ptr<const core::DynamicalSystem> system;
    std::string model;        ///< --model as given
    std::string formulation;  ///< --formulation as given ("" = the model's default)
    core::Vector state;       ///< default state with --set/--state applied, internal units
    core::Vector parameters;  ///< defaults with --set applied, internal units
    std::vector<std::string> assigned;  ///< names given a value on the command line
    std::vector<std::string> texts;     ///< the --set/--state texts, for run records
    std::string description;            ///< the model file's "description"

    bool wasAssigned(const std::string& name) const;
};

/// Loads a model (core::loadModelWithInfo) and prints its load warnings (unknown keys) on
/// stderr, each once per process however often the model is loaded.
std::shared_ptr<const core::DynamicalSystem> loadModelReporting(const std::string& model,
                                                                const std::string& formulation,
                                                                std::string* description = nullptr);

/// --model, --formulation, --set (repeatable), --state (repeatable), --allow-outside-paths.
std::vector<OptionSpec> modelOptionSpecs();
/// Help lines for --model and --formulation (with examples).
extern const char* const kModelSelectionHelp;
/// Help lines for --set and --state (units and examples).
extern const char* const kModelValuesHelp;
/// Both of the above.
extern const char* const kModelOptionsHelp;
/// A command's help text with its "%MODEL%" line replaced by kModelOptionsHelp.
std::string withModelOptionsHelp(const std::string& help);

/// Throws InputError "unexpected argument 'X' (see --help)" for a word that is not an
/// option, e.g. "V=500" after "--set h=20000" with the second --set forgotten.
void rejectPositionals(const Arguments& args);

/// Loads --model (required) under --formulation and applies --set and --state. Throws
/// InputError naming the option and the unknown name (listing the candidates) or bad value.
ModelSelection selectModel(const Arguments& args);

/// Applies one "NAME=VALUE" (display units) to x or p. `option` names it in errors.
void applyAssignment(const core::DynamicalSystem& system, const std::string& text,
                     const std::string& option, bool allow_parameters, core::Vector& x,
                     core::Vector& p, std::string* name_out = nullptr);

/// {"name[unit]": display value, ...} in the order of vars.
nlohmann::json namedValues(const std::vector<core::Variable>& vars, const core::Vector& values);
/// The rates of the states: {"alpha_dot[deg/s]": ...}.
nlohmann::json namedRates(const std::vector<core::Variable>& states, const core::Vector& f);

/// Writes json (indented) to --output FILE atomically, or to stdout without --output.
void writeJson(const Arguments& args, const nlohmann::json& json);

}  // namespace spinscape::app
