#pragma once
// Computes an EquilibriumSurface: for each value of parameter 2, the branches in parameter 1
// from the seeds (each seed is carried from row to row by Newton at the new parameter 2, so
// a sheet is followed as parameter 2 changes) and, optionally, from multi-start/deflation
// discovery; then the fold and Hopf curves on the sheet by two-parameter continuation from
// the located LP/HB points (or by chaining the located points of the rows).

#include <atomic>
#include <functional>
#include <memory>
#include <optional>

#include "spinscape/core/analysis/BranchDiscovery.h"
#include "spinscape/core/analysis/EquilibriumSurface.h"
#include "spinscape/core/continuation/ContinuationOptions.h"

namespace spinscape::core::analysis {

enum class FoldCurveMethod {
    Off,
    Located,       ///< chain the located LP/HB points of the rows (chainLocatedPoints)
    TwoParameter,  ///< two-parameter continuation from located points, Located as fallback
};
std::string_view toString(FoldCurveMethod method);

struct SurfaceOptions {
    Eigen::Index parameter1 = 0, parameter2 = 1;
    double parameter1_min = 0.0, parameter1_max = 0.0;  ///< internal units
    std::vector<double> parameter2_values;             ///< rows, internal units
    Eigen::Index lifted_state = 0;
    Vector parameters;  ///< base parameters (all), internal units
    /// parameter 1 value at which each row's branches start (within its range).
    double parameter1_start = 0.0;
    /// Seed states at (parameter1_start, parameter2_values[0]); each is one sheet.
    std::vector<Vector> seeds;
    continuation::ContinuationOptions continuation;
    bool discover = false;       ///< multi-start/deflation in every row as well
    BranchDiscoveryOptions discovery;  ///< used when discover (and for mirror images)
    FoldCurveMethod fold_curves = FoldCurveMethod::TwoParameter;
    bool hopf_curves = true;     ///< also HB curves

    /// InputError naming the field for bad indices, ranges, sizes, NaN.
    void validate(const DynamicalSystem& system) const;
};

/// Called after each row with (rows done, rows total); return false to cancel (the surface
/// then holds the rows done so far).
using SurfaceProgress = std::function<bool(std::size_t, std::size_t)>;

EquilibriumSurface buildEquilibriumSurface(std::shared_ptr<const DynamicalSystem> system,
                                           const SurfaceOptions& options,
                                           const SurfaceProgress& progress = {});

/// The fold/Hopf curves of a computed surface by two-parameter continuation from its
/// located LP/HB points (points already within reach of a computed curve are skipped);
/// bounded by the surface's parameter ranges.
std::vector<SurfaceCurve> twoParameterCurves(std::shared_ptr<const DynamicalSystem> system,
                                             const EquilibriumSurface& surface,
                                             const SurfaceOptions& options, bool hopf);

}  // namespace spinscape::core::analysis
