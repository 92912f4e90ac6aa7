#pragma once
// `spinscape curve --from CURVE.json#BT1`: the curve of a saved `curve --special` result that
// holds a chosen codimension-two point, so the other curve (the Hopf curve at a fold curve's
// BT, the fold curve at a Hopf curve's BT, either at a ZH) starts there in the same two
// parameters and, unless given, their recorded ranges.

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/continuation/Curve.h"

namespace spinscape::app {

struct CurveOfPoint {
    core::continuation::CurveType type = core::continuation::CurveType::Fold;
    std::array<Eigen::Index, 2> free_parameters{0, 1};
    std::size_t curve = 0;  ///< index in the file's /curves
};

/// The curve of `file` (a results JSON) whose special points include `where`
/// ("/special_points/K", /special_points listing each branch's, then each curve's); nullopt
/// when the point lies on a branch or `where` names no special point.
std::optional<CurveOfPoint> curveOfSpecialPoint(const nlohmann::json& file, const std::string& where);

/// The /run/free record of a `continue` result as NAME=LO:HI (display units); nullopt
/// when the run records none.
std::optional<std::string> recordedFreeRange(const nlohmann::json& run);

/// The range NAME=LO:HI a saved run gave `name` (display units, as typed): its `--free` or
/// `--first` argument naming it, else the /run/free of the file its --from came from (the
/// branch a curve started on); nullopt when neither records one.
std::optional<std::string> recordedRange(const nlohmann::json& run, const std::string& name);

}  // namespace spinscape::app
