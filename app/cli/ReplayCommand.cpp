// spinscape replay RESULT.json: reruns the command a result's "run" record names, in the
// recorded folder with its outputs sent to a scratch folder, and checks that the new result
// reproduces the file (issue 17 item 3).

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/Arguments.h"
#include "cli/Command.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/simulation/JsonCursor.h"

namespace spinscape::app {
namespace {

namespace fs = std::filesystem;
using core::InputError;
using nlohmann::json;

const char* const kHelp = R"(Usage: spinscape replay RESULT.json [--keep DIR] [--tolerance X]

Reads the "run" record of a JSON result (trim --output, continue/curve --special, map
--output, simulate --events, basin --json), runs the same command with the same options in
the recorded working folder, its outputs written to a scratch folder instead, and compares
the new result with RESULT.json: the structure and every text exactly, every number to a
relative tolerance. The run record itself and compute times ("seconds") are not compared.

  --keep DIR             write the replayed outputs to DIR and keep them (default: a
                         scratch folder, removed afterwards)
  --tolerance X          relative tolerance of numbers (default 1e-9)

Exit status 0 when the result is reproduced, 1 when not (the first difference on stderr),
2 for bad input (no run record, a missing recorded folder, ...).

Example:
  spinscape replay branch.json
)";

// Options whose value is a file the command writes.
const char* const kOutputs[] = {"output", "special", "events",   "json",
                                "csv",    "counts",  "write-job"};

bool isOutput(const std::string& name) {
    for (const char* o : kOutputs)
        if (name == o) return true;
    return false;
}

fs::path absoluteIn(const fs::path& folder, const std::string& p) {
    std::error_code ec;
    return fs::weakly_canonical(fs::path(p).is_absolute() ? fs::path(p) : folder / p, ec);
}

/// The recorded words with each output redirected into `scratch`; `target` receives the
/// replayed path of the output that is `result`.
std::vector<std::string> redirect(std::vector<std::string> args, const fs::path& cwd,
                                  const fs::path& result, const fs::path& scratch,
                                  fs::path& target) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i].rfind("--", 0) != 0) continue;
        const auto eq = args[i].find('=');
        const std::string name =
            args[i].substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
        if (!isOutput(name)) continue;
        std::string* value = nullptr;
        std::string inline_value;
        if (eq != std::string::npos) {
            inline_value = args[i].substr(eq + 1);
            value = &inline_value;
        } else if (i + 1 < args.size()) {
            value = &args[++i];
        } else {
            continue;
        }
        const fs::path replayed =
            scratch / (std::to_string(i) + "-" + fs::path(*value).filename().string());
        if (absoluteIn(cwd, *value) == result) target = replayed;
        *value = replayed.string();
        if (eq != std::string::npos) args[i] = "--" + name + "=" + inline_value;
    }
    return args;
}

struct Comparison {
    double tolerance = 1e-9;
    std::size_t numbers = 0;
    std::string difference;  ///< first difference, "" when none
};

