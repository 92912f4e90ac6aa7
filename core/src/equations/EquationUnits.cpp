#include "spinscape/core/equations/EquationUnits.h"

#include <cmath>
#include <utility>

#include "spinscape/core/Error.h"
#include "spinscape/core/Variable.h"

namespace spinscape::core {
namespace {

struct DisplayOption {
    const char* name;
    double per_internal;
};
struct UnitEntry {
    const char* unit;
    std::vector<DisplayOption> displays;  ///< first is the default
};

// Internal units are SI and radians (team rules); angles and rates are shown in degrees.
const std::vector<UnitEntry>& unitTable() {
    static const std::vector<UnitEntry> table = {
        {"1", {{"1", 1.0}}},
        {"rad", {{"deg", kDegPerRad}, {"rad", 1.0}}},
        {"rad/s", {{"deg/s", kDegPerRad}, {"rad/s", 1.0}}},
        {"m", {{"m", 1.0}, {"ft", 1.0 / kMetresPerFoot}, {"km", 1e-3}}},
        {"m/s",
         {{"m/s", 1.0}, {"ft/s", 1.0 / kMetresPerFoot}, {"kt", 3600.0 / 1852.0}, {"km/h", 3.6}}},
        {"s", {{"s", 1.0}}},
        {"1/s", {{"1/s", 1.0}}},
        {"m/s^2", {{"m/s^2", 1.0}, {"ft/s^2", 1.0 / kMetresPerFoot}}},
        {"kg", {{"kg", 1.0}}},
        {"N", {{"N", 1.0}}},
        {"N*m", {{"N*m", 1.0}}},
        {"kg*m^2", {{"kg*m^2", 1.0}}},
        {"kg/m^3", {{"kg/m^3", 1.0}}},
        {"Pa", {{"Pa", 1.0}}},
        {"K", {{"K", 1.0}}},
    };
    return table;
}

std::string joined(const std::vector<std::string>& names) {
    std::string all;
    for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
    return all;
}

}  // namespace

std::vector<std::string> knownInternalUnits() {
    std::vector<std::string> names;
    for (const auto& entry : unitTable()) names.emplace_back(entry.unit);
    return names;
}

UnitConversion resolveUnit(const std::string& unit, const std::optional<std::string>& display_unit,
                           std::optional<double> factor, const std::string& where) {
    if (factor) {
        // A user unit: the file states the conversion itself, so any name is accepted.
        if (!std::isfinite(*factor) || *factor <= 0.0) {
            throw InputError(where + ": display_per_internal must be a finite number > 0");
        }
        if (!display_unit && *factor != 1.0) {
            throw InputError(where + ": display_unit is required when display_per_internal != 1");
        }
        return {unit, display_unit.value_or(unit), *factor};
    }
    for (const auto& entry : unitTable()) {
        if (unit != entry.unit) continue;
        if (!display_unit)
            return {unit, entry.displays.front().name, entry.displays.front().per_internal};
        std::vector<std::string> options;
        for (const auto& d : entry.displays) {
            if (*display_unit == d.name) return {unit, d.name, d.per_internal};
            options.emplace_back(d.name);
        }
        throw InputError(where + ": unknown display unit '" + *display_unit + "' for unit '" +
                         unit + "' (known: " + joined(options) +
                         "; or give display_per_internal for a user unit)");
    }
    throw InputError(where + ": unknown unit '" + unit +
                     "' (known: " + joined(knownInternalUnits()) +
                     "; or give display_per_internal for a user unit)");
}

}  // namespace spinscape::core
