#pragma once
// Units of equation-model quantities: the internal unit the expressions are written in and
// the display unit the user sees (Variable::display_per_internal converts).

#include <optional>
#include <string>
#include <vector>

namespace spinscape::core {

/// How one quantity is stored (unit) and shown (display_unit = internal * factor).
struct UnitConversion {
    std::string unit;
    std::string display_unit;
    double display_per_internal = 1.0;
};

/// Resolves a declared unit. Known internal units: "1", "rad" (shown in deg), "rad/s"
/// (deg/s), "m" (m; or ft, km), "m/s" (m/s; or ft/s, kt, km/h), "s", and a few SI units
/// shown as themselves ("1/s", "m/s^2", "kg", "N", "N*m", "kg*m^2", "kg/m^3", "Pa", "K").
/// display_unit selects one of the known displays of that unit (default: the first).
/// With an explicit factor any unit string is accepted as a user unit (factor finite > 0).
/// Throws InputError "where: unknown unit ..." listing the known units, or
/// "where: unknown display unit ..." listing those of the unit.
UnitConversion resolveUnit(const std::string& unit, const std::optional<std::string>& display_unit,
                           std::optional<double> factor, const std::string& where);

/// The internal units resolveUnit knows, for messages and documentation.
std::vector<std::string> knownInternalUnits();

}  // namespace spinscape::core
