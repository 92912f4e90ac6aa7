#include "cli/TrimResultJson.h"

#include <cmath>

#include "cli/ModelOptions.h"

namespace spinscape::app {

nlohmann::json trimResultJson(const core::DynamicalSystem& s, const core::TrimResult& r) {
    core::Vector f(s.stateCount()), y(static_cast<Eigen::Index>(s.outputs().size()));
    s.evaluate(r.x, r.p, f);
    s.evaluateOutputs(r.x, r.p, y);
    nlohmann::json eig = nlohmann::json::array();
    for (const auto& e : r.eigenvalues) eig.push_back({e.real(), e.imag()});
    auto finite = [](double v) {
        return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
    };
    return {{"status", core::toString(r.status)},
            {"reason", r.reason},
            {"residual_norm", finite(r.residual_norm)},
            {"condition_number", finite(r.condition_number)},
            {"iterations", r.iterations},
            {"stable", r.stable},
            {"state", namedValues(s.states(), r.x)},
            {"parameters", namedValues(s.parameters(), r.p)},
            {"outputs", namedValues(s.outputs(), y)},
            {"f", namedRates(s.states(), f)},
            {"eigenvalues[1/s]", eig},
            {"warnings", r.warnings}};
}

}  // namespace spinscape::app
