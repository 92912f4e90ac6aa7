#pragma once
// Disconnected branches (spin and rolling branches usually are, Jahnke 1998 sec. 3): the
// primary branch is continued from its start, then equilibria found by multi-start Newton and
// deflation at sample values of the free parameter that lie on no branch so far start new
// branches; mirror images under the system's symmetries are added; optionally every BP is
// switched at.

#include <optional>
#include <vector>

#include "spinscape/core/analysis/Discovery.h"
#include "spinscape/core/continuation/Branch.h"
#include "spinscape/core/continuation/ContinuationProblem.h"

namespace spinscape::core::analysis {

/// How a branch of a result came to be.
enum class BranchOrigin {
    Start,      ///< continued from the problem's start point
    Discovered, ///< continued from an equilibrium found by multi-start/deflation
    Mirror,     ///< the image of another branch under a symmetry (computed by mapping)
    Switched,   ///< continued from a BP of another branch (branch switching)
};
std::string_view toString(BranchOrigin origin);

struct BranchDiscoveryOptions {
    /// Further start states at the problem's parameter values, each continued unless it lies
    /// on a branch already (e.g. seeds of other sheets, a simulation end state).
    std::vector<Vector> extra_start_states;
    /// Multi-start/deflation at the sample parameters (off: only the given starts).
    bool multistart = true;
    DiscoveryOptions discovery;
    /// Free-parameter values (internal units) at which to search; empty: sample_count values
    /// evenly spaced over [parameter_min, parameter_max] of the problem, both ends included
    /// (branches that exist only near an end of the range, like ALFLEX's rolling branches
    /// beyond delta_a = 17 deg at Delta delta_e = -6 deg, are found there).
    std::vector<double> sample_parameters;
    int sample_count = 9;  ///< >= 2 when sample_parameters is empty
    /// Gate, scaled distance (same scale as discovery): an equilibrium this close to a branch's
    /// polyline at its parameter is checked by Newton from the interpolated point; it lies on
    /// the branch if that converges to it (within merge_tolerance, at least 1e-6).
    double on_branch_tolerance = 5.0;
    bool mirror_images = true;   ///< add images under symmetries (P maps the free parameter)
    bool switch_at_branch_points = false;
    int max_branches = 64;
};

struct DiscoveredBranch {
    continuation::Branch branch;
    BranchOrigin origin = BranchOrigin::Start;
    int parent = -1;  ///< Mirror/Switched: index of the branch it came from
};

struct BranchDiscoveryResult {
    std::vector<DiscoveredBranch> branches;
    int equilibria_found = 0;   ///< distinct equilibria at the sample parameters
    int newton_solves = 0;
    /// Discovered equilibria outside the model's valid region (its tables), where no branch
    /// can be traced: counted, not returned as one-point branches.
    int outside_valid_region = 0;
};

/// Runs the discovery above. problem.start_state may be empty (size 0): then only
/// discovered branches are returned. InputError for bad problem/options.
BranchDiscoveryResult discoverBranches(const continuation::ContinuationProblem& problem,
                                       const continuation::ContinuationOptions& options,
                                       const BranchDiscoveryOptions& discovery);

/// The image of a branch under a symmetry (states by S, parameters by P; eigenvalues and
/// stability are invariant; the free parameter's sign flips when P does). Special points are
/// mapped likewise.
continuation::Branch mirrorBranch(const continuation::Branch& branch, const Symmetry& symmetry);

/// Smallest scaled distance from (x, lambda) to the branch's polyline among segments whose
/// parameter range contains lambda (linear interpolation); nullopt when none does.
/// scale: per-state scale (the parameter enters only through the segment choice).
std::optional<double> distanceToBranch(const continuation::Branch& branch, const Vector& x,
                                       double lambda, const Vector& scale);

}  // namespace spinscape::core::analysis
