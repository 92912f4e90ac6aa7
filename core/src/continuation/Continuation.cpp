#include "spinscape/core/continuation/Continuation.h"

#include <algorithm>
#include <utility>

#include "JoinDirections.h"
#include "spinscape/core/Error.h"

namespace spinscape::core::continuation {

namespace {
Branch runIterator(ContinuationIterator& it, const ProgressCallback& progress) {
    while (!it.finished()) {
        const StepOutcome out = it.step();
        if (out.has_point && progress && !progress(it.branch(), out.point_index)) {
            it.requestCancel();
        }
    }
    return it.takeBranch();
}
}  // namespace

Branch continueBranch(const ContinuationProblem& problem, const ContinuationOptions& options,
                      Direction direction, const ProgressCallback& progress) {
    ContinuationIterator it(problem, options, direction);
    return runIterator(it, progress);
}

Branch joinBranches(const Branch& backward, const Branch& forward) {
    return detail::joinDirections(backward, forward);
}

Branch continueBothDirections(const ContinuationProblem& problem,
                              const ContinuationOptions& options,
                              const ProgressCallback& progress) {
    bool cancelled = false;
    ProgressCallback wrapped;
    if (progress) {
        wrapped = [&](const Branch& b, std::size_t i) {
            if (!progress(b, i)) cancelled = true;
            return !cancelled;
        };
    }
    Branch backward = continueBranch(problem, options, Direction::Backward, wrapped);
    if (cancelled || backward.stop_forward == StopReason::NotConverging) {
        Branch empty_forward = backward;
        empty_forward.points.clear();
        empty_forward.special_points.clear();
        Branch joined = joinBranches(backward, empty_forward);
        joined.stop_forward =
            cancelled ? StopReason::Cancelled : StopReason::NotConverging;
        return joined;
    }
    Branch forward = continueBranch(problem, options, Direction::Forward, wrapped);
    return joinBranches(backward, forward);
}

std::optional<std::array<BranchStart, 2>> branchSwitchStarts(const ContinuationProblem& problem,
                                                             const SpecialPoint& bp,
                                                             const ContinuationOptions&) {
    const Eigen::Index n = problem.system ? problem.system->stateCount() : 0;
    if (bp.type != SpecialPointType::BP || bp.branch_direction.size() != n + 1 ||
        !bp.branch_direction.allFinite() || bp.state.size() != n) {
        return std::nullopt;
    }
    ContinuationProblem start = problem;
    start.start_state = bp.state;
    start.parameters = bp.parameters;
    std::array<BranchStart, 2> starts{BranchStart{start, bp.branch_direction},
                                      BranchStart{start, -bp.branch_direction}};
    return starts;
}

std::vector<Branch> switchBranch(const ContinuationProblem& problem, const SpecialPoint& bp,
                                 const ContinuationOptions& options,
                                 const ProgressCallback& progress) {
    std::vector<Branch> branches;
    const auto starts = branchSwitchStarts(problem, bp, options);
    if (!starts) return branches;
    for (const BranchStart& s : *starts) {
        ContinuationIterator it(s.problem, options, s.tangent);
        branches.push_back(runIterator(it, progress));
    }
    return branches;
}

namespace {
ContinuationProblem restartAt(const ContinuationProblem& problem, const Vector& state,
                              const Vector& parameters, std::optional<Eigen::Index> new_free) {
    ContinuationProblem next = problem;
    next.start_state = state;
    next.parameters = parameters;
    if (new_free && *new_free != problem.free_parameter) {
        const auto& vars = problem.system->parameters();
        if (*new_free < 0 || *new_free >= static_cast<Eigen::Index>(vars.size())) {
            throw InputError("continuation restart: parameter index " + std::to_string(*new_free) +
                             " out of range");
        }
        next.free_parameter = *new_free;
        next.parameter_min = vars[*new_free].lower;
        next.parameter_max = vars[*new_free].upper;
    }
    return next;
}
}  // namespace

ContinuationProblem restartProblem(const ContinuationProblem& problem, const Branch& branch,
                                   std::size_t point_index,
                                   std::optional<Eigen::Index> new_free_parameter) {
    if (point_index >= branch.points.size()) {
        throw InputError("continuation restart: point " + std::to_string(point_index) +
                         " beyond the branch's " + std::to_string(branch.points.size()) +
                         " points");
    }
    return restartAt(problem, branch.points[point_index].state, branch.parametersAt(point_index),
                     new_free_parameter);
}

ContinuationProblem restartProblem(const ContinuationProblem& problem, const SpecialPoint& point,
                                   std::optional<Eigen::Index> new_free_parameter) {
    return restartAt(problem, point.state, point.parameters, new_free_parameter);
}

}  // namespace spinscape::core::continuation
