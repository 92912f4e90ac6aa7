#pragma once
// What a simulation needs to know about a model beyond its DynamicalSystem: mass properties
// for the energy outputs (BACTM E.9-E.14) and, for ALFLEX, the fixed airspeed of its
// model file (its states are angles and rates only).

#include <limits>
#include <optional>
#include <string>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/simulation/DerivedOutputs.h"

namespace spinscape::core {

struct ModelContext {
    std::optional<InertiaProperties> inertia;
    double reference_speed_mps = std::numeric_limits<double>::quiet_NaN();
};

/// From an aircraft formulation's AircraftData, or from the ALFLEX model file behind a
/// registry name or path; empty for other systems. Never throws (missing data = empty).
ModelContext modelContext(const DynamicalSystem& system, const std::string& model_name_or_path);

}  // namespace spinscape::core
