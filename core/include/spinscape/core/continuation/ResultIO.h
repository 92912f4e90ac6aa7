#pragma once
// CSV and JSON forms of continuation results. CSV: one row per point, every parameter and
// state in display units under `name[unit]` headers, then `stability`, `n_unstable_real`,
// `n_unstable_complex`. JSON: branches, curves and special points with every field and the
// options used, so a run can be reproduced. Files are written atomically.

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <utility>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/continuation/Branch.h"
#include "spinscape/core/continuation/Curve.h"

namespace spinscape::core::continuation {

/// CSV text of one or more branches, one row per point. Columns: `branch` (index), `index`
/// (the point's index in the branch, as in the JSON's points and point_index), `arclength`,
/// every parameter, every state (display units), `stability`, `n_unstable_real`,
/// `n_unstable_complex`, `special` (labels of the special points that are this point, joined
/// by '+', else empty; located points are inserted into the branch as points of their own).
std::string branchesCsv(const DynamicalSystem& system, const std::vector<Branch>& branches);
/// CSV of a curve: `index`, `arclength`, every parameter, every state, `frequency[rad/s]`,
/// `kappa`, `lyapunov`, `fold_coefficient`, `stability`, `n_unstable_real`,
/// `n_unstable_complex`, `special` (as for branches).
std::string curveCsv(const DynamicalSystem& system, const Curve& curve);
void writeBranchesCsv(const std::filesystem::path& path, const DynamicalSystem& system,
                      const std::vector<Branch>& branches);
void writeCurveCsv(const std::filesystem::path& path, const DynamicalSystem& system,
                   const Curve& curve);

/// JSON forms. Values in internal units and also, where named `*_display`, display units.
nlohmann::json toJson(const ContinuationOptions& options);
nlohmann::json toJson(const DynamicalSystem& system, const SpecialPoint& point);
nlohmann::json toJson(const DynamicalSystem& system, const Branch& branch);
nlohmann::json toJson(const DynamicalSystem& system, const Curve& curve);
/// {"system":..., "branches":[...], "curves":[...], "special_points":[...all...]}.
nlohmann::json resultsJson(const DynamicalSystem& system, const std::vector<Branch>& branches,
                           const std::vector<Curve>& curves);
void writeResultsJson(const std::filesystem::path& path, const DynamicalSystem& system,
                      const std::vector<Branch>& branches, const std::vector<Curve>& curves);

/// resultsJson with every branch's and curve's "points" left an empty array: the points are
/// most of a result document, and resultPointsText writes them as text without building
/// them as JSON first. Members may be added to the document, but its "branches" and
/// "curves" arrays must stay as they are (the text is keyed by their members' addresses).
nlohmann::json resultsJsonWithoutPoints(const DynamicalSystem& system, const std::vector<Branch>& branches,
                                        const std::vector<Curve>& curves);
/// The text of each "points" member of such a document, for documentText(document, text) in
/// its default layout: the same text documentText(resultsJson(...)) has there, byte for byte.
/// (The type is core::PrerenderedValues of io/JsonText.h, spelt out to keep this header light.)
std::vector<std::pair<const nlohmann::json*, std::string>> resultPointsText(
    const nlohmann::json& document, const std::vector<Branch>& branches, const std::vector<Curve>& curves);

/// Inverses for reproduction and for starting a curve from a saved special point. Throw
/// InputError naming `where` and the JSON path of the bad field.
ContinuationOptions optionsFromJson(const nlohmann::json& j, const std::string& where);
SpecialPoint specialPointFromJson(const nlohmann::json& j, const std::string& where);

}  // namespace spinscape::core::continuation
