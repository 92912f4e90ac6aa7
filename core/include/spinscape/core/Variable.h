#pragma once
// A named, united quantity of a dynamical system: a state, a parameter or a derived output.

#include <limits>
#include <string>

namespace spinscape::core {

/// One state, parameter or output of a DynamicalSystem.
/// Values are stored internally in SI units and radians (`unit`); the user sees
/// `display_unit`, obtained by multiplying by `display_per_internal`
/// (e.g. 180/pi for rad -> deg, 1/0.3048 for m/s -> ft/s in an imperial model).
struct Variable {
    std::string name;             ///< identifier in the seeds' vocabulary: "alpha", "p", "delta_e"
    std::string unit;             ///< internal unit: "rad", "rad/s", "m/s", "m", "1", ...
    std::string display_unit;     ///< unit shown to the user and used on the command line
    double display_per_internal = 1.0;  ///< display value = internal value * this
    double default_value = 0.0;   ///< internal units
    double lower = -std::numeric_limits<double>::infinity();  ///< allowed range, internal units
    double upper = std::numeric_limits<double>::infinity();
    std::string description;

    double toDisplay(double internal) const { return internal * display_per_internal; }
    double fromDisplay(double display) const { return display / display_per_internal; }
    /// "alpha[deg]": the CSV header form used in every output file.
    std::string header() const { return name + "[" + display_unit + "]"; }
};

/// Conversion factors used when building Variables.
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegPerRad = 180.0 / kPi;
inline constexpr double kMetresPerFoot = 0.3048;

}  // namespace spinscape::core
