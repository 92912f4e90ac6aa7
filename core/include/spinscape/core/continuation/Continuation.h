#pragma once
// Drivers over ContinuationIterator: a direction, both directions joined, branch switching at
// a BP, and restarting from any point or special point (in the same or another parameter).

#include <array>
#include <cstddef>
#include <functional>
#include <optional>

#include "spinscape/core/continuation/Branch.h"
#include "spinscape/core/continuation/ContinuationIterator.h"
#include "spinscape/core/continuation/ContinuationProblem.h"

namespace spinscape::core::continuation {

/// Called after each converged point with the branch so far and the new point's index;
/// return false to cancel (the run then stops with StopReason::Cancelled).
using ProgressCallback = std::function<bool(const Branch& branch, std::size_t point_index)>;

/// One direction from the problem's start.
Branch continueBranch(const ContinuationProblem& problem, const ContinuationOptions& options,
                      Direction direction = Direction::Forward,
                      const ProgressCallback& progress = {});

/// Both directions from the start, joined into one branch ordered by arclength: the backward
/// run reversed (arclength negated), then the forward run; start_index marks the shared start
/// point, stop_backward/stop_forward say why each end stopped.
Branch continueBothDirections(const ContinuationProblem& problem,
                              const ContinuationOptions& options,
                              const ProgressCallback& progress = {});

/// Joins a Backward and a Forward run from the same start (as continueBothDirections).
Branch joinBranches(const Branch& backward, const Branch& forward);

/// A start for a new run: the problem (start point = the BP) and the initial tangent.
struct BranchStart {
    ContinuationProblem problem;
    Vector tangent;  ///< (dx, dlambda), unit in scaled arclength
};

/// The two directions of the bifurcating branch at a located BP: +/- the null direction of
/// [F, f_lambda] orthogonal to the current tangent (exact for the symmetric pitchfork, where
/// the mirror branches leave orthogonally; Jahnke 1998 sec. 3a).
/// Returns nullopt if the point is not a BP with a two-dimensional null space.
std::optional<std::array<BranchStart, 2>> branchSwitchStarts(const ContinuationProblem& problem,
                                                             const SpecialPoint& bp,
                                                             const ContinuationOptions& options);

/// Continues both new directions from a BP; each returned branch starts at the BP.
/// Returns an empty vector if branchSwitchStarts fails.
std::vector<Branch> switchBranch(const ContinuationProblem& problem, const SpecialPoint& bp,
                                 const ContinuationOptions& options,
                                 const ProgressCallback& progress = {});

/// A problem starting at branch point i (or a special point), optionally with another free
/// parameter; bounds are kept when the parameter is the same, otherwise taken from the
/// system's Variable range of the new parameter.
ContinuationProblem restartProblem(const ContinuationProblem& problem, const Branch& branch,
                                   std::size_t point_index,
                                   std::optional<Eigen::Index> new_free_parameter = {});
ContinuationProblem restartProblem(const ContinuationProblem& problem, const SpecialPoint& point,
                                   std::optional<Eigen::Index> new_free_parameter = {});

}  // namespace spinscape::core::continuation
