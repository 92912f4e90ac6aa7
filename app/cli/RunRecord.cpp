#include "cli/RunRecord.h"

#include <filesystem>

namespace spinscape::app {

namespace fs = std::filesystem;

namespace {
// loadModel's rule: a model containing '/' or ending in .json is a file.
bool isModelFile(const std::string& model) {
    return model.find('/') != std::string::npos || (model.size() > 5 && model.ends_with(".json"));
}
}  // namespace

nlohmann::json runRecord(const std::string& command, const std::vector<std::string>& args,
                         const std::string& model, const std::string& formulation,
                         const std::vector<std::string>& sets) {
    std::error_code ec;
    nlohmann::json r{{"command", command},
                     {"args", args},
                     {"cwd", fs::current_path(ec).string()},
                     {"model", model},
                     {"formulation", formulation},
                     {"sets", sets}};
    if (isModelFile(model)) {
        const fs::path absolute = fs::weakly_canonical(fs::absolute(model, ec), ec);
        if (!ec) r["model_path"] = absolute.string();
    }
    return r;
}

std::string recordedModel(const nlohmann::json& run, const std::string& result_path) {
    const std::string model = run.value("model", std::string());
    std::error_code ec;
    if (const std::string p = run.value("model_path", std::string());
        !p.empty() && fs::is_regular_file(p, ec))
        return p;
    if (isModelFile(model) && fs::path(model).is_relative()) {
        const fs::path beside = fs::path(result_path).parent_path() / model;
        if (fs::is_regular_file(beside, ec)) return beside.string();
        if (const std::string cwd = run.value("cwd", std::string()); !cwd.empty())
            if (fs::is_regular_file(fs::path(cwd) / model, ec))
                return (fs::path(cwd) / model).string();
    }
    return model;
}

double RunClock::seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace spinscape::app
