#include "spinscape/core/analysis/GravityHomotopy.h"

#include <cmath>

#include "spinscape/core/Error.h"
#include "spinscape/core/analysis/EquilibriumSolver.h"
#include "spinscape/core/continuation/Continuation.h"

namespace spinscape::core::analysis {

using continuation::Branch;
using continuation::StopReason;

Vector withVerticalSpinAxis(const DynamicalSystem& system, const Vector& state) {
    if (state.size() != system.stateCount())
        throw InputError("vertical spin axis: state has the wrong size");
    const Eigen::Index ip = system.requireStateIndex("p"), iq = system.requireStateIndex("q"),
                       ir = system.requireStateIndex("r"), ith = system.requireStateIndex("theta"),
                       iph = system.requireStateIndex("phi");
    Vector x = state;
    const double p = x[ip], q = x[iq], r = x[ir];
    const double w_abs = std::sqrt(p * p + q * q + r * r);
    if (w_abs == 0.0) return x;
    // sign(W) = sign(r) keeps |phi| <= 90 deg; theta = asin(-p/W) is always within +-90 deg.
    const double w = (r < 0.0) ? -w_abs : w_abs;
    x[ith] = std::asin(std::clamp(-p / w, -1.0, 1.0));
    x[iph] = std::atan2(q / w, r / w);
    return x;
}

HomotopyResult gravityHomotopy(std::shared_ptr<const DynamicalSystem> system,
                               const Vector& start_state, const Vector& parameters,
                               const continuation::ContinuationOptions& options, double g_target,
                               const std::string& g_name) {
    if (!system) throw InputError("gravity homotopy: no system");
    if (!(g_target > 0.0) || !std::isfinite(g_target))
        throw InputError("gravity homotopy: target g must be positive and finite");
    const Eigen::Index ig = system->requireParameterIndex(g_name);
    if (parameters.size() != system->parameterCount())
        throw InputError("gravity homotopy: parameter vector has the wrong size");
    Vector p0 = parameters;
    p0[ig] = 0.0;
    // A small margin below 0 so a start whose tangent first points to negative g is not
    // stopped at once; the run is Forward (g increasing).
    auto problem = continuation::makeProblem(system, g_name, p0, start_state, -0.05 * g_target,
                                             g_target);
    HomotopyResult result;
    result.branch = continuation::continueBranch(problem, options, continuation::Direction::Forward);
    const auto& pts = result.branch.points;
    if (pts.empty()) return result;
    const auto& last = pts.back();
    const bool at_target = std::abs(last.parameter - g_target) <= 1e-9 * g_target;
    if (!at_target || result.branch.stop_forward != StopReason::BoundReached) return result;
    result.parameters = parameters;
    result.parameters[ig] = g_target;
    EquilibriumSolver solver(*system, displayScale(*system));
    const NewtonResult polished = solver.solve(last.state, result.parameters);
    result.reached = polished.converged;
    result.state = polished.converged ? polished.state : last.state;
    return result;
}

}  // namespace spinscape::core::analysis
