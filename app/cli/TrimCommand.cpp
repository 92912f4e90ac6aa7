// spinscape trim: a flight condition or a general equilibrium, as JSON.

#include <iostream>

#include "cli/Command.h"
#include "cli/ModelOptions.h"
#include "cli/RunRecord.h"
#include "cli/StartOptions.h"
#include "cli/TrimResultJson.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/WorkLimit.h"
#include "spinscape/core/io/AtomicFile.h"
#include "spinscape/core/trim/TrimConditions.h"

namespace spinscape::app {
namespace {

using core::InputError;

core::TrimSpec specFrom(const Arguments& a, const ModelSelection& m) {
    core::TrimSpec spec = trimSpecFrom(a, *m.system, m.state, m.wasAssigned("V"), "equilibrium");
    spec.free_parameters = a.values("free");
    return spec;
}

int runTrim(const std::vector<std::string>& args) {
    const RunClock clock;
    auto specs = modelOptionSpecs();
    for (const char* o : {"condition", "gamma", "bank", "load-factor", "roll-rate", "output", "multistart", "seed", "start"})
        specs.push_back({o});
    specs.push_back({"free", true, true});
    specs.push_back(kAllowLargeSpec);
    const Arguments a(args, specs, "trim");
    rejectPositionals(a);
    if (auto out = a.value("output")) core::checkWritable(*out);
    ModelSelection m = selectModel(a);
    nlohmann::json run = runRecord("trim", args, m.model, m.formulation, m.texts);
    if (auto start = a.value("start")) {
        // A point of an earlier result: its state is the guess, its parameters come along.
        const ResultStart from = startFromResult("--start", *start, *m.system, m.state, m.parameters, m.assigned);
        m.state = from.state;
        m.parameters = from.parameters;
        run["start"] = from.record;
    }
    const core::TrimSpec spec = specFrom(a, m);
    nlohmann::json j{{"model", m.system->name()}, {"condition", core::toString(spec.condition)},
                     {"settings", m.texts}};
    int status = 0;
    if (a.has("multistart")) {
        if (spec.condition != core::TrimCondition::Equilibrium)
            throw InputError("--multistart searches general equilibria: use --condition equilibrium");
        core::MultiStartOptions o;
        o.starts = a.integer("multistart", 64);
        const int seed = a.integer("seed", 1);  // >= 0: checked when parsed
        core::checkWork(o.starts, core::kMultiStarts, "--multistart", a.has("allow-large"));
        o.seed = static_cast<unsigned>(seed);
        const auto found = core::multiStartEquilibria(*m.system, m.parameters, o);
        j["equilibria"] = nlohmann::json::array();
        for (const auto& f : found) {
            nlohmann::json e = trimResultJson(*m.system, f.result);
            e["hits"] = f.hits;
            e["has_mirror_image"] = f.has_mirror;
            j["equilibria"].push_back(e);
        }
        std::cerr << "spinscape trim: " << found.size() << " distinct equilibria from " << o.starts << " starts\n";
    } else {
        const core::TrimResult r = core::trim(*m.system, m.state, m.parameters, spec);
        j["result"] = trimResultJson(*m.system, r);
        if (!r.converged()) {
            std::cerr << "spinscape trim: " << core::toString(r.status) << ": " << r.reason << "\n";
            status = 1;
        }
    }
    run["compute_seconds"] = clock.seconds();
    j["run"] = run;
    writeJson(a, j);
    return status;
}

const RegisterCommand kRegister(
    {"trim", "trim a flight condition or find equilibria (JSON out)",
     std::string(
         "Usage: spinscape trim --model NAME|FILE [--formulation F] [--condition C] [options]\n\n"
         "Solves f(x, p) = 0 with the condition's equations by Levenberg-Marquardt and prints JSON:\n"
         "status (converged, not converged, singular, out of limits), reason, residual norm,\n"
         "Jacobian condition number, iterations, state, parameters, outputs, eigenvalues.\n"
         "Exit status 1 when the trim did not converge (the JSON is still written, the reason is\n"
         "one line on stderr); 2 on bad input (one line on stderr, no output file).\n\n"
         "Conditions (--condition C, default equilibrium):\n"
         "  level        straight and level at V (--set V=...) and h (--set h=...): solves alpha,\n"
         "               theta, delta_e, thrust (and beta, delta_a, delta_r) - wind8\n"
         "  climb        the same at --gamma DEG (negative: descent)\n"
         "  turn         coordinated (beta = 0) level turn at --bank DEG or --load-factor N - wind8\n"
         "  roll         steady roll about the velocity vector at --roll-rate DEG/S, beta = 0,\n"
         "               solving delta_a, delta_r - wind5 or wind6 (g = 0)\n"
         "  equilibrium  f = 0 from the given state, any model\n\n"
         "Options:\n") +
         kModelOptionsHelp +
         "  --condition C          level, climb, turn, roll or equilibrium (above), e.g. --condition level\n"
         "  --gamma DEG            climb: flight-path angle in deg (+ up), e.g. --gamma 3\n"
         "  --bank DEG             turn: bank angle in deg (+ right wing down), e.g. --bank 30\n"
         "  --load-factor N        turn: load factor n = 1/cos(bank), dimensionless, e.g. --load-factor 2\n"
         "  --roll-rate DEG/S      roll: rate about the velocity vector in deg/s, e.g. --roll-rate 60\n"
         "  --free NAME            equilibrium: also solve for parameter NAME; repeatable,\n"
         "                         e.g. --free delta_e\n"
         "  --multistart N         equilibrium: search from N random starts (whole number >= 1), merging\n"
         "                         duplicates and mirror images, e.g. --multistart 64\n"
         "  --seed S               random seed of --multistart (whole number >= 0, default 1)\n"
         "  --allow-large          allow --multistart above 100000 starts\n"
         "  --start FILE[#SEL]     a point of an earlier result as the guess; its parameters\n"
         "                         come along unless --set gives them (docs/pipeline.md),\n"
         "                         e.g. --start branch.json#delta_e=-25\n"
         "  --output FILE          write the JSON to FILE (atomically) instead of stdout; an\n"
         "                         unwritable FILE fails first (exit 2) and leaves no file\n\n"
         "Examples:\n"
         "  spinscape trim --model f111a --condition level --set h=20000 --set V=500\n"
         "  spinscape trim --model f111a --condition turn --bank 30 --set h=20000 --set V=500\n"
         "  spinscape trim --model alflex --condition equilibrium --set delta_e=7 --set delta_a=0\n"
         "  spinscape trim --model alflex --multistart 64 --seed 3 --set delta_e=7 --output eq.json\n",
     runTrim});

}  // namespace
}  // namespace spinscape::app
