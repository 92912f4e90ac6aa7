// spinscape curve: two-parameter continuation of a fold (LP) or Hopf (HB) point of a saved
// result in the branch's parameter and one more (issue 4 items 5, 8).

#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli/Command.h"
#include "cli/ContinuationCli.h"
#include "cli/CurveFromCurve.h"
#include "cli/RotaryValidColumn.h"
#include "cli/RunRecord.h"
#include "cli/StartOptions.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/analysis/SurfaceIO.h"
#include "spinscape/core/continuation/CurveIterator.h"
#include "spinscape/core/continuation/ResultIO.h"
#include "spinscape/core/io/AtomicFile.h"
#include "spinscape/core/io/JsonText.h"

namespace spinscape::app {
namespace {

using core::InputError;
using core::Vector;
namespace cont = core::continuation;

const char* const kHelp =
    "Usage: spinscape curve --from RESULT.json#SELECTOR --free NAME=LO:HI --output CURVE.csv\n"
    "                       [options]\n\n"
    "Continues a fold (LP) or Hopf (HB) point of a saved result (the --special file of\n"
    "`spinscape continue`) in two parameters: the branch's own and NAME, reporting the\n"
    "codimension-two points on the curve (CP, BT, GH, ZH). From a BT or ZH of a saved\n"
    "curve (the --special file of `spinscape curve`) it starts the other curve there, in\n"
    "the same two parameters: at a fold curve's BT the Hopf curve, on its Hopf side only\n"
    "(kappa = omega^2 > 0) unless --neutral-saddles.\n\n"
    "  --from FILE.json#SEL   an LP or HB point of a `spinscape continue` result, or a BT\n"
    "                         or ZH of a `spinscape curve` result (curve.json#BT1), e.g.\n"
    "                         special.json#LP1, special.json#HB2, special.json#3 (its N-th\n"
    "                         special point), special.json#LP,delta_e=5 (the LP nearest\n"
    "                         delta_e = 5); selectors: docs/pipeline.md. The file's \"run\"\n"
    "                         record names the model (found from any folder)\n"
    "  --point N              the same as FILE.json#N (0-based)\n"
    "  --label LP|HB          the same as FILE.json#LPk with k = --index K + 1 (default K 0)\n"
    "  --kind fold|hopf       the curve to start: LP gives fold, HB hopf; at a curve's BT or\n"
    "                         ZH the other curve's kind (the default there)\n"
    "  --free NAME=LO:HI      the second free parameter and its range (display units); at a\n"
    "                         curve's BT/ZH: default that curve's, over its recorded range\n"
    "  --first NAME=LO:HI     range of the branch's parameter (default: the range of the run)\n"
    "  --neutral-saddles      from a BT, also follow the Hopf system's kappa < 0 side\n"
    "                         (neutral saddles, no Hopf points): the curve runs both ways\n"
    "  --output FILE.csv      one row per curve point (parameters, states, frequency, kappa,\n"
    "                         lyapunov, fold_coefficient, stability)\n"
    "  --special FILE.json    the curve, its special points, options and this run\n"
    "  --model, --formulation override the model recorded in the file\n";

const char* const kExample =
    "\nExample:\n"
    "  spinscape curve --from special.json#LP1 --free delta_e=-10:10 \\\n"
    "      --output curve.csv --special curve-special.json\n"
    "  spinscape curve --from curve-special.json#BT1 --kind hopf --output hopf.csv\n";

std::vector<OptionSpec> specs() {
    std::vector<OptionSpec> s = continuationOptionSpecs();
    for (OptionSpec o : std::vector<OptionSpec>{{"from"}, {"point"}, {"label"}, {"index"}, {"free"},
                                                {"first"}, {"output"}, {"special"}, {"kind"},
                                                {"neutral-saddles", false}})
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

/// The selector: FILE#SELECTOR, or the older --point N / --label L [--index K] spelled as one.
std::string chooseSelector(const Arguments& args, const std::string& given) {
    if (args.has("point") && args.has("label")) throw InputError("give one of --point N and --label LP|HB");
    if (!given.empty() && (args.has("point") || args.has("label")))
        throw InputError("--from: the point is named twice (FILE#" + given + " and --point/--label)");
    if (args.has("point")) return std::to_string(args.integer("point", 0));
    if (!args.has("label")) return given;
    const std::string label = *args.value("label");
    if (label != "LP" && label != "HB") throw InputError("--label: '" + label + "' must be LP or HB");
    const int k = args.integer("index", 0);
    if (k < 0) throw InputError("--index: must be >= 0");
    return label + std::to_string(k + 1);
}

/// Builds a fake argument list for loadSystem from the file's run record and overrides.
/// The rotary-balance set of the curve: --rotary, else the one the `continue` run used (its
/// recorded arguments), so the curve runs on the surface its branch was computed on.
std::optional<std::string> rotarySet(const Arguments& args, const nlohmann::json& j) {
    if (auto r = args.value("rotary")) return r;
    if (!j.contains("run") || !j["run"].contains("args") || !j["run"]["args"].is_array()) return std::nullopt;
    const auto& a = j["run"]["args"];
    for (size_t k = 0; k + 1 < a.size(); ++k)
        if (a[k] == "--rotary" && a[k + 1].is_string()) return a[k + 1].get<std::string>();
    return std::nullopt;
}

LoadedSystem systemFor(const Arguments& args, const nlohmann::json& j, const std::string& path) {
    std::vector<std::string> a;
    if (auto m = args.value("model")) a = {"--model", *m};
    else if (j.contains("run") && j["run"].contains("model")) a = {"--model", recordedModel(j["run"], path)};
    else throw InputError("--from " + path + ": no /run/model recorded; give --model");
    if (auto f = args.value("formulation")) a.insert(a.end(), {"--formulation", *f});
    else if (!args.has("model") && j["run"].contains("formulation") && j["run"]["formulation"] != "")
        a.insert(a.end(), {"--formulation", j["run"]["formulation"].get<std::string>()});  // "" = default
    if (const auto r = rotarySet(args, j)) a.insert(a.end(), {"--rotary", *r});
    return loadSystem(Arguments(a, continuationOptionSpecs(), "curve"));
}

int run(const std::vector<std::string>& argv) {
    const RunClock clock;
    const Arguments args(argv, specs(), "curve");
    if (!args.positionals().empty())
        throw InputError("unexpected argument '" + args.positionals().front() + "' (see --help)");
    if (args.has("set"))
        throw InputError("--set: a curve starts at its point's own parameters (set them in the `continue` run)");
    const core::ResultReference ref = core::splitResultReference(args.required("from"));
    if (ref.inline_json) throw InputError("--from: give a result file of `spinscape continue` (FILE.json#LP1)");
    const std::string path = ref.file;
    if (!args.has("output") && !args.has("special"))
        throw InputError("give --output FILE.csv and/or --special FILE.json");
    checkOutputs(args, {"output", "special"});
    const nlohmann::json j = readJson(path);
    const std::string selector = chooseSelector(args, ref.selector);
    const LoadedSystem loaded = systemFor(args, j, path);
    const auto& sys = *loaded.system;
    const ResultStart from = startFromResult("--from", path + "#" + selector, sys, loaded.state,
                                             loaded.parameters, {});
    const std::string where = from.point.describe();
    const std::string& label = from.point.label;
    // A BT or ZH of a saved curve starts the other curve there (issue 10 item 7).
    const std::optional<CurveOfPoint> on_curve =
        label == "BT" || label == "ZH" ? curveOfSpecialPoint(j, from.point.where) : std::nullopt;
    if (label != "LP" && label != "HB" && !on_curve)
        throw InputError("--from " + where + ": " + (label.empty() ? "not a special point" : "a " + label + " point") +
                         (label == "BT" || label == "ZH" ? " of a branch, not of a curve" : "") +
                         "; curves start at LP or HB, or at a BT or ZH of a curve (e.g. --from " + path + "#LP1)");
    if (on_curve) {
        const nlohmann::json& at = j.at(nlohmann::json::json_pointer(from.point.where));
        const std::string note = at.value("note", std::string());
        if (!at.value("converged", false))
            throw InputError("--from " + where + ": this " + label + " was not located" +
                             (note.empty() ? "" : " (" + note + ")") + "; the other curve starts only at a located one");
    }
    cont::CurveType type = label == "LP" ? cont::CurveType::Fold : cont::CurveType::Hopf;
    if (on_curve) type = on_curve->type == cont::CurveType::Fold ? cont::CurveType::Hopf : cont::CurveType::Fold;
    if (auto k = args.value("kind")) {
        if (*k != "fold" && *k != "hopf") throw InputError("--kind: '" + *k + "' must be fold or hopf");
        const cont::CurveType asked = *k == "fold" ? cont::CurveType::Fold : cont::CurveType::Hopf;
        if (!on_curve && asked != type)
            throw InputError("--kind " + *k + ": an " + label + " point starts a " +
                             (type == cont::CurveType::Fold ? "fold" : "Hopf") + " curve");
        type = asked;
    }
    const bool hopf_at_bt = type == cont::CurveType::Hopf && label == "BT";
    if (args.has("neutral-saddles") && !hopf_at_bt)
        throw InputError("--neutral-saddles: only for a Hopf curve started at a BT (--from CURVE.json#BT1 --kind hopf)");
    cont::SpecialPoint sp;
    sp.state = from.state;
    sp.parameters = from.parameters;
    // The two parameters: the branch's and --free, or (from a curve) that curve's two, each
    // with --first / --free, else its recorded range.
    auto rangeOf = [&](Eigen::Index k, const char* option) {
        const std::string& name = sys.parameters()[static_cast<std::size_t>(k)].name;
        if (const auto recorded = recordedRange(j.value("run", nlohmann::json()), name))
            return parseParameterRange(sys, *recorded, path + ": the recorded range of " + name);
        return parseParameterRange(sys, name, std::string("--") + option + " (none recorded in " + path + ")", true);
    };
    ParameterRange second, first;
    if (auto f = args.value("free")) second = parseParameterRange(sys, *f, "--free");
    else if (on_curve) second = rangeOf(on_curve->free_parameters[1], "free");
    else second = parseParameterRange(sys, args.required("free"), "--free");
    if (auto f = args.value("first")) first = parseParameterRange(sys, *f, "--first");
    else if (on_curve) first = rangeOf(on_curve->free_parameters[0], "first");
    else if (const auto recorded = recordedFreeRange(j.value("run", nlohmann::json())))
        first = parseParameterRange(sys, *recorded, path + ": /run/free");
    else throw InputError("--from " + path + ": no /run/free recorded; give --first NAME=LO:HI");
    if (first.index == second.index)
        throw InputError("--free: " + second.name + (on_curve ? " is the curve's first parameter" : " is the branch's own parameter"));

    cont::CurveProblem problem;
    problem.system = loaded.system;
    problem.type = type;
    problem.free_parameters = {first.index, second.index};
    problem.parameters = sp.parameters;
    problem.start_state = sp.state;
    problem.parameter_min = {first.min, second.min};
    problem.parameter_max = {first.max, second.max};
    for (const ParameterRange* r : {&first, &second}) {
        const double start = sp.parameters[r->index];
        if (start < r->min || start > r->max)
            throw InputError(std::string(r == &first ? "--first " : "--free ") + r->name +
                             ": range does not contain the point's value " +
                             shortNumber(sys.parameters()[static_cast<std::size_t>(r->index)].toDisplay(start)));
    }
    const cont::ContinuationOptions options = continuationOptionsFrom(args);
    // From a BT the Hopf system's forward side is the Hopf curve (kappa grows from 0); its
    // other side holds neutral saddles, not Hopf points, and is followed only when asked.
    const cont::Curve curve = hopf_at_bt && !args.has("neutral-saddles")
                                  ? cont::continueCurve(problem, options, cont::Direction::Forward)
                                  : cont::continueCurveBothDirections(problem, options);
    if (auto out = args.value("output")) {
        if (const auto r = rotarySet(args, j)) {  // which set is valid where (docs/closed-loop.md)
            std::vector<core::Vector> states;
            for (const auto& p : curve.points) states.push_back(p.state);
            core::writeFileAtomically(*out, withRotaryValidColumn(cont::curveCsv(sys, curve), states, loaded.model,
                                                                  loaded.formulation, *r == "on"));
        } else {
            cont::writeCurveCsv(*out, sys, curve);
        }
    }
    if (auto s = args.value("special")) {
        nlohmann::json r = cont::resultsJsonWithoutPoints(sys, {}, {curve});  // points go as text
        r["run"] = runRecord("curve", argv, loaded);
        r["run"]["from"] = path + "#" + selector;
        r["run"]["start"] = from.record;
        r["run"]["compute_seconds"] = clock.seconds();
        core::writeFileAtomically(*s, core::documentText(r, cont::resultPointsText(r, {}, {curve})));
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
    if (hopf_at_bt)
        o << (args.has("neutral-saddles") ? "; from the BT: neutral saddles (kappa < 0) before it, Hopf points after"
                                          : "; from the BT: its Hopf side (kappa > 0) only");
    std::cout << o.str() << "\n";
    return 0;
}

const RegisterCommand registration({"curve", "two-parameter continuation of a fold (LP) or Hopf (HB) point",
                                    std::string(kHelp) + kContinuationOptionsHelp + kExample, run});

}  // namespace
}  // namespace spinscape::app
