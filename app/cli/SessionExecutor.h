#pragma once
// Executes a session headless: each run is a registered command with its options written
// as JSON (so a session run and a command line are the same thing), its outputs placed in
// one folder; then each figure is drawn from those outputs.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "spinscape/core/session/Session.h"

namespace spinscape::app {

/// Command-line words for one run: {"model": "alflex", "both": true, "set": {"delta_e": 7}}
/// becomes --model alflex --both --set delta_e=7; "outputs" entries name files that are
/// placed in output_dir, "inputs" entries name earlier runs' files there, and "files"
/// entries are paths relative to session_dir (the session file's folder).
/// Throws InputError naming the run's JSON path.
std::vector<std::string> commandArguments(const core::SessionRun& run,
                                          const std::filesystem::path& output_dir,
                                          const std::filesystem::path& session_dir,
                                          const std::string& where);

struct RunReport {
    std::string id;
    int status = 0;
    std::string message;  ///< error text when status != 0
    std::vector<std::filesystem::path> files;
};

/// Runs every run of the session (or only `only` if not empty) in order. A failing run is
/// reported and the others still run; returns one report per run.
std::vector<RunReport> executeRuns(const core::Session& session,
                                   const std::filesystem::path& output_dir,
                                   const std::filesystem::path& session_dir,
                                   const std::string& source, const std::string& only = "");

/// Draws a figure of the session into output_dir; set by the figure code (app/gui or
/// render-only figures) so this file needs no Qt. Returns the files written.
using FigureRenderer = std::function<std::vector<std::filesystem::path>(
    const core::Session&, const core::SessionFigure&, const std::filesystem::path& output_dir)>;
void setFigureRenderer(FigureRenderer renderer);
const FigureRenderer& figureRenderer();

}  // namespace spinscape::app
