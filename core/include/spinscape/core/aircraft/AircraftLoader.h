#pragma once
// Loading an aircraft model file (format "spinscape-model", kind "aircraft", version 1, in
// docs/model-format.md): JSON with mass, geometry, limits, atmosphere, propulsion, the
// reference condition and an aerodynamic model, plus CSV tables with declared units.
// Everything is converted to SI and radians on load.

#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "spinscape/core/aircraft/AircraftData.h"
#include "spinscape/core/aircraft/Interpolation.h"
#include "spinscape/core/aircraft/ModelFileReader.h"

namespace spinscape::core {

/// The common header of docs/model-format.md: format, version, kind.
inline constexpr const char* kModelFormatName = "spinscape-model";
inline constexpr const char* kAircraftKind = "aircraft";
/// Older spelling of the header, accepted as an alias (kind then optional).
inline constexpr const char* kAircraftFormatName = "spinscape-aircraft";
inline constexpr int kAircraftFormatVersion = 1;

struct AircraftLoadOptions {
    /// Replaces every table's interpolation (e.g. to compare linear, spline, monotone).
    std::optional<Interpolation> interpolation;
};

/// Loads a model file; tables are read relative to its folder. Throws InputError naming
/// the file and the JSON path (or the CSV file and line) and the problem.
AircraftData loadAircraftData(const std::filesystem::path& json_file, const AircraftLoadOptions& options = {});

/// The same from a parsed document; base_dir resolves table paths, file_label names the
/// document in error messages.
AircraftData parseAircraftData(const nlohmann::json& root, const std::filesystem::path& base_dir,
                               const std::string& file_label, const AircraftLoadOptions& options = {});

/// What an aerodynamics parser gets: the /aerodynamics object and its context.
struct AerodynamicsParseContext {
    const JsonReader& reader;
    const UnitSystem& units;
    const std::filesystem::path& base_dir;
    const ReferenceGeometry& geometry;  ///< already in SI
    const AircraftLoadOptions& options;
};
using AerodynamicsParser =
    std::function<std::shared_ptr<const AerodynamicModel>(const nlohmann::json& aerodynamics,
                                                          const AerodynamicsParseContext& context)>;

/// Registers the parser for /aerodynamics/model == model (e.g. "linear-derivatives").
/// "tables" is built in. Call it before loading (static libraries drop unreferenced
/// self-registering objects, so register explicitly from code that is linked).
void registerAerodynamicsModel(const std::string& model, AerodynamicsParser parser);

/// The parser of the built-in "tables" model (exposed for tests and for reuse).
std::shared_ptr<const AerodynamicModel> parseTableAerodynamics(const nlohmann::json& aerodynamics,
                                                               const AerodynamicsParseContext& context,
                                                               AircraftData* rotary_out = nullptr);

/// resources/models/<name>/<name>.json of the built-in models.
std::filesystem::path builtinModelFile(const std::string& name);

}  // namespace spinscape::core
