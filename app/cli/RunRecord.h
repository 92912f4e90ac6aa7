#pragma once
// The "run" record every JSON result carries: the command and its words, the working folder
// (so `spinscape replay` reruns it there), the model as given and, for a model file, its
// absolute path (so a later command finds it from any folder), the start it came from
// (StartOptions.h) and the compute time.

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace spinscape::app {

/// {"command", "args", "cwd", "model", "model_path" (files only), "formulation", "sets"}.
nlohmann::json runRecord(const std::string& command, const std::vector<std::string>& args,
                         const std::string& model, const std::string& formulation,
                         const std::vector<std::string>& sets);

/// The model a recorded run used, to load it again: the recorded absolute path if that file
/// exists, else the recorded text relative to the result file's folder if that exists, else
/// the text as recorded (a built-in name, or a path relative to the current folder).
std::string recordedModel(const nlohmann::json& run, const std::string& result_path);

/// Wall-clock time of a command, for the record's "compute_seconds".
class RunClock {
  public:
    double seconds() const;

  private:
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace spinscape::app
