#pragma once
// Equilibrium surfaces (BACTM ch. V-VI, figs 5.6-5.7; issue 4 item 6): one-parameter branches
// in parameter 1 over a grid of parameter 2, assembled into a triangulated, possibly
// multi-valued sheet, with the fold (LP) and Hopf (HB) curves lying on it. Plain data that
// render/ can draw: the vertical axis is one chosen state ("the state to lift").
//
// Triangulation (assembleSurface): branches of neighbouring rows are paired when each is the
// other's nearest (mean scaled distance of arclength-resampled points). A pair is stitched
// like contour lines: both polylines are oriented the same way, split at their turning
// points in parameter 1 (the folds of the sheet), and parameterised by arclength fraction
// per piece when both have the same number of turning points (so fold lines are matched to
// fold lines), by arclength fraction over the whole branch otherwise; the zipper then always
// advances the side whose next fraction is smaller. Limits: where folds are born between two
// rows (near a cusp point) the whole-branch fraction is used and triangles of that strip may
// cross the fold; isolas that close within one row are stitched as open curves.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/analysis/BranchDiscovery.h"
#include "spinscape/core/continuation/Branch.h"
#include "spinscape/core/continuation/SpecialPoint.h"

namespace spinscape::core::analysis {

struct SurfaceVertex {
    Vector state;               ///< internal units
    double parameter1 = 0.0;    ///< internal units
    double parameter2 = 0.0;
    continuation::Stability stability;
    int row = 0;     ///< index into EquilibriumSurface::parameter2_values
    int branch = 0;  ///< index into EquilibriumSurface::branches
    int point = 0;   ///< index into that branch's points
};

struct SurfaceCurvePoint {
    Vector state;
    double parameter1 = 0.0, parameter2 = 0.0;
};

/// How a curve on the surface was obtained.
enum class SurfaceCurveSource {
    TwoParameter,  ///< two-parameter LP/HB continuation (CurveIterator), from a located point
    Located,       ///< located LP/HB points of the rows' branches, chained row to row
};

struct SurfaceCurve {
    continuation::SpecialPointType type = continuation::SpecialPointType::LP;  ///< LP or HB
    SurfaceCurveSource source = SurfaceCurveSource::Located;
    std::vector<SurfaceCurvePoint> points;
    /// Codimension-two points on the curve (CP, BT, GH, ZH) when TwoParameter.
    std::vector<continuation::SpecialPoint> special_points;
};

struct EquilibriumSurface {
    std::string system_name;
    Eigen::Index parameter1 = 0, parameter2 = 1;  ///< system parameter indices
    Eigen::Index lifted_state = 0;                ///< state index of the vertical axis
    Vector parameters;  ///< base parameters (internal); entries 1 and 2 are varied
    std::vector<double> parameter2_values;        ///< the rows, internal units
    std::vector<continuation::Branch> branches;   ///< every branch of every row
    std::vector<int> branch_row;                  ///< row of each branch
    std::vector<BranchOrigin> branch_origin;
    std::vector<SurfaceVertex> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;  ///< indices into vertices
    std::vector<SurfaceCurve> fold_curves;  ///< LP and HB curves on the sheet

    /// The lifted state's value at vertex i (internal units).
    double lifted(std::size_t i) const { return vertices[i].state[lifted_state]; }
};

/// Builds vertices and triangles from the given branches (rows given by branch_row, sorted
/// or not) as described above; keeps fold_curves as given. scale: per-state scale of the
/// matching distance; parameter1_scale that of parameter 1. Pure: no equations are solved.
void assembleSurface(EquilibriumSurface& surface, const Vector& scale, double parameter1_scale);

/// Located LP and HB points of the rows' branches chained into curves: a point is linked to
/// the point of the same type in the next row that is its mutual nearest neighbour in
/// scaled (parameter1, state) space. Single points (no partner) become one-point curves.
std::vector<SurfaceCurve> chainLocatedPoints(const EquilibriumSurface& surface, const Vector& scale,
                                             double parameter1_scale);

}  // namespace spinscape::core::analysis
