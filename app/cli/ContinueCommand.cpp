// spinscape continue: one-parameter continuation of equilibria from a start point, with
// optional discovery of disconnected branches and branch switching (issue 4 items 1-4, 7-8).

#include <algorithm>
#include <iostream>
#include <sstream>

#include "cli/Command.h"
#include "cli/ContinuationCli.h"
#include "cli/RunRecord.h"
#include "cli/StartOptions.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/WorkLimit.h"
#include "spinscape/core/analysis/BranchDiscovery.h"
#include "spinscape/core/analysis/SurfaceIO.h"
#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/core/continuation/ResultIO.h"
#include "cli/RotaryValidColumn.h"
#include "spinscape/core/io/AtomicFile.h"
#include "spinscape/core/io/JsonText.h"

namespace spinscape::app {
namespace {

using core::InputError;
using core::Vector;
namespace cont = core::continuation;
namespace an = core::analysis;

const char* const kHelp =
    "Usage: spinscape continue --model M --free NAME=LO:HI [options]\n\n"
    "One-parameter continuation of equilibria f(x, NAME) = 0 from a start point, with\n"
    "stability (S/U/L labels) and special points (LP, HB, BP, EP) at every point.\n\n"
    "  --free NAME=LO:HI      the free parameter and its range (display units), inside the\n"
    "                         model's range (describe lists it); NAME alone: that whole range\n"
    "  --allow-outside-range  let --free go beyond the model's range (e.g. f111a's delta_e past\n"
    "                         its stops [-25, 10] deg, Warley 1973 App. A): the model is\n"
    "                         extrapolated there, and the summary and run note say so\n"
    "  --both                 continue in both directions from the start (else increasing)\n"
    "  --switch               switch branches at every BP found; include those branches\n"
    "  --discover             also search for disconnected branches: multi-start Newton and\n"
    "                         deflation at 9 values over the free range, ends included;\n"
    "                         mirror images\n"
    "  --starts N             random starts per search value (default 64)\n"
    "  --output FILE.csv      one row per point: parameters, states (name[unit]), stability\n"
    "  --special FILE.json    branches, special points, options and this run (reproducible)\n"
    "  --show STATE           state shown in the summary (default: the first state)\n"
    "Exit status: 0 with points, 1 when no point converged (e.g. stop not-converging: the\n"
    "reason on stderr; the files are still written), 2 for bad input.\n"
    "Start:\n";

const char* const kExample =
    "\nExample:\n"
    "  spinscape continue --model alflex --free delta_a=-20:20 --set delta_e=7 --start trivial \\\n"
    "      --both --output branch.csv --special special.json\n";

std::vector<OptionSpec> specs() {
    auto s = continuationOptionSpecs();
    for (OptionSpec o : trimConditionSpecs()) s.push_back(o);
    for (OptionSpec o : std::vector<OptionSpec>{{"free"}, {"start"}, {"both", false}, {"switch", false},
                                                {"discover", false}, {"starts"}, {"output"},
                                                {"special"}, {"show"}, {"allow-outside-range", false}})
        s.push_back(o);
    return s;
}

std::string summary(const core::DynamicalSystem& sys, const std::vector<cont::Branch>& branches,
                    Eigen::Index free, Eigen::Index shown) {
    std::size_t points = 0;
    std::vector<std::string> labels;
    for (const auto& b : branches) {
        points += b.points.size();
        for (const auto& sp : b.special_points)
            if (sp.type != cont::SpecialPointType::EP) labels.push_back(describeSpecialPoint(sys, sp, free, shown));
    }
    std::ostringstream o;
    o << "continue: " << branches.size() << (branches.size() == 1 ? " branch, " : " branches, ") << points
      << " points, " << labels.size() << " special points";
    for (std::size_t i = 0; i < labels.size(); ++i) o << (i ? "; " : ": ") << labels[i];
    if (!branches.empty())
        o << " (stop: " << cont::toString(branches[0].stop_backward) << "/"
          << cont::toString(branches[0].stop_forward) << ")";
    return o.str();
}

int run(const std::vector<std::string>& argv) {
    const RunClock clock;
    const Arguments args(argv, specs(), "continue");
    if (!args.positionals().empty())
        throw InputError("unexpected argument '" + args.positionals().front() + "' (see --help)");
    if (!args.has("output") && !args.has("special"))
        throw InputError("give --output FILE.csv and/or --special FILE.json");
    checkOutputs(args, {"output", "special"});
    const LoadedSystem loaded = loadSystem(args);
    const auto& sys = *loaded.system;
    // Inside the model's range unless the user asks explicitly (a range NAME alone is that range).
    const std::string free_text = args.required("free");
    const bool outside_ok = args.has("allow-outside-range") && free_text.find('=') != std::string::npos;
    const ParameterRange free = parseParameterRange(sys, free_text, "--free", !outside_ok);
    const cont::ContinuationOptions options = continuationOptionsFrom(args);
    const std::string start = args.value("start").value_or("trivial");
    const StartPoint from = startPoint(loaded, args, start);
    Vector p = from.parameters;
    std::string note = from.note;
    const core::Variable& free_var = sys.parameters()[static_cast<std::size_t>(free.index)];
    if (free.min < free_var.lower || free.max > free_var.upper) {
        std::ostringstream o;  // a stream: GCC 12 -O3 warns falsely (-Wrestrict) on "[" + string
        o << (note.empty() ? "" : "; ") << free.name << " beyond the model's range ["
          << shortNumber(free_var.toDisplay(free_var.lower)) << ", " << shortNumber(free_var.toDisplay(free_var.upper))
          << "] " << free_var.display_unit << ": extrapolated";
        note += o.str();
    }
    if (p[free.index] < free.min || p[free.index] > free.max) {
        p[free.index] = std::clamp(p[free.index], free.min, free.max);
        note += std::string(note.empty() ? "" : "; ") + free.name + " started at the range end";
    }
    const Vector x0 = equilibriumStart(loaded, from.state, p, start, note);
    Eigen::Index shown = 0;
    if (auto s = args.value("show")) shown = sys.requireStateIndex(*s);

    cont::ContinuationProblem problem;
    problem.system = loaded.system;
    problem.free_parameter = free.index;
    problem.parameters = p;
    problem.start_state = x0;
    problem.parameter_min = free.min;
    problem.parameter_max = free.max;
    std::vector<cont::Branch> branches;
    std::vector<std::string> origins;
    const bool both = args.has("both");
    if (args.has("discover") || args.has("switch")) {
        an::BranchDiscoveryOptions d;
        d.multistart = args.has("discover");
        d.switch_at_branch_points = args.has("switch");
        d.discovery.random_starts = args.integer("starts", 64);
        core::checkWork(d.discovery.random_starts, core::kMultiStarts, "--starts", args.has("allow-large"));
        auto result = an::discoverBranches(problem, options, d);
        for (auto& db : result.branches) {
            branches.push_back(std::move(db.branch));
            origins.emplace_back(an::toString(db.origin));
        }
    } else {
        branches.push_back(both ? cont::continueBothDirections(problem, options)
                                : cont::continueBranch(problem, options, cont::Direction::Forward));
        origins.emplace_back("start");
    }
    if (auto out = args.value("output")) {
        if (auto r = args.value("rotary"))  // which set is valid where (docs/closed-loop.md)
            core::writeFileAtomically(*out, withRotaryValidColumn(cont::branchesCsv(sys, branches), branches,
                                                                  loaded.model, loaded.formulation, *r == "on"));
        else
            cont::writeBranchesCsv(*out, sys, branches);
    }
    if (auto sp = args.value("special")) {
        nlohmann::json j = cont::resultsJsonWithoutPoints(sys, branches, {});  // points go as text
        j["run"] = runRecord("continue", argv, loaded);
        j["run"]["free"] = {{"name", free.name},
                            {"min", sys.parameters()[static_cast<std::size_t>(free.index)].toDisplay(free.min)},
                            {"max", sys.parameters()[static_cast<std::size_t>(free.index)].toDisplay(free.max)}};
        j["run"]["branch_origins"] = origins;
        j["run"]["note"] = note;
        j["run"]["start"] = from.record;
        j["run"]["compute_seconds"] = clock.seconds();
        core::writeFileAtomically(*sp, core::documentText(j, cont::resultPointsText(j, branches, {})));
    }
    // One line: the summary, then what was done to the start (if anything).
    std::cout << summary(sys, branches, free.index, shown) << (note.empty() ? "" : " [" + note + "]") << "\n";
    // Success needs points: a run that converged nowhere (not even at its start) failed.
    std::size_t points = 0;
    for (const auto& b : branches) points += b.points.size();
    if (points == 0) {
        std::cerr << "spinscape continue: no point converged (stop: ";
        if (branches.empty()) std::cerr << "no branch";
        else std::cerr << cont::toString(branches[0].stop_backward) << "/" << cont::toString(branches[0].stop_forward);
        std::cerr << ")\n";
        return 1;
    }
    return 0;
}

const RegisterCommand registration({"continue", "one-parameter continuation of equilibria (branches, stability, LP/HB/BP)",
                                    std::string(kHelp) + kStartHelp + kTrimConditionHelp + "Model and continuation:\n" +
                                        kContinuationOptionsHelp + kExample,
                                    run});

}  // namespace
}  // namespace spinscape::app
