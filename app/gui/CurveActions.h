#pragma once
// Actions from a point of a two-parameter fold or Hopf curve (issue 10 item 7): the other
// curve through a codimension-two point where the engine's curve systems meet - at a BT the
// fold curve and the Hopf curve (kappa = omega^2 -> 0) are tangent, at a ZH (fold-Hopf) a fold
// curve crosses a Hopf curve - so the located point is a start of either curve system. The
// Hopf curve from a fold curve's BT runs its Hopf side only (kappa > 0, the engine's Forward
// from a BT); the neutral saddles beyond are not Hopf points.

#include <optional>
#include <string>

#include "gui/Selection.h"
#include "spinscape/core/study/Computation.h"

namespace spinscape::app {

/// The curve computation of the other type from the selected BT or ZH of a curve (same two
/// parameters, ranges and options as the curve it lies on); nullopt with `why` otherwise.
/// True when the point is a BT or ZH of a curve (the points otherCurveAt starts from).
bool startsOtherCurve(const PointValues& v);

std::optional<core::study::Computation> otherCurveAt(const core::study::Study& study, const PointRef& ref,
                                                     std::string& why);

}  // namespace spinscape::app