std::string text(const json& j) {
    std::string s = j.dump();
    return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

void compare(const json& a, const json& b, const std::string& path, Comparison& c) {
    if (!c.difference.empty()) return;
    if (a.is_number() && b.is_number()) {
        const double x = a.get<double>(), y = b.get<double>();
        ++c.numbers;
        if (std::abs(x - y) > c.tolerance * std::max({1e-300, std::abs(x), std::abs(y)}) &&
            std::abs(x - y) > 1e-300)
            c.difference = path + ": " + text(a) + " vs " + text(b);
        return;
    }
    if (a.type() != b.type()) {
        c.difference = path + ": " + text(a) + " vs " + text(b);
    } else if (a.is_object()) {
        for (const auto& [key, value] : a.items()) {
            if (key == "run" || key == "seconds" || key == "compute_seconds") continue;
            if (!b.contains(key))
                c.difference = path + "/" + key + ": missing in the replay";
            else
                compare(value, b[key], path + "/" + key, c);
        }
        for (const auto& [key, value] : b.items())
            if (!a.contains(key) && c.difference.empty())
                c.difference = path + "/" + key + ": new in the replay";
    } else if (a.is_array()) {
        if (a.size() != b.size())
            c.difference =
                path + ": " + std::to_string(a.size()) + " entries vs " + std::to_string(b.size());
        for (std::size_t i = 0; i < a.size() && c.difference.empty(); ++i)
            compare(a[i], b[i], path + "/" + std::to_string(i), c);
    } else if (a != b) {
        c.difference = path + ": " + text(a) + " vs " + text(b);
    }
}

/// Runs the command in `cwd` (the recorded folder), coming back afterwards.
int runIn(const fs::path& cwd, const CommandSpec& command, const std::vector<std::string>& args) {
    const fs::path here = fs::current_path();
    fs::current_path(cwd);
    try {
        const int status = command.run(args);
        fs::current_path(here);
        return status;
    } catch (...) {
        fs::current_path(here);
        throw;
    }
}

int runReplay(const std::vector<std::string>& argv) {
    const Arguments a(argv, {{"keep"}, {"tolerance"}}, "replay");
    if (a.positionals().size() != 1) throw InputError("give one RESULT.json (see --help)");
    const std::string file = a.positionals()[0];
    const json original = core::readJsonFile(file);
    if (!original.is_object() || !original.contains("run") || !original["run"].is_object())
        throw InputError(
            file +
            ": no /run record (results of trim, continue, curve, map, simulate, basin have one)");
    const json& run = original["run"];
    const std::string name = run.value("command", std::string());
    const CommandSpec* command = CommandRegistry::instance().find(name);
    if (!command || name == "replay" || name == "run")
        throw InputError(file + ": /run/command: '" + name + "' cannot be replayed");
    const fs::path cwd = run.value("cwd", fs::absolute(file).parent_path().string());
    std::error_code ec;
    if (!fs::is_directory(cwd, ec))
        throw InputError(file + ": /run/cwd: the recorded folder '" + cwd.string() +
                         "' does not exist");
    const auto words = run.value("args", std::vector<std::string>{});
    Comparison c;
    c.tolerance = a.number("tolerance", c.tolerance);
    if (!(c.tolerance >= 0)) throw InputError("--tolerance: must be >= 0");
    const bool keep = a.has("keep");
    const fs::path scratch =
        keep ? fs::path(*a.value("keep"))
             : fs::temp_directory_path() / ("spinscape-replay-" + std::to_string(getpid()));
    fs::create_directories(scratch, ec);
    if (!fs::is_directory(scratch))
        throw InputError("--keep: cannot create '" + scratch.string() + "'");
    fs::path target;
    const auto replay_args =
        redirect(words, cwd, absoluteIn(fs::current_path(), file), fs::absolute(scratch), target);
    if (target.empty()) {
        if (!keep) fs::remove_all(scratch, ec);
        throw InputError(file + ": the recorded command (" + name +
                         ") does not name this file as an output");
    }
    std::cout << "replay: " << name;
    for (const auto& w : words) std::cout << ' ' << w;
    std::cout << "\n";
    runIn(cwd, *command, replay_args);
    if (fs::exists(target))
        compare(original, core::readJsonFile(target.string()), "", c);
    else
        c.difference = "the replay wrote no result";
    if (!keep) fs::remove_all(scratch, ec);
    if (!c.difference.empty()) {
        std::cerr << "replay: " << file << " is not reproduced: " << c.difference << "\n";
        return 1;
    }
    std::cout << "replay: " << file << " reproduced (" << c.numbers << " numbers within "
              << c.tolerance << " relative)\n";
    return 0;
}

const RegisterCommand kRegister({"replay",
                                 "rerun the command that made a result and check it is reproduced",
                                 kHelp, runReplay});

}  // namespace
}  // namespace spinscape::app
