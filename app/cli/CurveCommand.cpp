// spinscape curve: two-parameter continuation of a fold (LP) or Hopf (HB) point of a saved
// result in the branch's parameter and one more (issue 4 items 5, 8).

#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/Command.h"
#include "cli/ContinuationCli.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/analysis/SurfaceIO.h"
#include "spinscape/core/continuation/CurveIterator.h"
#include "spinscape/core/continuation/ResultIO.h"

namespace spinscape::app {
namespace {

using core::InputError;
using core::Vector;
namespace cont = core::continuation;

const char* const kHelp =
    "Usage: spinscape curve --from RESULT.json (--point N | --label LP|HB [--index K])\n"
    "                       --free NAME=LO:HI --output CURVE.csv [options]\n\n"
    "Continues a fold (LP) or Hopf (HB) point of a saved result (the --special file of\n"
    "`spinscape continue`) in two parameters: the branch's own and NAME, reporting the\n"
    "codimension-two points on the curve (CP, BT, GH, ZH).\n\n"
    "  --from FILE.json       results of `spinscape continue` (its \"run\" record names the model)\n"
    "  --point N              the N-th entry of the file's special_points (0-based)\n"
    "  --label LP|HB          or the K-th (--index, default 0) special point with this label\n"
    "  --free NAME=LO:HI      the second free parameter and its range (display units)\n"
    "  --first NAME=LO:HI     range of the branch's parameter (default: the range of the run)\n"
    "  --output FILE.csv      one row per curve point (parameters, states, frequency, kappa,\n"
    "                         lyapunov, fold_coefficient, stability)\n"
    "  --special FILE.json    the curve, its special points, options and this run\n"
    "  --model, --formulation override the model recorded in the file\n";

const char* const kExample =
    "\nExample:\n"
    "  spinscape curve --from special.json --label LP --free delta_e=-10:10 \\\n"
    "      --output curve.csv --special curve-special.json\n";

std::vector<OptionSpec> specs() {
    std::vector<OptionSpec> s = continuationOptionSpecs();
    for (OptionSpec o : std::vector<OptionSpec>{{"from"}, {"point"}, {"label"}, {"index"}, {"free"},
                                                {"first"}, {"output"}, {"special"}})
        s.push_back(o);
    return s;
}

nlohmann::json readJson(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError("--from: cannot read '" + path + "'");
    try {
        nlohmann::json j;
        in >> j;
        return j;
    } catch (const std::exception& e) {
        throw InputError("--from " + path + ": malformed JSON: " + e.what());
    }
}

/// The chosen special point's index in /special_points.
std::size_t chooseIndex(const Arguments& args, const nlohmann::json& sps, const std::string& path) {
    if (args.has("point") == args.has("label"))
        throw InputError("give exactly one of --point N and --label LP|HB");
    if (args.has("point")) {
        const int n = args.integer("point", 0);
        if (n < 0 || static_cast<std::size_t>(n) >= sps.size())
            throw InputError("--point " + std::to_string(n) + ": " + path + " has " +
                             std::to_string(sps.size()) + " special points");
        return static_cast<std::size_t>(n);
    }
    const std::string label = *args.value("label");
    if (label != "LP" && label != "HB") throw InputError("--label: '" + label + "' must be LP or HB");
    const int k = args.integer("index", 0);
    int seen = 0;
    for (std::size_t i = 0; i < sps.size(); ++i)
        if (sps[i].is_object() && sps[i].value("type", std::string()) == label && seen++ == k) return i;
    throw InputError("--label " + label + " --index " + std::to_string(k) + ": " + path + " has " +
                     std::to_string(seen) + " " + label + " points");
}

/// Builds a fake argument list for loadSystem from the file's run record and overrides.
LoadedSystem systemFor(const Arguments& args, const nlohmann::json& j, const std::string& path) {
    std::vector<std::string> a;
    if (auto m = args.value("model")) a = {"--model", *m};
    else if (j.contains("run") && j["run"].contains("model")) a = {"--model", j["run"]["model"].get<std::string>()};
    else throw InputError("--from " + path + ": no /run/model recorded; give --model");
    if (auto f = args.value("formulation")) a.insert(a.end(), {"--formulation", *f});
    else if (!args.has("model") && j["run"].contains("formulation") && j["run"]["formulation"] != "")
        a.insert(a.end(), {"--formulation", j["run"]["formulation"].get<std::string>()});  // "" = default
    return loadSystem(Arguments(a, continuationOptionSpecs(), "curve"));
}

int run(const std::vector<std::string>& argv) {
    const Arguments args(argv, specs(), "curve");
    if (!args.positionals().empty())
        throw InputError("unexpected argument '" + args.positionals().front() + "' (see --help)");
    const std::string path = args.required("from");
    if (!args.has("output") && !args.has("special"))
        throw InputError("give --output FILE.csv and/or --special FILE.json");
    checkOutputs(args, {"output", "special"});
    const nlohmann::json j = readJson(path);
    if (!j.contains("special_points") || !j["special_points"].is_array())
        throw InputError("--from " + path + ": no /special_points array");
    const std::size_t index = chooseIndex(args, j["special_points"], path);
    const std::string where = path + ": /special_points/" + std::to_string(index);
    const cont::SpecialPoint sp = cont::specialPointFromJson(j["special_points"][index], where);
    if (sp.type != cont::SpecialPointType::LP && sp.type != cont::SpecialPointType::HB)
        throw InputError(where + ": a " + std::string(cont::label(sp.type)) + " point; curves start at LP or HB");
    const LoadedSystem loaded = systemFor(args, j, path);
    const auto& sys = *loaded.system;
    if (sp.parameters.size() != sys.parameterCount() || sp.state.size() != sys.stateCount())
        throw InputError(where + ": sizes do not match model " + sys.name());
    const ParameterRange second = parseParameterRange(sys, args.required("free"), "--free");
    ParameterRange first;
    if (auto f = args.value("first")) first = parseParameterRange(sys, *f, "--first");
    else if (j.contains("run") && j["run"].contains("free")) {
        const auto& fr = j["run"]["free"];
        std::ostringstream t;
        t.precision(17);
        t << fr.at("name").get<std::string>() << '=' << fr.at("min").get<double>() << ':' << fr.at("max").get<double>();
        first = parseParameterRange(sys, t.str(), path + ": /run/free");
    } else throw InputError("--from " + path + ": no /run/free recorded; give --first NAME=LO:HI");
    if (first.index == second.index) throw InputError("--free: " + second.name + " is the branch's own parameter");

    cont::CurveProblem problem;
    problem.system = loaded.system;
    problem.type = sp.type == cont::SpecialPointType::LP ? cont::CurveType::Fold : cont::CurveType::Hopf;
    problem.free_parameters = {first.index, second.index};
    problem.parameters = sp.parameters;
    problem.start_state = sp.state;
    problem.parameter_min = {first.min, second.min};
    problem.parameter_max = {first.max, second.max};
    const double start2 = sp.parameters[second.index];
    if (start2 < second.min || start2 > second.max)
        throw InputError("--free " + second.name + ": range does not contain the point's value " +
                         shortNumber(sys.parameters()[static_cast<std::size_t>(second.index)].toDisplay(start2)));
    const cont::ContinuationOptions options = continuationOptionsFrom(args);
    const cont::Curve curve = cont::continueCurveBothDirections(problem, options);
    if (auto out = args.value("output")) cont::writeCurveCsv(*out, sys, curve);
    if (auto s = args.value("special")) {
        nlohmann::json r = cont::resultsJson(sys, {}, {curve});
        r["run"] = runRecord("curve", argv, loaded);
        r["run"]["from"] = path;
        r["run"]["special_point_index"] = index;
        core::analysis::writeJson(*s, r);
    }
    std::ostringstream o;
    o << "curve: " << cont::toString(problem.type) << " curve in (" << first.name << ", " << second.name
      << "), " << curve.points.size() << " points, " << curve.special_points.size() << " special points";
    std::size_t shown = 0;
    for (const auto& c : curve.special_points) {
        if (c.type == cont::SpecialPointType::EP) continue;
        const core::Variable& v2 = sys.parameters()[static_cast<std::size_t>(second.index)];
        o << (shown++ ? "; " : ": ") << describeSpecialPoint(sys, c, first.index) << ' ' << second.name << '='
          << shortNumber(v2.toDisplay(c.parameters[second.index])) << (v2.display_unit == "1" ? "" : " " + v2.display_unit);
    }
    o << " (stop: " << cont::toString(curve.stop_backward) << "/" << cont::toString(curve.stop_forward) << ")";
    std::cout << o.str() << "\n";
    return 0;
}

const RegisterCommand registration({"curve", "two-parameter continuation of a fold (LP) or Hopf (HB) point",
                                    std::string(kHelp) + kContinuationOptionsHelp + kExample, run});

}  // namespace
}  // namespace spinscape::app
