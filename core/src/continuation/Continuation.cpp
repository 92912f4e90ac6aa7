#include "spinscape/core/continuation/Continuation.h"

#include <algorithm>
#include <utility>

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

void remapBackward(SpecialPoint& sp, std::size_t nb) {
    // Index i of the backward run becomes nb - 1 - i of the joined branch.
    sp.bracket_indices = {nb - 1 - sp.bracket_indices[1], nb - 1 - sp.bracket_indices[0]};
    std::swap(sp.bracket[0], sp.bracket[1]);
    sp.bracket_arclength = {-sp.bracket_arclength[1], -sp.bracket_arclength[0]};
    sp.arclength = -sp.arclength;
    if (sp.tangent.size() > 0) sp.tangent = -sp.tangent;
}
}  // namespace

Branch continueBranch(const ContinuationProblem& problem, const ContinuationOptions& options,
                      Direction direction, const ProgressCallback& progress) {
    ContinuationIterator it(problem, options, direction);
    return runIterator(it, progress);
}

Branch joinBranches(const Branch& backward, const Branch& forward) {
    Branch joined = forward;
    joined.points.clear();
    joined.special_points.clear();
    const std::size_t nb = backward.points.size();
    for (std::size_t i = nb; i-- > 0;) {
        BranchPoint p = backward.points[i];
        p.arclength = -p.arclength;
        if (p.tangent.size() > 0) p.tangent = -p.tangent;
        joined.points.push_back(std::move(p));
    }
    for (SpecialPoint sp : backward.special_points) {
        remapBackward(sp, nb);
        joined.special_points.push_back(std::move(sp));
    }
    // The forward run's point 0 is the same corrected start point: keep one copy.
    const std::size_t skip = (nb > 0 && !forward.points.empty()) ? 1 : 0;
    const std::size_t offset = nb > 0 ? nb - skip : 0;
    for (std::size_t i = skip; i < forward.points.size(); ++i) {
        joined.points.push_back(forward.points[i]);
    }
    for (SpecialPoint sp : forward.special_points) {
        sp.bracket_indices = {sp.bracket_indices[0] + offset, sp.bracket_indices[1] + offset};
        joined.special_points.push_back(std::move(sp));
    }
    std::stable_sort(joined.special_points.begin(), joined.special_points.end(),
                     [](const SpecialPoint& a, const SpecialPoint& b) {
                         return a.arclength < b.arclength;
                     });
    joined.start_index = nb > 0 ? nb - 1 : 0;
    joined.stop_backward = backward.stop_forward;
    joined.stop_forward = forward.stop_forward;
    if (joined.stop_detail.empty()) joined.stop_detail = backward.stop_detail;
    return joined;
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
