#pragma once
// Helpers for reading model files (docs/model-format.md): JSON with path-aware errors
// ("f111a.json: /aerodynamics/tables/Cl: ...") and the declared unit system. Shared by
// every model kind (tables, linear derivatives, equations) so their errors read alike.

#include <filesystem>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace spinscape::core {

/// The model file's declared units as factors to SI: value_SI = value_file * factor.
struct UnitSystem {
    std::string length_unit = "m", mass_unit = "kg", force_unit = "N", angle_unit = "rad";
    double length_m = 1.0, mass_kg = 1.0, force_N = 1.0, angle_rad = 1.0;
    double inertia() const { return mass_kg * length_m * length_m; }
    double density() const { return mass_kg / (length_m * length_m * length_m); }
    double speed() const { return length_m; }  ///< time is always seconds
    double acceleration() const { return length_m; }
    bool imperial() const { return length_unit == "ft"; }
};

/// Path-aware access to one JSON document; every failure throws InputError
/// "<file>: <json pointer>: <problem>".
class JsonReader {
public:
    explicit JsonReader(std::string file_label) : file_(std::move(file_label)) {}
    const std::string& file() const { return file_; }

    [[noreturn]] void fail(const std::string& path, const std::string& problem) const;
    /// obj must be an object (else throws); a key neither in allowed nor starting with '_'
    /// (a comment) is recorded as a warning "<file>: <path>/<key>: unknown key ..." (the
    /// shared model-format rule: files written for a later version still load).
    void checkKeys(const nlohmann::json& obj, const std::string& path,
                   std::initializer_list<const char*> allowed) const;
    const nlohmann::json& object(const nlohmann::json& parent, const std::string& path, const char* key) const;
    const nlohmann::json* optionalMember(const nlohmann::json& parent, const char* key) const;
    /// A finite JSON number at parent[key]; errors for missing, non-number values.
    double number(const nlohmann::json& parent, const std::string& path, const char* key) const;
    double numberValue(const nlohmann::json& value, const std::string& path) const;
    std::optional<double> optionalNumber(const nlohmann::json& parent, const std::string& path, const char* key) const;
    std::string string(const nlohmann::json& parent, const std::string& path, const char* key) const;
    std::optional<std::string> optionalString(const nlohmann::json& parent, const std::string& path, const char* key) const;
    bool boolean(const nlohmann::json& parent, const std::string& path, const char* key, bool fallback) const;
    /// A [low, high] pair of numbers with low <= high.
    std::pair<double, double> range(const nlohmann::json& parent, const std::string& path, const char* key) const;

    /// The warnings recorded so far (unknown keys).
    const std::vector<std::string>& warnings() const { return warnings_; }

private:
    std::string file_;
    mutable std::vector<std::string> warnings_;
};

/// Reads and parses a JSON file; a syntax error names the file, line and column.
nlohmann::json readJsonFile(const std::filesystem::path& path);

/// Parses /units: {"length": "m"|"ft", "mass": "kg"|"slug", "force": "N"|"lbf",
/// "angle": "deg"|"rad"}; all four are required.
UnitSystem parseUnitSystem(const nlohmann::json& root, const JsonReader& reader);

/// Factor from an angle unit ("deg", "rad") to radians, or nullopt for an unknown unit.
std::optional<double> angleUnitToRad(const std::string& unit);

}  // namespace spinscape::core
