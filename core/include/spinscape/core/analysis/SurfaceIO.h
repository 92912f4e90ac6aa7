#pragma once
// File forms of equilibrium surfaces and catastrophe maps (docs/continuation.md, "map").
//
// Surface JSON: {"kind":"equilibrium-surface", "system", "parameter1", "parameter2"
// (names), "lifted_state" (name), "parameters" (base, display units, by name), "rows"
// (parameter 2 values, display), "variables" {states, parameters: name, unit}, "vertices":
// [{"row","branch","point","parameter1","parameter2","state":[display...],"lifted",
// "stability","n_unstable_real","n_unstable_complex"}], "triangles": [[i,j,k]...],
// "fold_curves": [{"type":"LP"|"HB","source","points":[{"parameter1","parameter2",
// "state":[...],"lifted"}], "special_points":[...]}], "branches": [ResultIO branch JSON],
// "options": {...}}. Every number in display units unless named *_internal.
// Surface CSV: one row per vertex: vertex, row, branch, point, every parameter, every state
// (display, name[unit]), stability, n_unstable_real, n_unstable_complex.
// Counts CSV: p1[unit], p2[unit], count, stable_count (one row per grid node).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/analysis/CatastropheMap.h"
#include "spinscape/core/analysis/EquilibriumSurface.h"

namespace spinscape::core::analysis {

nlohmann::json surfaceJson(const DynamicalSystem& system, const EquilibriumSurface& surface);
std::string surfaceCsv(const DynamicalSystem& system, const EquilibriumSurface& surface);
nlohmann::json catastropheMapJson(const DynamicalSystem& system, const CatastropheMap& map);
std::string countsCsv(const DynamicalSystem& system, const CountGrid& grid);

/// Atomic writes (writeFileAtomically); InputError naming the path on failure.
void writeJson(const std::filesystem::path& path, const nlohmann::json& document);
void writeText(const std::filesystem::path& path, const std::string& text);

}  // namespace spinscape::core::analysis
