// spinscape eval: f(x, p), the derived outputs, the table flags and (optionally) the
// moment balance and Jacobian at one state.

#include "cli/Command.h"
#include "cli/ModelOptions.h"
#include "spinscape/core/io/AtomicFile.h"
#include "spinscape/core/models/MomentBalance.h"

namespace spinscape::app {
namespace {

int runEval(const std::vector<std::string>& args) {
    auto specs = modelOptionSpecs();
    specs.push_back({"output"});
    specs.push_back({"moments", false});
    specs.push_back({"jacobian", false});
    const Arguments a(args, specs, "eval");
    rejectPositionals(a);
    // Fail on an unwritable --output before any work, and leave no file behind.
    if (auto out = a.value("output")) core::checkWritable(*out);
    const ModelSelection m = selectModel(a);
    const auto& s = *m.system;
    core::Vector f(s.stateCount());
    s.evaluate(m.state, m.parameters, f);
    core::Vector y(static_cast<Eigen::Index>(s.outputs().size()));
    s.evaluateOutputs(m.state, m.parameters, y);
    const core::EvaluationFlags flags = s.flags(m.state, m.parameters);
    nlohmann::json j{{"model", s.name()},
                     {"state", namedValues(s.states(), m.state)},
                     {"parameters", namedValues(s.parameters(), m.parameters)},
                     {"f", namedRates(s.states(), f)},
                     {"outputs", namedValues(s.outputs(), y)},
                     {"outside_table", flags.outside_table},
                     {"flag_detail", flags.detail}};
    if (a.has("moments")) {
        if (const auto mb = core::momentBalance(s, m.state, m.parameters)) {
            nlohmann::json terms = nlohmann::json::array();
            for (const auto& t : mb->terms)
                terms.push_back({{"term", t.name}, {"group", t.group}, {"pdot[deg/s^2]", t.pdot * core::kDegPerRad},
                                 {"qdot[deg/s^2]", t.qdot * core::kDegPerRad}, {"rdot[deg/s^2]", t.rdot * core::kDegPerRad}});
            j["moment_balance"] = terms;
        } else {
            j["moment_balance"] = nullptr;
        }
    }
    if (a.has("jacobian")) {
        core::Matrix J(s.stateCount(), s.stateCount());
        s.jacobianState(m.state, m.parameters, J);
        nlohmann::json rows = nlohmann::json::array();
        for (Eigen::Index i = 0; i < J.rows(); ++i) {
            std::vector<double> r;
            for (Eigen::Index k = 0; k < J.cols(); ++k) r.push_back(J(i, k));
            rows.push_back(r);
        }
        j["jacobian_internal_units"] = rows;
    }
    writeJson(a, j);
    return 0;
}

const RegisterCommand kRegister(
    {"eval", "f(x, p) and derived outputs of a model at a state",
     std::string("Usage: spinscape eval --model NAME|FILE [--formulation F] [--state NAME=VALUE ...]\n"
                 "                      [--set NAME=VALUE ...] [--moments] [--jacobian] [--output FILE]\n\n"
                 "Evaluates the right-hand side at the state (defaults, then --state/--set) and prints\n"
                 "JSON: the state, parameters, the rates f (display units per second), the derived\n"
                 "outputs and whether an aerodynamic table was left.\n") +
         kModelOptionsHelp +
         "  --moments              add the moment balance: pdot, qdot, rdot in deg/s^2 split into\n"
         "                         inertial, aerodynamic and control terms (Jahnke 1998 figs 3, 6, 8)\n"
         "  --jacobian             add df/dx in internal units (SI, rad; row i, column k:\n"
         "                         (unit of x_i)/s per unit of x_k)\n"
         "  --output FILE          write the JSON to FILE (atomically) instead of stdout;\n"
         "                         an unwritable FILE fails first (exit 2) and leaves no file\n\n"
         "Rates are in the state's display unit per second (alpha_dot[deg/s], p_dot[deg/s^2],\n"
         "V_dot[ft/s^2] for f111a). Exit status 2 on bad input (one line on stderr).\n\n"
         "Examples:\n"
         "  spinscape eval --model alflex --state alpha=10 --set delta_e=5\n"
         "  spinscape eval --model f111a --set V=500 --set h=20000 --moments --output f.json\n",
     runEval});

}  // namespace
}  // namespace spinscape::app
