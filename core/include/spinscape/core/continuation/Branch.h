#pragma once
// A one-parameter branch of equilibria as plain data: rows of points, special points, the
// options and scaling used and why each direction stopped (so a run can be reproduced).

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "spinscape/core/continuation/ContinuationOptions.h"
#include "spinscape/core/continuation/SpecialPoint.h"
#include "spinscape/core/continuation/Stability.h"

namespace spinscape::core::continuation {

/// Why a direction of continuation ended. Numerical outcomes are data, never exceptions.
enum class StopReason {
    None,                ///< still running
    BoundReached,        ///< the free parameter reached parameter_min/max (EP recorded)
    StateBoundReached,   ///< a state reached its bound (EP recorded)
    StepUnderflow,       ///< step fell below ds_min (corrector kept failing)
    Singular,            ///< the bordered Jacobian was singular (no tangent)
    NotConverging,       ///< the start point could not be corrected
    MaxSteps,            ///< max_steps points computed
    Cancelled,           ///< cancel flag or callback
    OutsideValidRegion,  ///< DynamicalSystem::flags() reported outside_table
};

std::string_view toString(StopReason reason);
/// The inverse, for reading saved results; throws InputError naming `where`.
StopReason parseStopReason(std::string_view text, std::string_view where);

struct BranchPoint {
    Vector state;              ///< internal units
    double parameter = 0.0;    ///< free parameter, internal units
    double arclength = 0.0;    ///< signed scaled arclength from the start point
    Stability stability;       ///< label "" when detection is Off
    Eigen::VectorXcd eigenvalues;   ///< empty unless options.store_eigenvalues
    Eigen::MatrixXcd eigenvectors;  ///< empty unless options.compute_eigenvectors
    Vector tangent;            ///< (dx, dlambda), unit in scaled arclength, forward-oriented
    int newton_iterations = 0;
    /// Kubicek: index of the variable held fixed (n = the parameter); -1 pseudo-arclength.
    int continuation_variable = -1;
};

struct Branch {
    std::string system_name;
    Eigen::Index free_parameter = 0;
    Vector parameters;       ///< all parameters; the free entry holds the start value
    Vector state_scale;      ///< scaling used for arclength (see ScalingMode)
    double parameter_scale = 1.0;
    double parameter_min = 0.0, parameter_max = 0.0;
    Vector state_min, state_max;
    ContinuationOptions options;
    std::vector<BranchPoint> points;        ///< in arclength order
    std::vector<SpecialPoint> special_points;
    std::size_t start_index = 0;            ///< the start point's index in points
    StopReason stop_forward = StopReason::None;   ///< direction of increasing arclength
    StopReason stop_backward = StopReason::None;  ///< None if that direction was not run
    std::string stop_detail;                ///< e.g. the table that was left

    /// All parameters at point i (the fixed ones with the free one replaced).
    Vector parametersAt(std::size_t i) const;
};

}  // namespace spinscape::core::continuation
