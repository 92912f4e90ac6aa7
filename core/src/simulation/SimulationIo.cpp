#include "spinscape/core/simulation/SimulationIo.h"

#include <cmath>
#include <ostream>

#include "spinscape/core/io/AtomicFile.h"

namespace spinscape::core {

void writeHistoryCsv(const std::string& path, const SimulationResult& result) {
    writeFileAtomically(path, [&](std::ostream& out) {
        out.precision(17);  // round-trip digits: a history row is a start (docs/pipeline.md)
        out << "t[s]";
        for (const auto& c : result.columns) out << ',' << c.header();
        out << '\n';
        const size_t nc = result.columns.size();
        for (size_t i = 0; i < result.sampleCount(); ++i) {
            out << result.times[i];
            for (size_t c = 0; c < nc; ++c)
                out << ',' << result.columns[c].toDisplay(result.rows[i * nc + c]);
            out << '\n';
        }
    });
}

nlohmann::json rowToJson(const std::vector<Variable>& columns, const std::vector<double>& row) {
    nlohmann::json j = nlohmann::json::object();
    for (size_t c = 0; c < columns.size() && c < row.size(); ++c) {
        const double v = columns[c].toDisplay(row[c]);
        j[columns[c].header()] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
    }
    return j;
}

nlohmann::json eventsReport(const SimulationResult& result, const nlohmann::json& run) {
    nlohmann::json j;
    j["format"] = "spinscape-simulation-events";
    j["version"] = 1;
    j["run"] = run;
    j["end_reason"] = toString(result.end_reason);
    j["end_message"] = result.end_message;
    j["t_end_s"] = result.t_end;
    j["steps"] = result.steps;
    j["rejected_steps"] = result.rejected_steps;
    j["evaluations"] = result.evaluations;
    j["events"] = nlohmann::json::array();
    for (const auto& e : result.events) {
        j["events"].push_back({{"type", e.type},
                               {"name", e.name},
                               {"detail", e.detail},
                               {"t_s", e.time},
                               {"stopped_run", e.stopped_run},
                               {"state", rowToJson(result.columns, e.row)}});
    }
    if (result.sampleCount() > 0) {
        const size_t nc = result.columns.size();
        std::vector<double> last(result.rows.end() - static_cast<long>(nc), result.rows.end());
        j["final"] = rowToJson(result.columns, last);
    }
    return j;
}

void writeEventsJson(const std::string& path, const SimulationResult& result,
                     const nlohmann::json& run) {
    writeFileAtomically(path, eventsReport(result, run).dump(2) + "\n");
}

}  // namespace spinscape::core
