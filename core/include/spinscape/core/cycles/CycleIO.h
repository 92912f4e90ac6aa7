#pragma once
// CSV and JSON forms of a limit-cycle family, with the conventions of continuation results
// (continuation/ResultIO.h): `name[unit]` columns in display units, JSON values in internal
// and display units, files written atomically.

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/cycles/CycleFamily.h"

namespace spinscape::core::cycles {

/// One row per orbit: `orbit`, every parameter, `period[s]`, per state `NAME_min[unit]`,
/// `NAME_max[unit]`, `NAME_amplitude[unit]` (half the peak-to-peak), `stability`,
/// `n_unstable_real`, `n_unstable_complex`, `trivial_error`, `mu<k>_re`, `mu<k>_im`
/// (the trivial multiplier is mu0), `special` (LPC, PD, NS, HB, EP at its row).
std::string familyCsv(const DynamicalSystem& system, const CycleFamily& family);
void writeFamilyCsv(const std::filesystem::path& path, const DynamicalSystem& system,
                    const CycleFamily& family);

/// {"kind": "cycle-family", system, free parameter, options, stop, start, orbits (each
/// with parameter, period, multipliers, stability, min/max, and with `with_orbits` the
/// orbit sampled at its nodes: t, time[s] and every state in display units),
/// special_points}.
nlohmann::json toJson(const DynamicalSystem& system, const CycleFamily& family,
                      bool with_orbits = true);
nlohmann::json toJson(const CycleOptions& options);

}  // namespace spinscape::core::cycles
