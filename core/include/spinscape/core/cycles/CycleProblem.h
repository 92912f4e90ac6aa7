#pragma once
// What to continue, and where to start: a periodic orbit of dx/dt = f(x, p) with
// lambda = p[free_parameter] free inside a range, started at a Hopf point, from a simulated
// history that closes on itself, or on the doubled branch at a period doubling.

#include <limits>
#include <memory>
#include <string>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/cycles/CycleFamily.h"
#include "spinscape/core/cycles/CycleOptions.h"
#include "spinscape/core/cycles/PeriodicOrbit.h"

namespace spinscape::core::cycles {

struct CycleProblem {
    std::shared_ptr<const DynamicalSystem> system;
    Eigen::Index free_parameter = 0;
    Vector parameters;  ///< all parameters, internal units (the free one is overwritten)
    double parameter_min = -std::numeric_limits<double>::infinity();
    double parameter_max = std::numeric_limits<double>::infinity();
    /// Throws InputError for a missing system, wrong sizes, NaN, an empty range.
    void validate() const;
};

/// The first orbit of a family and how to leave it.
struct CycleStart {
    PeriodicOrbit orbit;  ///< point 0 (its mesh sets NTST; NCOL must match the options)
    /// Direction of the first step (same mesh as orbit, period and parameter included).
    /// Empty nodes: orbit is corrected at fixed parameter first and the family leaves it
    /// in the direction of increasing (direction = +1) or decreasing (-1) parameter.
    PeriodicOrbit tangent;
    int direction = 1;
    /// Hopf start: point 0 is the equilibrium itself (zero amplitude); its multipliers are
    /// exp(T lambda_i) of these eigenvalues.
    bool zero_amplitude = false;
    Eigen::VectorXcd equilibrium_eigenvalues;
    std::string description;
    double lyapunov = std::numeric_limits<double>::quiet_NaN();  ///< Hopf: l1
};

/// At a Hopf point (x, lambda) of the problem: the constant orbit of period 2 pi / omega and
/// the tangent Re(q e^{2 pi i t}) of the critical eigenvector q (AUTO's start: the family
/// leaves the equilibrium with zero amplitude; the side it takes, and l1's sign, follow).
/// Throws InputError if (x, lambda) has no complex pair near the imaginary axis.
CycleStart startAtHopf(const CycleProblem& problem, const CycleOptions& options, const Vector& x,
                       double lambda);

/// From a time history (times ascending, states n x K) at fixed parameters: the last
/// stretch that closes on itself (the nearest return of the final state, refined to a
/// local minimum of the distance) is resampled on a uniform mesh and corrected first.
/// Throws InputError if the history never returns within `closure` (scaled distance
/// relative to its extent).
CycleStart startFromHistory(const CycleProblem& problem, const CycleOptions& options,
                            const Vector& times, const Matrix& states, double closure = 0.05);

/// Branch switching at a period doubling: the orbit traversed twice (period 2T, 2 NTST
/// intervals) and the tangent (v, -v) built from the Floquet eigenfunction v of the
/// multiplier -1 (Kuznetsov 2004, sec. 10.3.2; AUTO's ISW = -1 at PD).
CycleStart startAtPeriodDoubling(const CycleProblem& problem, const CycleOptions& options,
                                 const CycleOrbit& pd);

}  // namespace spinscape::core::cycles
