#pragma once
// `spinscape run`'s half for the workstation's computations (a study file's
// "computations"): each is executed by core::study::runComputation, the one executor the
// window's worker uses, or restored from the file when its result is fresh
// (core::study::isRestorable), and its result written as the matching command writes it
// (ComputationOutputs.h). Parents run before what was derived from them; a curve derived
// from a branch's LP/HB takes its start again from the branch's new result when that
// branch was recomputed. A failure is reported on stderr and the others still run.

#include <filesystem>
#include <string>

#include "spinscape/core/study/StudyFile.h"

namespace spinscape::app {

struct ComputationBatchOptions {
    bool recompute = false;  ///< compute every computation, fresh or not
    int only = -1;           ///< execute only this computation id (-1: all)
};

/// Executes the study's computations (updating their results, fingerprints and, for a
/// re-derived start, their inputs in `study`, so --save-study embeds what was computed)
/// and writes their files into output_dir. Returns the number that failed.
int executeComputations(core::study::StudyFile& study, const std::filesystem::path& output_dir,
                        const ComputationBatchOptions& options);

/// The computation id that an --only text names: "c3" or "3", unless a run of the session
/// has that id (a run wins); -1 when it names none of the study's computations.
int computationNamed(const core::study::StudyFile& study, const std::string& text);

}  // namespace spinscape::app
