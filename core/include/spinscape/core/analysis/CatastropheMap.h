#pragma once
// The catastrophe map (BACTM fig. 5.7): fold (and Hopf) curves in the control plane
// (p1, p2) with the number of equilibria in each region, the counts obtained by direct
// solves on a sample grid (multi-start Newton plus deflation at every node, duplicates
// merged), so the curves and the counts validate each other.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/analysis/Discovery.h"
#include "spinscape/core/analysis/EquilibriumSurface.h"

namespace spinscape::core::analysis {

struct CountGridOptions {
    Eigen::Index parameter1 = 0, parameter2 = 1;
    double parameter1_min = 0.0, parameter1_max = 1.0;  ///< internal units
    double parameter2_min = 0.0, parameter2_max = 1.0;
    int steps1 = 41, steps2 = 41;  ///< nodes per axis (>= 2), ends included
    Vector parameters;             ///< base parameters, internal units
    DiscoveryOptions discovery;    ///< starts, deflation, merge tolerance, box
    /// Also start from the roots of the previous node (the grid is swept row by row in a
    /// serpentine, so the previous node is always a neighbour).
    bool warm_start = true;
    /// Count every equilibrium Newton reaches within the states' Variable bounds, not only
    /// those in discovery's box (DiscoveryOptions::accept_outside_box): the map's number is
    /// "equilibria at this control point", and the surface's continuation has no box either.
    bool count_outside_box = true;
    void validate(const DynamicalSystem& system) const;
};

struct CountGrid {
    Eigen::Index parameter1 = 0, parameter2 = 1;
    std::vector<double> parameter1_values, parameter2_values;  ///< internal units
    /// counts(j, i): distinct equilibria at (parameter1_values[i], parameter2_values[j]).
    Eigen::MatrixXi counts;
    Eigen::MatrixXi stable_counts;  ///< of those, how many have every Re(lambda) < 0
    long newton_solves = 0;
};

/// A connected set of grid nodes (4-neighbour) with the same count.
struct MapRegion {
    int count = 0;
    int nodes = 0;
    double parameter1_centroid = 0.0, parameter2_centroid = 0.0;  ///< internal units
};

struct CatastropheMap {
    std::string system_name;
    CountGrid grid;
    std::vector<MapRegion> regions;
    std::vector<SurfaceCurve> curves;  ///< LP/HB curves; their (p1, p2) is the map
    /// Validation: grid edges whose end counts differ, and how many of those are crossed
    /// by an LP curve (a count changes only across a fold, by 2 for a simple one).
    int count_changes = 0;
    int count_changes_on_folds = 0;
};

/// Direct solves at every node. progress(done, total) after each grid row; false cancels
/// (remaining rows keep count -1). InputError for bad options.
CountGrid countEquilibriaGrid(const DynamicalSystem& system, const CountGridOptions& options,
                              const std::function<bool(int, int)>& progress = {});

/// The grid's node values with every count -1 (nothing computed). InputError for bad options.
CountGrid emptyCountGrid(const CountGridOptions& options);

/// Row j of the grid into `grid` (laid out by emptyCountGrid), swept from i = 0 with the
/// warm start carried along this row only, so rows are independent chunks that give the
/// same counts wherever and in whatever order they run (issue 16). Returns the solves spent.
long countEquilibriaRow(const DynamicalSystem& system, const CountGridOptions& options, int j, CountGrid& grid);

/// Connected regions of equal count (nodes with count < 0 are skipped).
std::vector<MapRegion> labelRegions(const CountGrid& grid);

/// Fills count_changes and count_changes_on_folds of a map from its grid and its LP curves
/// (segment intersection of each grid edge with each curve segment in the (p1, p2) plane).
void crossCheckCurves(CatastropheMap& map);

/// The map of a count grid and the surface's LP/HB curves, as every map is made: the regions
/// of equal count labelled and the count changes checked against the folds (above).
CatastropheMap makeCatastropheMap(std::string system_name, CountGrid grid, std::vector<SurfaceCurve> curves);

}  // namespace spinscape::core::analysis
