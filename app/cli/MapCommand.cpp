// spinscape map: equilibrium surface over two parameters with its fold/Hopf curves, and
// optionally the catastrophe map's equilibrium counts on a grid (issue 4 items 6, 8).

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "cli/Command.h"
#include "cli/ContinuationCli.h"
#include "cli/RotaryValidColumn.h"
#include "cli/RunRecord.h"
#include "cli/StartOptions.h"
#include "cli/grid/GridRun.h"
#include "cli/grid/MapGrid.h"
#include "cli/grid/SurfaceGrid.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/analysis/CatastropheMap.h"
#include "spinscape/core/analysis/SurfaceBuilder.h"
#include "spinscape/core/analysis/SurfaceIO.h"
#include "spinscape/core/continuation/ResultIO.h"

namespace spinscape::app {
namespace {

using core::InputError;
using core::Vector;
namespace cont = core::continuation;
namespace an = core::analysis;

const char* const kHelp =
    "Usage: spinscape map --model M --free P1=LO:HI --over P2=LO:HI --lift STATE\n"
    "                     --output SURFACE.json [options]\n\n"
    "Equilibrium surface: branches in P1 (continued both ways from the start) at --steps\n"
    "values of P2, stitched into triangles, with the fold (LP) and Hopf (HB) curves on it;\n"
    "optionally the catastrophe map: distinct equilibria counted by multi-start Newton and\n"
    "deflation at every node of a P1 x P2 grid, and the regions of equal count.\n\n"
    "  --free P1=LO:HI        parameter along the branches, range in display units\n"
    "  --over P2=LO:HI        parameter across the branches (the rows)\n"
    "  --steps N              rows, P2 values evenly spaced, ends included (default 21)\n"
    "  --lift STATE           the state on the vertical axis of the surface\n"
    "  --start S              the seed of the sheet at the first row, carried row to row by\n"
    "                         Newton; as for `continue` (below)\n"
    "  --at VALUE             P1 value where each row's branch starts (default: current value,\n"
    "                         clamped to the range)\n"
    "  --discover             multi-start/deflation in every row (disconnected branches)\n"
    "  --fold-curves M        two-parameter (default), located, off\n"
    "  --no-hopf              no HB curves\n"
    "  --output FILE.json     surface: vertices, triangles, fold curves, branches, run\n"
    "  --csv FILE.csv         one row per vertex: parameters, states (name[unit]), stability\n"
    "  --counts FILE.csv      catastrophe-map counts (P1, P2, count, stable_count)\n"
    "  --grid WxH             count grid nodes (default 41x41)\n"
    "  --starts N             random Newton starts per grid node (default 16, plus the\n"
    "                         previous node's roots and deflation; each grid row is its own\n"
    "                         warm-start chain, so any partition gives the same counts)\n"
    "  --chunk-rows N         rows per chunk (surface rows, count grid rows), the unit of\n"
    "                         checkpoints and of hand-out to MPI ranks; a chunk's rows run on\n"
    "                         the threads (default 4)\n"
    "  --threads N            threads per process for a chunk's rows (default: the node's\n"
    "                         cores shared by the MPI ranks on it, all cores without MPI)\n"
    "Start:\n";

const char* const kExample =
    "\nExample:\n"
    "  spinscape map --model alflex --free delta_a=-20:20 --over delta_e=-7:13 --steps 21 \\\n"
    "      --lift p --output surface.json --csv surface.csv --counts counts.csv --grid 41x41\n";

std::vector<OptionSpec> specs() {
    std::vector<OptionSpec> s = continuationOptionSpecs();
    for (OptionSpec o : trimConditionSpecs()) s.push_back(o);
    for (OptionSpec o : std::vector<OptionSpec>{{"free"}, {"over"}, {"steps"}, {"lift"}, {"start"}, {"at"},
                                                {"discover", false}, {"fold-curves"}, {"no-hopf", false},
                                                {"output"}, {"csv"}, {"counts"}, {"grid"}, {"starts"},
                                                {"chunk-rows"}, {"threads"}})
        s.push_back(o);
    for (auto& o : gridOptionSpecs()) s.push_back(o);
    return s;
}

an::FoldCurveMethod parseFoldCurves(const std::string& t) {
    if (t == "two-parameter") return an::FoldCurveMethod::TwoParameter;
    if (t == "located") return an::FoldCurveMethod::Located;
    if (t == "off") return an::FoldCurveMethod::Off;
    throw InputError("--fold-curves: '" + t + "' (choices: two-parameter, located, off)");
}

/// --grid WxH, each side in [2, 2001]: checked before any work.
std::pair<int, int> countGridSize(const Arguments& args) {
    const auto [w, h] = parseSize(args.value("grid").value_or("41x41"), "--grid");
    if (w < 2 || h < 2 || w > 2001 || h > 2001) throw InputError("--grid: each side must be in [2, 2001]");
    return {w, h};
}

/// The count grid through runGrid (chunks of rows, MPI ranks); nullopt on ranks other than 0.
std::optional<an::CountGrid> countGrid(const core::DynamicalSystem& sys, const Arguments& args,
                                       const ParameterRange& r1, const ParameterRange& r2, const Vector& p) {
    const auto [w, h] = countGridSize(args);
    an::CountGridOptions o;
    o.parameter1 = r1.index;
    o.parameter2 = r2.index;
    o.parameter1_min = r1.min;
    o.parameter1_max = r1.max;
    o.parameter2_min = r2.min;
    o.parameter2_max = r2.max;
    o.steps1 = w;
    o.steps2 = h;
    o.parameters = p;
    o.discovery.random_starts = args.integer("starts", 16);
    if (o.discovery.random_starts < 0) throw InputError("--starts: must not be negative");
    o.discovery.deflation_start_limit = 4;
    return runCountGrid(sys, o, args);
}

int run(const std::vector<std::string>& argv) {
    const RunClock clock;
    const Arguments args(argv, specs(), "map");
    if (!args.positionals().empty())
        throw InputError("unexpected argument '" + args.positionals().front() + "' (see --help)");
    args.required("output");
    checkOutputs(args, {"output", "csv", "counts"});
    countGridSize(args);
    const LoadedSystem loaded = loadSystem(args);
    const auto& sys = *loaded.system;
    const ParameterRange r1 = parseParameterRange(sys, args.required("free"), "--free");
    const ParameterRange r2 = parseParameterRange(sys, args.required("over"), "--over");
    if (r1.index == r2.index) throw InputError("--over: must name another parameter than --free");
    const int steps = args.integer("steps", 21);
    if (steps < 1 || steps > 1001) throw InputError("--steps: must be in [1, 1001]");
    // The start's parameters (a trim's thrust, a result point's controls) hold for the count
    // grid too. Both grids run on every MPI rank (count grid first, then the surface's rows);
    // rank 0 alone writes.
    const std::string start = args.value("start").value_or("trivial");
    const StartPoint from = startPoint(loaded, args, start);
    std::optional<an::CountGrid> grid;
    if (args.has("counts")) grid = countGrid(sys, args, r1, r2, from.parameters);
    an::SurfaceOptions o;
    o.parameter1 = r1.index;
    o.parameter2 = r2.index;
    o.parameter1_min = r1.min;
    o.parameter1_max = r1.max;
    for (int k = 0; k < steps; ++k)
        o.parameter2_values.push_back(steps == 1 ? r2.min : r2.min + (r2.max - r2.min) * k / (steps - 1));
    o.lifted_state = sys.requireStateIndex(args.required("lift"));
    o.parameters = from.parameters;
    const auto& v1 = sys.parameters()[static_cast<std::size_t>(r1.index)];
    const double at = args.has("at") ? v1.fromDisplay(args.number("at", 0.0)) : from.parameters[r1.index];
    o.parameter1_start = std::clamp(at, r1.min, r1.max);
    o.continuation = continuationOptionsFrom(args);
    o.discover = args.has("discover");
    o.fold_curves = parseFoldCurves(args.value("fold-curves").value_or("two-parameter"));
    o.hopf_curves = !args.has("no-hopf");
    Vector p0 = from.parameters;
    p0[r1.index] = o.parameter1_start;
    p0[r2.index] = o.parameter2_values.front();
    std::string note = from.note;
    o.seeds.push_back(equilibriumStart(loaded, from.state, p0, start, note));
    const std::optional<an::EquilibriumSurface> rows = runSurfaceGrid(loaded.system, o, args);
    if (!rows || !isResultProcess()) return 0;
    const an::EquilibriumSurface& surface = *rows;
    nlohmann::json j = an::surfaceJson(sys, surface);
    j["options"] = cont::toJson(o.continuation);
    j["run"] = runRecord("map", argv, loaded);
    j["run"]["note"] = note;
    j["run"]["start"] = from.record;
    std::string counts_summary;
    if (grid) {
        const an::CatastropheMap map = an::makeCatastropheMap(sys.name(), std::move(*grid), surface.fold_curves);
        an::writeText(*args.value("counts"), an::countsCsv(sys, map.grid));
        j["catastrophe_map"] = an::catastropheMapJson(sys, map);
        std::map<int, int> per_count;
        for (const auto& r : map.regions) ++per_count[r.count];
        std::ostringstream c;
        c << "; counts " << map.grid.counts.cols() << "x" << map.grid.counts.rows() << ": regions";
        for (const auto& [count, n] : per_count) c << ' ' << n << "x" << count;
        c << ", " << map.count_changes_on_folds << "/" << map.count_changes << " count changes cross a fold curve";
        counts_summary = c.str();
    }
    j["run"]["compute_seconds"] = clock.seconds();
    // On one rotary-balance set (--rotary on|off): per vertex, whether that set is the one
    // flown there (the rule of `continue`, docs/closed-loop.md).
    const std::optional<std::string> rotary = args.value("rotary");
    std::vector<Vector> vertex_states;
    if (rotary) {
        for (const auto& v : surface.vertices) vertex_states.push_back(v.state);
        j["rotary_valid"] = rotaryValidFlags(vertex_states, loaded.model, loaded.formulation, *rotary == "on");
    }
    an::writeJson(*args.value("output"), j);
    if (auto csv = args.value("csv"))
        an::writeText(*csv, rotary ? withRotaryValidColumn(an::surfaceCsv(sys, surface), vertex_states, loaded.model,
                                                           loaded.formulation, *rotary == "on")
                                   : an::surfaceCsv(sys, surface));
    int lp = 0, hb = 0;
    for (const auto& c : surface.fold_curves) (c.type == cont::SpecialPointType::LP ? lp : hb)++;
    std::cout << "map: " << surface.parameter2_values.size() << " rows, " << surface.branches.size()
              << " branches, " << surface.vertices.size() << " vertices, " << surface.triangles.size()
              << " triangles, " << lp << " LP curves, " << hb << " HB curves" << counts_summary
              << (note.empty() ? "" : " [" + note + "]") << "\n";
    return 0;
}

const RegisterCommand registration({"map", "equilibrium surface over two parameters, fold/Hopf curves, equilibrium counts",
                                    std::string(kHelp) + kStartHelp + kTrimConditionHelp + "Model and continuation:\n" +
                                        kContinuationOptionsHelp + kGridOptionsHelp + kExample,
                                    run});

}  // namespace
}  // namespace spinscape::app
