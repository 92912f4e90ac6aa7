#include "spinscape/core/study/StudyOrder.h"

#include <map>

#include "spinscape/core/Error.h"

namespace spinscape::core::study {

namespace cont = continuation;

bool isRestorable(const SavedComputation& saved) {
    return saved.result.status == ResultStatus::Finished && !saved.stale;
}

std::vector<std::size_t> executionOrder(const std::vector<SavedComputation>& computations) {
    std::map<int, std::size_t> index_of;
    for (std::size_t i = 0; i < computations.size(); ++i)
        index_of[computations[i].computation.id] = i;
    std::vector<std::size_t> order;
    std::vector<int> state(computations.size(), 0);  // 0 not placed, 1 being placed, 2 placed
    // Depth first along the provenance links: a parent is placed before its children.
    auto place = [&](std::size_t start) {
        std::vector<std::size_t> chain;
        for (std::size_t i = start;;) {
            if (state[i] != 0) break;
            state[i] = 1;
            chain.push_back(i);
            const auto parent = index_of.find(computations[i].computation.provenance.computation);
            if (parent == index_of.end() || parent->second == i) break;
            i = parent->second;
        }
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
            state[*it] = 2;
            order.push_back(*it);
        }
    };
    for (std::size_t i = 0; i < computations.size(); ++i) place(i);
    return order;
}

bool rederiveStart(Computation& child, const Computation& parent, const Result& parent_result) {
    const Provenance& from = child.provenance;
    if (child.kind != ComputationKind::Curve || parent.kind != ComputationKind::Continuation ||
        from.branch < 0 || from.special_point < 0)
        return false;
    const std::string what =
        (from.special_label.empty() ? std::string("special point") : from.special_label) + " " +
        std::to_string(from.special_point + 1) + " of branch " + std::to_string(from.branch + 1) +
        " of computation " + std::to_string(parent.id);
    if (from.branch >= static_cast<int>(parent_result.branches.size()))
        throw InputError(what + ": computation " + std::to_string(parent.id) + " now has " +
                         std::to_string(parent_result.branches.size()) + " branch(es)");
    const cont::Branch& branch = parent_result.branches[static_cast<std::size_t>(from.branch)];
    if (from.special_point >= static_cast<int>(branch.special_points.size()))
        throw InputError(what + ": the branch now has " +
                         std::to_string(branch.special_points.size()) + " special point(s)");
    const cont::SpecialPoint& sp =
        branch.special_points[static_cast<std::size_t>(from.special_point)];
    const std::string label(cont::label(sp.type));
    const bool wanted = child.curve.problem.type == cont::CurveType::Fold
                            ? sp.type == cont::SpecialPointType::LP
                            : sp.type == cont::SpecialPointType::HB;
    if (!wanted || (!from.special_label.empty() && label != from.special_label))
        throw InputError(what + ": that point is now a " + label);
    auto& problem = child.curve.problem;
    const bool same =
        problem.start_state.size() == sp.state.size() && problem.start_state == sp.state &&
        problem.parameters.size() == sp.parameters.size() && problem.parameters == sp.parameters;
    if (same) return false;
    problem.start_state = sp.state;
    problem.parameters = sp.parameters;
    return true;
}

}  // namespace spinscape::core::study
