#pragma once
// A session: everything a user made - the runs (continuations, curves, maps, simulations),
// the figures drawn from them, and the GUI's view state - in one versioned JSON file that
// the GUI and `spinscape run` read and write alike (architecture: "Session").

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace spinscape::core {

/// One computation. `spec` keeps the run's own fields (model, free parameter, ...) as
/// written; the executor of its `type` validates them and names the JSON path on error.
struct SessionRun {
    std::string id;    ///< unique in the session; figures refer to runs by id
    std::string type;  ///< "continuation", "curve", "map", "simulation", "basin", "trim"
    nlohmann::json spec;
};

/// One picture made from runs: a plot, a 3-D view, an animation.
struct SessionFigure {
    std::string id;
    std::string type;  ///< "branch-plot", "curve-plot", "surface", "attitude", "time-plot", ...
    nlohmann::json spec;
};

struct Session {
    static constexpr int kFormatVersion = 1;
    std::string title;
    std::string description;
    std::vector<SessionRun> runs;
    std::vector<SessionFigure> figures;
    nlohmann::json view = nlohmann::json::object();  ///< GUI state, kept as written
    std::vector<std::string> warnings;  ///< unknown keys etc., reported, not fatal

    const SessionRun* findRun(const std::string& id) const;
};

/// Reads a session file. Throws InputError naming the file and JSON path (or line:column
/// for malformed JSON). Unknown keys become warnings, so newer files still open.
Session loadSession(const std::filesystem::path& path);
/// Parses a session from JSON; `source` names it in messages. References (figure -> run)
/// are resolved after everything is read, so order in the file does not matter.
Session parseSession(const nlohmann::json& json, const std::string& source);
nlohmann::json toJson(const Session& session);
/// Writes atomically (temporary + rename): an interrupted save never loses the old file.
void saveSession(const Session& session, const std::filesystem::path& path);

/// The example session shipped in resources/sessions/.
std::filesystem::path exampleSessionPath();

/// "file.json:12:5" for a nlohmann parse_error at byte `byte` of `text`.
std::string lineColumnOf(const std::string& text, std::size_t byte);

}  // namespace spinscape::core
