#pragma once
// JSBSim aircraft files (<fdm_config>) as Spinscape aircraft: metrics, mass_balance,
// propulsion (a thrust parameter along the thrusters' axes), aerodynamics (axis blocks
// and function trees). The FCS is not simulated: control-surface positions are the
// model's controls delta_e, delta_a, delta_r. docs/model-format.md, "JSBSim import".

#include <filesystem>
#include <string>

#include "spinscape/core/aircraft/AircraftData.h"

namespace spinscape::core {

/// Reads a JSBSim aircraft file (included files relative to it). Throws InputError
/// "<file>:<line>: <element path>: <problem>" for malformed XML, unknown or unsupported
/// elements and properties, bad tables, cyclic function references, missing files.
/// Elements that cannot affect the equations of motion become AircraftData::warnings.
AircraftData importJsbsim(const std::filesystem::path& file);

/// The root element name of an XML file ("fdm_config", "DAVEfunc", ...), or "" if the
/// file is not XML. Throws InputError for malformed XML.
std::string xmlRootName(const std::filesystem::path& file);

}  // namespace spinscape::core
