#include "cli/SessionExecutor.h"

#include <iostream>
#include <set>
#include <sstream>

#include "cli/Command.h"
#include "spinscape/core/Error.h"

namespace spinscape::app {

namespace fs = std::filesystem;
using core::InputError;
using nlohmann::json;

namespace {

std::string scalarText(const json& value, const std::string& where) {
    if (value.is_string()) return value.get<std::string>();
    if (value.is_number_integer()) return std::to_string(value.get<long long>());
    if (value.is_number()) {
        std::ostringstream out;
        out.precision(17);
        out << value.get<double>();
        return out.str();
    }
    throw InputError(where + ": expected a string or a number");
}

FigureRenderer& rendererSlot() {
    static FigureRenderer renderer;
    return renderer;
}

}  // namespace

std::vector<std::string> commandArguments(const core::SessionRun& run, const fs::path& output_dir,
                                          const fs::path& session_dir, const std::string& where) {
    std::vector<std::string> words;
    static const std::set<std::string> reserved = {"id", "type", "inputs", "outputs", "files", "description"};
    for (const auto& [key, value] : run.spec.items()) {
        if (reserved.count(key)) continue;
        const std::string at = where + "/" + key;
        const std::string option = "--" + key;
        if (value.is_boolean()) {
            if (value.get<bool>()) words.push_back(option);
        } else if (value.is_object()) {  // {"delta_e": 7} -> --set delta_e=7
            for (const auto& [name, v] : value.items())
                words.insert(words.end(), {option, name + "=" + scalarText(v, at + "/" + name)});
        } else if (value.is_array()) {
            for (std::size_t i = 0; i < value.size(); ++i)
                words.insert(words.end(), {option, scalarText(value[i], at + "/" + std::to_string(i))});
        } else {
            words.insert(words.end(), {option, scalarText(value, at)});
        }
    }
    // "inputs" (files earlier runs wrote) and "outputs" are plain names in output_dir.
    for (const char* group : {"inputs", "outputs"}) {
        if (!run.spec.contains(group)) continue;
        const json& files = run.spec[group];
        const std::string at = where + "/" + group;
        if (!files.is_object()) throw InputError(at + ": must be an object");
        for (const auto& [key, value] : files.items()) {
            if (!value.is_string()) throw InputError(at + "/" + key + ": must be a file name");
            const fs::path name = value.get<std::string>();
            if (name.has_parent_path() || name.is_absolute())
                throw InputError(at + "/" + key + ": '" + name.string() +
                                 "' must be a plain file name (files live in the output folder)");
            words.insert(words.end(), {"--" + key, (output_dir / name).string()});
        }
    }
    // "files": paths relative to the session file's folder (models, scenarios it ships with).
    if (run.spec.contains("files")) {
        const json& files = run.spec["files"];
        if (!files.is_object()) throw InputError(where + "/files: must be an object");
        for (const auto& [key, value] : files.items()) {
            if (!value.is_string()) throw InputError(where + "/files/" + key + ": must be a path");
            const fs::path path = value.get<std::string>();
            words.insert(words.end(), {"--" + key, (path.is_absolute() ? path : session_dir / path).string()});
        }
    }
    return words;
}

std::vector<RunReport> executeRuns(const core::Session& session, const fs::path& output_dir,
                                   const fs::path& session_dir, const std::string& source,
                                   const std::string& only) {
    std::vector<RunReport> reports;
    for (std::size_t i = 0; i < session.runs.size(); ++i) {
        const core::SessionRun& run = session.runs[i];
        if (!only.empty() && run.id != only) continue;
        RunReport report;
        report.id = run.id;
        const std::string where = source + ": /runs/" + std::to_string(i);
        try {
            const CommandSpec* command = CommandRegistry::instance().find(run.type);
            if (!command || run.type == "run")
                throw InputError(where + "/type: '" + run.type + "' is not a command");
            const auto words = commandArguments(run, output_dir, session_dir, where);
            std::cout << "[" << run.id << "] spinscape " << run.type;
            for (const auto& w : words) std::cout << " " << w;
            std::cout << "\n" << std::flush;
            report.status = command->run(words);
            if (run.spec.contains("outputs"))
                for (const auto& [key, value] : run.spec["outputs"].items())
                    report.files.push_back(output_dir / value.get<std::string>());
        } catch (const std::exception& e) {
            report.status = 2;
            report.message = e.what();
            std::cerr << "[" << run.id << "] failed: " << e.what() << "\n";
        }
        reports.push_back(std::move(report));
    }
    return reports;
}

void setFigureRenderer(FigureRenderer renderer) { rendererSlot() = std::move(renderer); }
const FigureRenderer& figureRenderer() { return rendererSlot(); }

}  // namespace spinscape::app
