#include "cli/ComputationOutputs.h"

#include <charconv>
#include <sstream>

#include "cli/ModelOptions.h"
#include "cli/RunRecord.h"
#include "cli/TrimResultJson.h"
#include "spinscape/core/analysis/SurfaceIO.h"
#include "spinscape/core/continuation/ResultIO.h"
#include "spinscape/core/cycles/CycleIO.h"
#include "spinscape/core/io/AtomicFile.h"
#include "spinscape/core/io/JsonText.h"
#include "spinscape/core/simulation/SimulationIo.h"

namespace spinscape::app {

namespace fs = std::filesystem;
namespace cont = core::continuation;
namespace an = core::analysis;
namespace study = core::study;
using nlohmann::json;

std::string computationLabel(int id) {
    std::ostringstream label;  // a stream: GCC 12 -O3 warns falsely (-Wrestrict) on "c" + string
    label << 'c' << id;
    return label.str();
}

namespace {

// Shortest text that reads back to v (as the study file writes its numbers).
std::string numberText(double v) {
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
    return std::string(buffer, end);
}

// The parameters that differ from the model's defaults, as the --set texts a command line
// would have given ("delta_e=7"; display units): the record's "sets" and a trim's "settings".
std::vector<std::string> settingTexts(const core::DynamicalSystem& sys, const core::Vector& p) {
    std::vector<std::string> texts;
    const core::Vector defaults = sys.defaultParameters();
    for (std::size_t k = 0; k < sys.parameters().size(); ++k) {
        const auto i = static_cast<Eigen::Index>(k);
        if (i < p.size() && p[i] != defaults[i])
            texts.push_back(sys.parameters()[k].name + "=" +
                            numberText(sys.parameters()[k].toDisplay(p[i])));
    }
    return texts;
}

// The parameters a computation works at, for its record's "sets".
core::Vector parametersOf(const study::Computation& c) {
    switch (c.kind) {
        case study::ComputationKind::Continuation:
            return c.continuation.problem.parameters;
        case study::ComputationKind::Curve:
            return c.curve.problem.parameters;
        case study::ComputationKind::Simulation:
            return c.simulation.parameters;
        case study::ComputationKind::Basin:
            return c.basin.parameters;
        case study::ComputationKind::Surface:
            return c.surface.parameters;
        case study::ComputationKind::Cycles:
            return c.cycles.problem.parameters;
        case study::ComputationKind::Trim:
            return c.trim.parameters;
        case study::ComputationKind::Map:
            return c.map.counts.parameters;
    }
    return {};
}

json recordOf(const study::Computation& c, const study::Result& r) {
    const std::string label = computationLabel(c.id);
    json run = runRecord("run", {"--only", label}, c.model.name, c.model.formulation,
                         settingTexts(*c.system, parametersOf(c)));
    run["computation"] = {{"id", c.id},
                          {"label", label},
                          {"name", c.name},
                          {"kind", std::string(study::toString(c.kind))},
                          {"provenance", c.provenance.describe()}};
    run["note"] = r.message;
    run["compute_seconds"] = r.seconds;
    return run;
}

json freeRange(const core::DynamicalSystem& sys, Eigen::Index k, double lo, double hi) {
    const core::Variable& v = sys.parameters()[static_cast<std::size_t>(k)];
    return {{"name", v.name}, {"min", v.toDisplay(lo)}, {"max", v.toDisplay(hi)}};
}

class Writer {
  public:
    Writer(const study::Computation& c, const fs::path& dir)
        : stem_(computationLabel(c.id)), dir_(dir) {}
    fs::path path(const std::string& suffix) {
        files_.push_back(dir_ / (stem_ + "-" + suffix));
        return files_.back();
    }
    std::vector<fs::path> files() && { return std::move(files_); }

