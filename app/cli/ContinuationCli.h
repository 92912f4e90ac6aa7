#pragma once
// Shared pieces of `spinscape continue`, `curve` and `map`: loading the model with --set in
// display units, --free NAME=LO:HI, the continuation options, the start point, the
// one-line summary and the "run" record written into every JSON result (so `curve` can
// reload the model and a run can be reproduced).

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/Arguments.h"
#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/continuation/Branch.h"
#include "spinscape/core/continuation/ContinuationOptions.h"

namespace spinscape::app {

struct LoadedSystem {
    std::shared_ptr<const core::DynamicalSystem> system;
    std::string model;        ///< --model as given
    std::string formulation;  ///< --formulation as given ("" = default)
    core::Vector parameters;  ///< defaults with --set applied, internal units
    core::Vector state;       ///< default state with --set applied, internal units
    std::vector<std::string> sets;  ///< the --set texts
    std::vector<std::string> assigned;  ///< names the command line gave a value
};

/// --model NAME|FILE, --formulation F, --set NAME=VALUE (parameters or states, display units).
LoadedSystem loadSystem(const Arguments& args);

/// A parameter by name with a range, "delta_a=-20:20" (display units) -> internal units.
struct ParameterRange {
    Eigen::Index index = 0;
    std::string name;
    double min = 0.0, max = 0.0;  ///< internal units
};
/// With within_model = true (continue), NAME alone takes the model file's [min, max] and a
/// range outside it is refused, as --set refuses a value outside it.
ParameterRange parseParameterRange(const core::DynamicalSystem& system, const std::string& text,
                                   const std::string& option, bool within_model = false);

/// Option specs and help text shared by the three commands.
std::vector<OptionSpec> continuationOptionSpecs();
extern const char* const kContinuationOptionsHelp;
/// --method, --ds, --ds-min, --ds-max, --max-steps, --tolerance, --detection, --scaling.
core::continuation::ContinuationOptions continuationOptionsFrom(const Arguments& args);

/// Where `--start S` puts the start, before any correction.
struct StartPoint {
    core::Vector state, parameters;  ///< internal units
    std::string note;                ///< what was done, for the summary ("" = nothing to say)
    nlohmann::json record;           ///< provenance, written as "start" in the run record
};
/// --start trivial|default|trim|FILE[#SELECTOR]|inline JSON: a result's point brings its
/// parameters unless --set gave them; trim with --condition performs that flight condition's
/// trim (its solved parameters come along); trim without --condition refuses states set on
/// the command line, which an equilibrium trim would not hold.
StartPoint startPoint(const LoadedSystem& loaded, const Arguments& args, const std::string& start);
/// The --start help lines shared by `continue` and `map`.
extern const char* const kStartHelp;

/// The state as given when it is an equilibrium at the parameters, else corrected by Newton
/// (said in `note`); InputError when Newton does not converge.
core::Vector equilibriumStart(const LoadedSystem& loaded, const core::Vector& state,
                              const core::Vector& parameters, const std::string& start,
                              std::string& note);

/// Fails before any computation if an output path cannot be written.
void checkOutputs(const Arguments& args, const std::vector<std::string>& options);

/// "LP delta_a=2.13 deg p=-95.2 deg/s" for the summary line.
std::string describeSpecialPoint(const core::DynamicalSystem& system,
                                 const core::continuation::SpecialPoint& point,
                                 Eigen::Index free_parameter, Eigen::Index shown_state = -1);

/// RunRecord.h's record for this model: written as "run" in the JSON results.
nlohmann::json runRecord(const std::string& command, const std::vector<std::string>& args,
                         const LoadedSystem& loaded);

/// Number formatting for summaries: 4 significant digits.
std::string shortNumber(double v);

}  // namespace spinscape::app
