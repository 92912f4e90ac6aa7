#include "cli/ComputationBatch.h"

#include <iostream>
#include <map>
#include <set>

#include "cli/ComputationOutputs.h"
#include "spinscape/core/study/ComputationRunner.h"
#include "spinscape/core/study/StudyOrder.h"

namespace spinscape::app {

namespace fs = std::filesystem;
namespace study = core::study;

namespace {

// Why a result counts as failed, as the matching command's exit status 1 says: a failed
// run, a continuation with no converged point, a simulation that broke down. "" = success.
std::string failureOf(const study::Computation& c, const study::Result& r) {
    if (r.status == study::ResultStatus::Failed) return r.message.empty() ? "failed" : r.message;
    if (r.status == study::ResultStatus::Cancelled) return "cancelled";
    if (c.kind == study::ComputationKind::Continuation && r.pointCount() == 0)
        return "no point converged";
    if (c.kind == study::ComputationKind::Simulation && r.simulation) {
        const auto reason = r.simulation->end_reason;
        if (reason == core::EndReason::NonFinite || reason == core::EndReason::StepUnderflow ||
            reason == core::EndReason::StepLimit)
            return "run failed: " + r.simulation->end_message;
    }
    return "";
}

std::string fileList(const std::vector<fs::path>& files) {
    std::string text;
    for (const auto& f : files) text += (text.empty() ? "" : ", ") + f.filename().string();
    return text.empty() ? "no files" : text;
}

}  // namespace

int computationNamed(const study::StudyFile& study, const std::string& text) {
    if (study.session.findRun(text)) return -1;  // a run of that id wins ("3", even "c3")
    std::string digits = text;
    if (!digits.empty() && digits[0] == 'c') digits.erase(0, 1);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos ||
        digits.size() > 9)
        return -1;
    const int id = std::stoi(digits);
    for (const auto& c : study.computations)
        if (c.computation.id == id) return id;
    return -1;
}

int executeComputations(study::StudyFile& file, const fs::path& output_dir,
                        const ComputationBatchOptions& options) {
    int failures = 0;
    std::set<int> failed;  // ids that failed in this batch: what was derived from them is not run
    std::set<int> recomputed;  // ids computed in this batch: what was derived from them follows
    std::map<int, std::size_t> index_of;
    for (std::size_t i = 0; i < file.computations.size(); ++i)
        index_of[file.computations[i].computation.id] = i;
    for (const std::size_t i : study::executionOrder(file.computations)) {
        study::SavedComputation& saved = file.computations[i];
        study::Computation& c = saved.computation;
        if (options.only >= 0 && c.id != options.only) continue;
        std::string tag = "[";  // "[c3] ", appended: GCC 12 -O3 warns falsely on "[" + ...
        tag += computationLabel(c.id);
        tag += "] ";
        auto fail = [&](const std::string& why) {
            ++failures;
            failed.insert(c.id);
            std::cerr << tag << c.name << ": failed: " << why << "\n";
        };
        const int parent_id = c.provenance.computation;
        if (failed.count(parent_id)) {
            fail("not run: computation " + std::to_string(parent_id) +
                 ", which it was derived from, failed");
            continue;
        }
        bool changed = false;
        if (recomputed.count(parent_id)) {
            const study::SavedComputation& parent = file.computations[index_of.at(parent_id)];
            try {
                changed = study::rederiveStart(c, parent.computation, parent.result);
            } catch (const std::exception& e) {
                fail(std::string("its start cannot be taken again from its parent: ") + e.what());
                continue;
            }
            if (changed)
                std::cout << tag << "start taken again from the recomputed parent ("
                          << c.provenance.describe() << "): it moved\n";
        }
        const bool restore = !options.recompute && !changed && study::isRestorable(saved);
        if (!restore) {
            std::cout << tag << "computing " << study::toString(c.kind) << " '" << c.name << "'\n"
                      << std::flush;
            // The window's executor (ComputationRunner.h), without a cancel flag or partials.
            saved.result = study::runComputation(c);
            saved.fingerprint = study::computationFingerprint(c);
            saved.stale = false;
            recomputed.insert(c.id);
        }
        std::vector<fs::path> files;
        try {
            files = writeComputationOutputs(c, saved.result, output_dir);
        } catch (const std::exception& e) {
            fail(std::string("writing its results: ") + e.what());
            continue;
        }
        std::cout << tag << (restore ? "restored from the study (inputs unchanged): " : "")
                  << saved.result.summary() << "; wrote " << fileList(files) << "\n";
        if (const std::string why = failureOf(c, saved.result); !why.empty()) fail(why);
    }
    return failures;
}

}  // namespace spinscape::app
