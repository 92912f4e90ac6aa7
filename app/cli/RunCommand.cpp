// spinscape run SESSION: the headless form of the workstation's main job.

#include <filesystem>
#include <iostream>

#include "cli/Arguments.h"
#include "cli/Command.h"
#include "cli/SessionExecutor.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/io/NumberText.h"
#include "spinscape/core/session/Session.h"

namespace spinscape::app {
namespace {

namespace fs = std::filesystem;

const char* kHelp = R"(Usage: spinscape run (SESSION.json | --example) [options]

Executes a session headless: every run (a command with its options, see docs/session.md)
and then every figure, writing data (CSV, JSON) and figures (PNG) into one folder.

Options:
  --example            run the built-in example session (resources/sessions/example.json)
  --output-dir DIR     folder for the results (created; default out/<session file name>)
  --only ID            execute only the run with this id (figures are skipped)
  --no-figures         skip the figures

Exit status: 0 when every run and figure succeeded, 1 when some failed (each failure is
reported on stderr, the others still run), 2 for a bad session file or option.
)";

int runSession(const std::vector<std::string>& args) {
    const Arguments a(args,
                      {{"example", false}, {"output-dir"}, {"only"}, {"no-figures", false}},
                      "run");
    fs::path session_path;
    if (a.has("example")) {
        session_path = core::exampleSessionPath();
    } else if (a.positionals().size() == 1) {
        session_path = a.positionals()[0];
    } else {
        throw core::InputError("give one SESSION file or --example (see --help)");
    }
    const core::Session session = core::loadSession(session_path);
    if (auto only = a.value("only"); only && !session.findRun(*only)) {
        std::string ids;
        for (const auto& r : session.runs) ids += (ids.empty() ? "" : ", ") + r.id;
        throw core::InputError("--only: no run with id '" + core::excerpt(*only, 40) + "' in " +
                               session_path.string() + " (runs: " + ids + ")");
    }
    for (const auto& w : session.warnings) std::cerr << "warning: " << w << "\n";
    const fs::path output_dir =
        a.value("output-dir").value_or((fs::path("out") / session_path.stem()).string());
    std::error_code ec;
    fs::create_directories(output_dir, ec);
    if (!fs::is_directory(output_dir))
        throw core::InputError("--output-dir: cannot create '" + output_dir.string() + "'");
    std::cout << "Session: " << session_path.string() << "\nResults: "
              << fs::absolute(output_dir).string() << "\n";

    int failures = 0;
    for (const auto& r : executeRuns(session, output_dir, fs::absolute(session_path).parent_path(),
                                       session_path.string(), a.value("only").value_or("")))
        if (r.status != 0) ++failures;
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
    std::cout << (failures ? "Finished with " + std::to_string(failures) + " failure(s)" : "Finished")
              << "; results in " << fs::absolute(output_dir).string() << "\n";
    return failures ? 1 : 0;
}

const RegisterCommand kRegister({"run", "execute a session file headless and write its data and figures",
                                 kHelp, runSession});

}  // namespace
}  // namespace spinscape::app
