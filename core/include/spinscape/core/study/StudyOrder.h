#pragma once
// Executing a study's computations in a batch (`spinscape run`): which to take from the
// file as they are, in which order, and how a derived computation follows its parent. No
// Qt: the workstation opens studies by the same restore rule.

#include <cstddef>
#include <vector>

#include "spinscape/core/study/ComputationArchive.h"

namespace spinscape::core::study {

/// The restore rule: a saved result is used as it is, not computed again, when it finished
/// (not queued, cancelled or failed) and the fingerprint of the inputs that produced it
/// still matches them (not stale: the model file is unchanged).
bool isRestorable(const SavedComputation& saved);

/// Indices into `computations` in the order to execute them: each one after the
/// computation its provenance names when that one is in the list (a curve from LP 2 of a
/// branch after that branch), otherwise in list order. A provenance cycle (only a hand-made
/// file has one) is broken at list order.
std::vector<std::size_t> executionOrder(const std::vector<SavedComputation>& computations);

/// Takes a derived computation's start again from its parent's (new) result: a fold or
/// Hopf curve from special point k of branch b of a continuation ("Follow in two
/// parameters") gets that point's state and parameters. Returns whether the start changed
/// (then `child` holds the new start); false for kinds whose start is their own input.
/// Throws InputError when the point is no longer in the parent's result or is no longer
/// of the recorded type ("LP 2 of branch 1 of computation 1: the branch has 1 special point").
bool rederiveStart(Computation& child, const Computation& parent, const Result& parent_result);

}  // namespace spinscape::core::study
