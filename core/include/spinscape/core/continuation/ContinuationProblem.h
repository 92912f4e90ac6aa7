#pragma once
// What to continue: f(x, lambda) = 0 with lambda = p[free_parameter], all other parameters
// fixed, from a start point, inside bounds.

#include <limits>
#include <memory>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/continuation/ContinuationOptions.h"

namespace spinscape::core::continuation {

struct ContinuationProblem {
    std::shared_ptr<const DynamicalSystem> system;
    Eigen::Index free_parameter = 0;  ///< index into system->parameters()
    Vector parameters;   ///< all parameters, internal units; parameters[free_parameter] = start
    Vector start_state;  ///< initial guess, internal units; corrected at fixed lambda first
    double parameter_min = -std::numeric_limits<double>::infinity();  ///< internal units
    double parameter_max = std::numeric_limits<double>::infinity();
    /// Per-state bounds (internal units); empty means the system's Variable::lower/upper.
    Vector state_min;
    Vector state_max;

    /// Throws InputError if the system is missing, sizes disagree, values are NaN, the free
    /// parameter index is out of range or the start lies outside the bounds.
    void validate() const;
    /// state_min/state_max resolved against the system's variable ranges.
    Vector resolvedStateMin() const;
    Vector resolvedStateMax() const;
};

/// Convenience: problem for the named free parameter with bounds in internal units.
/// Throws InputError for an unknown name.
ContinuationProblem makeProblem(std::shared_ptr<const DynamicalSystem> system,
                                std::string_view free_parameter, const Vector& parameters,
                                const Vector& start_state, double parameter_min,
                                double parameter_max);

/// Scales (s_x, s_lambda...) used to measure arclength: see ScalingMode. One per state and
/// one per parameter of the system. Throws InputError for bad Custom scales.
struct Scaling {
    Vector state;      ///< s_i > 0, internal units per scaled unit
    Vector parameter;  ///< s_k > 0, one per system parameter
};
Scaling resolveScaling(const DynamicalSystem& system, const ContinuationOptions& options);

}  // namespace spinscape::core::continuation
