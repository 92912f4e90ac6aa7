#include "spinscape/core/continuation/ContinuationProblem.h"

#include <cmath>
#include <sstream>

#include "spinscape/core/Error.h"

namespace spinscape::core::continuation {

namespace {
void require(bool condition, const std::string& what) {
    if (!condition) throw InputError("continuation problem: " + what);
}
std::string num(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}
}  // namespace

Vector ContinuationProblem::resolvedStateMin() const {
    if (state_min.size() > 0) return state_min;
    Vector lo(system->stateCount());
    for (Eigen::Index i = 0; i < lo.size(); ++i) lo[i] = system->states()[i].lower;
    return lo;
}
Vector ContinuationProblem::resolvedStateMax() const {
    if (state_max.size() > 0) return state_max;
    Vector hi(system->stateCount());
    for (Eigen::Index i = 0; i < hi.size(); ++i) hi[i] = system->states()[i].upper;
    return hi;
}

void ContinuationProblem::validate() const {
    require(system != nullptr, "no dynamical system");
    const Eigen::Index n = system->stateCount();
    const Eigen::Index np = system->parameterCount();
    require(np >= 1, system->name() + " has no parameters to continue in");
    require(free_parameter >= 0 && free_parameter < np,
            "free parameter index " + std::to_string(free_parameter) + " outside [0, " +
                std::to_string(np) + ")");
    require(parameters.size() == np, "expected " + std::to_string(np) + " parameters, got " +
                                         std::to_string(parameters.size()));
    require(start_state.size() == n, "expected " + std::to_string(n) + " start states, got " +
                                         std::to_string(start_state.size()));
    require(parameters.allFinite(), "parameters contain NaN or infinity");
    require(start_state.allFinite(), "start state contains NaN or infinity");
    require(!std::isnan(parameter_min) && !std::isnan(parameter_max) &&
                parameter_min < parameter_max,
            "parameter range [" + num(parameter_min) + ", " + num(parameter_max) + "] is empty");
    const double lambda = parameters[free_parameter];
    const std::string& name = system->parameters()[free_parameter].name;
    require(lambda >= parameter_min && lambda <= parameter_max,
            "start value of " + name + " (" + num(lambda) + ") outside [" + num(parameter_min) +
                ", " + num(parameter_max) + "]");
    require(state_min.size() == 0 || state_min.size() == n, "state_min needs one entry per state");
    require(state_max.size() == 0 || state_max.size() == n, "state_max needs one entry per state");
    const Vector lo = resolvedStateMin();
    const Vector hi = resolvedStateMax();
    for (Eigen::Index i = 0; i < n; ++i) {
        const std::string& s = system->states()[i].name;
        require(!std::isnan(lo[i]) && !std::isnan(hi[i]) && lo[i] < hi[i],
                "state range of " + s + " is empty");
        require(start_state[i] >= lo[i] && start_state[i] <= hi[i],
                "start value of " + s + " (" + num(start_state[i]) + ") outside its range");
    }
}

ContinuationProblem makeProblem(std::shared_ptr<const DynamicalSystem> system,
                                std::string_view free_parameter, const Vector& parameters,
                                const Vector& start_state, double parameter_min,
                                double parameter_max) {
    if (!system) throw InputError("continuation problem: no dynamical system");
    ContinuationProblem problem;
    problem.free_parameter = system->requireParameterIndex(free_parameter);
    problem.system = std::move(system);
    problem.parameters = parameters;
    problem.start_state = start_state;
    problem.parameter_min = parameter_min;
    problem.parameter_max = parameter_max;
    return problem;
}

Scaling resolveScaling(const DynamicalSystem& system, const ContinuationOptions& options) {
    Scaling s{Vector::Ones(system.stateCount()), Vector::Ones(system.parameterCount())};
    if (options.scaling == ScalingMode::Display) {
        // Scaled value = display value: arclength is then measured in degrees, ft/s, ...
        for (Eigen::Index i = 0; i < s.state.size(); ++i) {
            s.state[i] = 1.0 / system.states()[i].display_per_internal;
        }
        for (Eigen::Index i = 0; i < s.parameter.size(); ++i) {
            s.parameter[i] = 1.0 / system.parameters()[i].display_per_internal;
        }
    } else if (options.scaling == ScalingMode::Custom) {
        if (static_cast<Eigen::Index>(options.state_scale.size()) != s.state.size() ||
            static_cast<Eigen::Index>(options.parameter_scale.size()) != s.parameter.size()) {
            throw InputError("continuation options: custom scaling needs " +
                             std::to_string(s.state.size()) + " state scales and " +
                             std::to_string(s.parameter.size()) + " parameter scales");
        }
        for (Eigen::Index i = 0; i < s.state.size(); ++i) s.state[i] = options.state_scale[i];
        for (Eigen::Index i = 0; i < s.parameter.size(); ++i) {
            s.parameter[i] = options.parameter_scale[i];
        }
    }
    for (Eigen::Index i = 0; i < s.state.size(); ++i) {
        if (!(s.state[i] > 0.0) || !std::isfinite(s.state[i])) {
            throw InputError("continuation options: scale of state " + system.states()[i].name +
                             " is not positive");
        }
    }
    for (Eigen::Index i = 0; i < s.parameter.size(); ++i) {
        if (!(s.parameter[i] > 0.0) || !std::isfinite(s.parameter[i])) {
            throw InputError("continuation options: scale of parameter " +
                             system.parameters()[i].name + " is not positive");
        }
    }
    return s;
}

}  // namespace spinscape::core::continuation
