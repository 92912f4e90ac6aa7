#pragma once
// Joins the backward and forward runs from one start point into one run ordered by
// arclength: shared by one-parameter branches and two-parameter bifurcation curves.

#include <algorithm>
#include <utility>

#include "spinscape/core/continuation/SpecialPoint.h"

namespace spinscape::core::continuation::detail {

/// Index i of the backward run becomes nb - 1 - i of the joined run; arclengths and
/// tangents change sign so that the whole run is oriented forward.
inline void remapBackward(SpecialPoint& sp, std::size_t nb) {
    sp.bracket_indices = {nb - 1 - sp.bracket_indices[1], nb - 1 - sp.bracket_indices[0]};
    sp.point_index = nb - 1 - sp.point_index;
    std::swap(sp.bracket[0], sp.bracket[1]);
    sp.bracket_arclength = {-sp.bracket_arclength[1], -sp.bracket_arclength[0]};
    sp.arclength = -sp.arclength;
    if (sp.tangent.size() > 0) sp.tangent = -sp.tangent;
}

/// Run is Branch or Curve: points (with arclength, and a tangent for branches),
/// special_points, start_index, stop_backward/stop_forward, stop_detail.
template <class Run>
Run joinDirections(const Run& backward, const Run& forward) {
    Run joined = forward;
    joined.points.clear();
    joined.special_points.clear();
    const std::size_t nb = backward.points.size();
    for (std::size_t i = nb; i-- > 0;) {
        auto p = backward.points[i];
        p.arclength = -p.arclength;
        if constexpr (requires { p.tangent; }) {
            if (p.tangent.size() > 0) p.tangent = -p.tangent;
        }
        joined.points.push_back(std::move(p));
    }
    for (SpecialPoint sp : backward.special_points) {
        remapBackward(sp, nb);
        joined.special_points.push_back(std::move(sp));
    }
    // The forward run's point 0 is the same corrected start point: keep one copy.
    const std::size_t skip = (nb > 0 && !forward.points.empty()) ? 1 : 0;
    const std::size_t offset = nb > 0 ? nb - skip : 0;
    for (std::size_t i = skip; i < forward.points.size(); ++i) joined.points.push_back(forward.points[i]);
    for (SpecialPoint sp : forward.special_points) {
        // A start on a special point is reported by both runs: keep the backward run's.
        const bool at_start = sp.point_index == 0 && skip == 1;
        const bool known = std::any_of(backward.special_points.begin(), backward.special_points.end(),
                                       [&](const SpecialPoint& b) {
                                           return b.type == sp.type && b.point_index == 0;
                                       });
        if (at_start && known) continue;
        sp.bracket_indices = {sp.bracket_indices[0] + offset, sp.bracket_indices[1] + offset};
        sp.point_index += offset;
        joined.special_points.push_back(std::move(sp));
    }
    std::stable_sort(joined.special_points.begin(), joined.special_points.end(),
                     [](const SpecialPoint& a, const SpecialPoint& b) { return a.arclength < b.arclength; });
    joined.start_index = nb > 0 ? nb - 1 : 0;
    joined.stop_backward = backward.stop_forward;
    joined.stop_forward = forward.stop_forward;
    if (joined.stop_detail.empty()) joined.stop_detail = backward.stop_detail;
    return joined;
}

}  // namespace spinscape::core::continuation::detail
