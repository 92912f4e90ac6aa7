// spinscape run SESSION: the headless form of the workstation's main job.

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "cli/Arguments.h"
#include "cli/Command.h"
#include "cli/ComputationBatch.h"
#include "cli/ComputationOutputs.h"
#include "cli/SessionExecutor.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/io/AtomicFile.h"
#include "spinscape/core/io/NumberText.h"
#include "figures/FigureSupport.h"
#include "spinscape/core/session/Session.h"
#include "spinscape/core/study/StudyFile.h"

namespace spinscape::app {
namespace {

namespace fs = std::filesystem;

const char* kHelp = R"(Usage: spinscape run (STUDY.json | SESSION.json | --example) [options]

Executes a study or session headless: every run (a command with its options, see
docs/session.md), then every computation the workstation's panels made (a study file's
"computations", by the window's own executor, parents first), then every figure, writing
data (CSV, JSON) and figures (PNG, SVG, PDF) into one folder. Computation N writes the
files of its matching command as cN-...: cN-branches.csv and cN-special.json for a
continuation, cN-curve.csv/.json, cN-trim.json, cN-history.csv and cN-events.json for a
simulation, cN-basins.csv/.json, cN-surface.json/.csv, cN-map.json and cN-counts.csv,
cN-cycles.csv/.json. A study file's embedded results whose inputs are unchanged are
written out as they are instead of being recomputed (unless --recompute).

Options:
  --example            run the built-in example session (resources/sessions/example.json)
  --output-dir DIR     folder for the results (created; default out/<session file name>)
  --only ID            execute only the run with this id, or computation ID (c3, or 3
                       when no run is named 3); figures are skipped
  --no-figures         skip the figures
  --format LIST        plot figures in these formats, e.g. png,svg,pdf (a figure's own
                       "format" wins; 3-D figures are PNG only)
  --recompute          compute every run and computation, even where the study holds a
                       fresh result
  --save-study FILE    write the study with every result embedded (version 2) to FILE

Exit status: 0 when every run, computation and figure succeeded, 1 when some failed
(each failure is reported on stderr, the others still run), 2 for a bad session file or
option.
)";

int runSession(const std::vector<std::string>& args) {
    const Arguments a(args,
                      {{"example", false}, {"output-dir"}, {"only"}, {"no-figures", false}, {"format"},
                       {"recompute", false}, {"save-study"}},
                      "run");
    fs::path session_path;
    if (a.has("example")) {
        session_path = core::exampleSessionPath();
    } else if (a.positionals().size() == 1) {
        session_path = a.positionals()[0];
    } else {
        throw core::InputError("give one SESSION file or --example (see --help)");
    }
    figures::setDefaultPlotFormats(a.value("format").value_or(""));
    if (auto save = a.value("save-study")) core::checkWritable(*save);
    core::study::StudyFile study = core::study::readStudyFile(session_path);
    const core::Session& session = study.session;
    const fs::path study_dir = fs::absolute(session_path).parent_path();
    // --only names a run, else a computation ("c3", or "3" when no run is named 3).
    const int only_computation = a.has("only") ? computationNamed(study, *a.value("only")) : -1;
    if (auto only = a.value("only"); only && !session.findRun(*only) && only_computation < 0) {
        std::string ids;
        for (const auto& r : session.runs) ids += (ids.empty() ? "" : ", ") + r.id;
        std::string computations;
        for (const auto& c : study.computations)
            computations += (computations.empty() ? "" : ", ") + computationLabel(c.computation.id);
        throw core::InputError("--only: no run or computation with id '" + core::excerpt(*only, 40) + "' in " +
                               session_path.string() + " (runs: " + (ids.empty() ? "none" : ids) +
                               "; computations: " + (computations.empty() ? "none" : computations) + ")");
    }
    for (const auto& w : session.warnings) std::cerr << "warning: " << w << "\n";
    // Unreadable computations are reported, kept as they are and written back by --save-study.
    for (const auto& w : study.computation_warnings) std::cerr << "warning: " << w << "\n";
    const fs::path output_dir =
        a.value("output-dir").value_or((fs::path("out") / session_path.stem()).string());
    std::error_code ec;
    fs::create_directories(output_dir, ec);
    if (!fs::is_directory(output_dir))
        throw core::InputError("--output-dir: cannot create '" + output_dir.string() + "'");
    std::cout << "Session: " << session_path.string() << "\nResults: "
              << fs::absolute(output_dir).string() << "\n";

    int failures = 0;
    std::vector<std::string> restored;
    if (!a.has("recompute")) restored = core::study::restoreResults(study, output_dir, study_dir);
    const std::string only = a.value("only").value_or("");
    for (const auto& run : session.runs) {
        if (!only.empty() && (run.id != only || only_computation >= 0)) continue;
        if (std::find(restored.begin(), restored.end(), run.id) != restored.end()) {
            std::cout << "[" << run.id << "] restored from the study (inputs unchanged)\n";
            continue;
        }
        const auto reports = executeRuns(session, output_dir, study_dir, session_path.string(), run.id);
        if (reports.front().status != 0) ++failures;
        else core::study::captureResult(study, run.id, output_dir, study_dir);
    }
    // The workstation's computations, by its own executor (ComputationBatch.h).
    if (only.empty() || only_computation >= 0) {
        ComputationBatchOptions batch;
        batch.recompute = a.has("recompute");
        batch.only = only_computation;
        failures += executeComputations(study, output_dir, batch);
    }
    // An entry that could not be read (its warning is above) was not executed: a failure.
    if (only.empty() && !study.unreadable_computations.empty()) {
        failures += static_cast<int>(study.unreadable_computations.size());
        std::cerr << "[computations] " << study.unreadable_computations.size()
                  << " could not be read (see the warnings above) and were not run\n";
    }
    if (!a.has("no-figures") && !a.has("only")) {
        for (const auto& figure : session.figures) {
            try {
                if (!figureRenderer()) throw core::InputError("this build draws no figures");
                for (const auto& file : figureRenderer()(session, figure, output_dir))
                    std::cout << "[" << figure.id << "] wrote " << file.string() << "\n";
            } catch (const std::exception& e) {
                ++failures;
                std::cerr << "[" << figure.id << "] failed: " << e.what() << "\n";
            }
        }
    }
    if (auto save = a.value("save-study")) {
        core::study::writeStudyFile(study, *save, study_dir);
        std::cout << "Study with its results: " << *save << "\n";
    }
    std::cout << (failures ? "Finished with " + std::to_string(failures) + " failure(s)" : "Finished")
              << "; results in " << fs::absolute(output_dir).string() << "\n";
    return failures ? 1 : 0;
}

const RegisterCommand kRegister({"run", "execute a session file headless and write its data and figures",
                                 kHelp, runSession});

}  // namespace
}  // namespace spinscape::app
