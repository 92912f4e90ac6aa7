#pragma once
// Where a run settles: one of a given set of equilibria (state distance, or a convergence
// test: ||f|| small, or Newton from the final state finds a stable equilibrium the run is
// closing in on), another equilibrium, a limit cycle (recurrence of the final state in
// the trajectory's tail), divergence, departure (a stopping departure event), or unsettled.

#include <string>
#include <vector>

#include "spinscape/core/simulation/Simulator.h"

namespace spinscape::core {

struct KnownEquilibrium {
    std::string label;  ///< e.g. "trim", "roll+", "branch1:12"
    Vector x;           ///< model state, internal units
};

/// Distances are in display units (deg, deg/s, ...), a Euclidean norm over model states.
struct ClassifierOptions {
    std::vector<KnownEquilibrium> equilibria;
    double distance_tol = 0.5;      ///< final state within this of an equilibrium
    double rate_tol = 1e-3;         ///< converged when ||f|| (display/s) is below this
    double divergence_norm = 1e6;   ///< ||x|| beyond this = divergent
    double recurrence_tol = 0.02;   ///< return within this fraction of the tail's extent
    double tail_fraction = 0.5;     ///< the part of the run searched for a recurrence
    /// Convergence test for runs that are still on their way in at the end (a lightly
    /// damped approach): Newton from the final state (fixed controls only) must find an
    /// asymptotically stable equilibrium within capture_radius of it, and the largest
    /// distance to it over the second half of the tail must be below capture_ratio times
    /// that over the first half (on a limit cycle the two are equal).
    bool newton_convergence_test = true;
    double capture_radius = 20.0;
    double capture_ratio = 0.95;
};

enum class AttractorKind {
    KnownEquilibrium, OtherEquilibrium, LimitCycle, Divergent, Departed, NonFinite, Unsettled,
    NotRun
};
std::string toString(AttractorKind kind);

struct Classification {
    AttractorKind kind = AttractorKind::Unsettled;
    int equilibrium = -1;    ///< index into ClassifierOptions::equilibria
    std::string label;       ///< equilibrium label or the kind's name
    double distance = 0.0;   ///< to the nearest known equilibrium (display units)
    double period = 0.0;     ///< limit cycle period estimate [s]
    /// True when the equilibrium was found by the convergence test (Newton from the final
    /// state) rather than reached within distance_tol; attractor is that equilibrium.
    bool converging = false;
    Vector attractor;        ///< the equilibrium reached or approached (internal units)
};

/// Classifies a finished run (its history must be recorded with model-state columns).
Classification classifyRun(const ControlledSystem& rhs, const SimulationResult& result,
                           const ClassifierOptions& options);

}  // namespace spinscape::core