  private:
    std::string stem_;
    fs::path dir_;
    std::vector<fs::path> files_;
};

}  // namespace

std::vector<fs::path> writeComputationOutputs(const study::Computation& c, const study::Result& r,
                                              const fs::path& output_dir) {
    const core::DynamicalSystem& sys = *c.system;
    Writer out(c, output_dir);
    json run = recordOf(c, r);
    switch (c.kind) {
        case study::ComputationKind::Continuation: {
            if (r.branches.empty()) break;
            cont::writeBranchesCsv(out.path("branches.csv"), sys, r.branches);
            json j = cont::resultsJson(sys, r.branches, {});
            const auto& p = c.continuation.problem;
            run["free"] = freeRange(sys, p.free_parameter, p.parameter_min, p.parameter_max);
            run["branch_origins"] = r.branch_origins;
            run["start"] = c.provenance.describe();
            j["run"] = std::move(run);
            an::writeJson(out.path("special.json"), j);
            break;
        }
        case study::ComputationKind::Curve: {
            if (r.curves.empty()) break;
            cont::writeCurveCsv(out.path("curve.csv"), sys, r.curves.front());
            json j = cont::resultsJson(sys, {}, r.curves);
            run["from"] = c.provenance.describe();
            j["run"] = std::move(run);
            an::writeJson(out.path("curve.json"), j);
            break;
        }
        case study::ComputationKind::Simulation: {
            if (!r.simulation) break;
            const auto& s = c.simulation;
            run.update({{"system", sys.name()},
                        {"start", c.provenance.describe()},
                        {"integrator", core::toString(s.integrator.kind)},
                        {"dt", s.integrator.dt},
                        {"duration", s.duration_s},
                        {"scenario", ""},
                        {"initial_state", namedValues(sys.states(), s.initial_state)},
                        {"parameters", namedValues(sys.parameters(), s.parameters)}});
            core::writeHistoryCsv(out.path("history.csv").string(), *r.simulation);
            core::writeEventsJson(out.path("events.json").string(), *r.simulation, run);
            break;
        }
        case study::ComputationKind::Trim: {
            if (!r.trim) break;
            json j{{"model", sys.name()},
                   {"condition", core::toString(c.trim.spec.condition)},
                   {"settings", settingTexts(sys, c.trim.parameters)},
                   {"result", trimResultJson(sys, *r.trim)},
                   {"run", std::move(run)}};
            core::writeFileAtomically(out.path("trim.json"),
                                      j.dump(2) + "\n");  // as `trim --output`
            break;
        }
        case study::ComputationKind::Basin: {
            if (!r.basin) break;
            core::writeBasinCsv(out.path("basins.csv").string(), *r.basin, sys);
            json j = core::toJson(*r.basin, sys);
            j["run"] = std::move(run);
            core::writeFileAtomically(out.path("basins.json"), core::documentText(j));
            break;
        }
        case study::ComputationKind::Surface: {
            if (!r.surface) break;
            json j = an::surfaceJson(sys, *r.surface);
            j["options"] = cont::toJson(c.surface.continuation);
            if (r.counts) {
                const an::CatastropheMap map = an::makeCatastropheMap(sys.name(), *r.counts, r.surface->fold_curves);
                an::writeText(out.path("counts.csv"), an::countsCsv(sys, map.grid));
                j["catastrophe_map"] = an::catastropheMapJson(sys, map);
            }
            j["run"] = std::move(run);
            an::writeJson(out.path("surface.json"), j);
            an::writeText(out.path("surface.csv"), an::surfaceCsv(sys, *r.surface));
            break;
        }
        case study::ComputationKind::Map: {
            if (!r.map) break;
            json j = r.surface ? an::surfaceJson(sys, *r.surface) : json::object();
            if (r.surface) j["options"] = cont::toJson(c.map.surface.continuation);
            an::writeText(out.path("counts.csv"), an::countsCsv(sys, r.map->grid));
            j["catastrophe_map"] = an::catastropheMapJson(sys, *r.map);
            j["run"] = std::move(run);
            an::writeJson(out.path("map.json"), j);
            if (r.surface) an::writeText(out.path("surface.csv"), an::surfaceCsv(sys, *r.surface));
            break;
        }
        case study::ComputationKind::Cycles: {
            if (r.cycle_families.empty()) break;
            core::cycles::writeFamilyCsv(out.path("cycles.csv"), sys, r.cycle_families.front());
            json j = {
                {"kind", "cycle-families"}, {"system", sys.name()}, {"families", json::array()}};
            for (const auto& f : r.cycle_families)
                j["families"].push_back(core::cycles::toJson(sys, f, true));
            const auto& p = c.cycles.problem;
            run["free"] = freeRange(sys, p.free_parameter, p.parameter_min, p.parameter_max);
            run["start"] = c.provenance.describe();
            j["run"] = std::move(run);
            an::writeJson(out.path("cycles.json"), j);
            break;
        }
    }
    return std::move(out).files();
}

}  // namespace spinscape::app
