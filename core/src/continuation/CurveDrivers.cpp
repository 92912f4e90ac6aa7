#include <algorithm>
#include <cmath>

#include "JoinDirections.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/continuation/CurveIterator.h"

namespace spinscape::core::continuation {

void CurveProblem::validate() const {
    auto fail = [](const std::string& what) { throw InputError("curve problem: " + what); };
    if (!system) fail("no dynamical system");
    const Eigen::Index n = system->stateCount(), np = system->parameterCount();
    for (Eigen::Index k : free_parameters) {
        if (k < 0 || k >= np) fail("free parameter index " + std::to_string(k) + " out of range");
    }
    if (free_parameters[0] == free_parameters[1]) fail("the two free parameters are the same");
    if (parameters.size() != np) fail("expected " + std::to_string(np) + " parameters");
    if (start_state.size() != n) fail("expected " + std::to_string(n) + " start states");
    if (!parameters.allFinite() || !start_state.allFinite()) fail("start contains NaN");
    for (size_t i = 0; i < 2; ++i) {
        const double v = parameters[free_parameters[i]];
        if (!(parameter_min[i] < parameter_max[i])) fail("empty parameter range");
        if (v < parameter_min[i] || v > parameter_max[i]) {
            fail("start value of " + system->parameters()[free_parameters[i]].name +
                 " outside its range");
        }
    }
    if ((state_min.size() != 0 && state_min.size() != n) ||
        (state_max.size() != 0 && state_max.size() != n)) {
        fail("state bounds need one entry per state");
    }
}

CurveProblem curveProblemFrom(const Branch& branch, std::shared_ptr<const DynamicalSystem> system,
                              const SpecialPoint& point, Eigen::Index second_parameter) {
    if (point.type != SpecialPointType::LP && point.type != SpecialPointType::HB) {
        throw InputError("curve problem: a " + std::string(label(point.type)) +
                         " point cannot start a fold or Hopf curve (need LP or HB)");
    }
    if (second_parameter == branch.free_parameter) {
        throw InputError("curve problem: the second parameter must differ from the branch's");
    }
    CurveProblem problem;
    problem.system = std::move(system);
    problem.type = point.type == SpecialPointType::LP ? CurveType::Fold : CurveType::Hopf;
    problem.free_parameters = {branch.free_parameter, second_parameter};
    problem.parameters = point.parameters;
    problem.start_state = point.state;
    problem.parameter_min[0] = branch.parameter_min;
    problem.parameter_max[0] = branch.parameter_max;
    if (problem.system && second_parameter >= 0 &&
        second_parameter < problem.system->parameterCount()) {
        const Variable& v = problem.system->parameters()[second_parameter];
        problem.parameter_min[1] = v.lower;
        problem.parameter_max[1] = v.upper;
    }
    problem.state_min = branch.state_min;
    problem.state_max = branch.state_max;
    return problem;
}

Curve continueCurve(const CurveProblem& problem, const ContinuationOptions& options,
                    Direction direction, const CurveProgressCallback& progress) {
    CurveIterator it(problem, options, direction);
    while (!it.finished()) {
        const StepOutcome out = it.step();
        if (out.has_point && progress && !progress(it.curve(), out.point_index)) it.requestCancel();
    }
    return it.takeCurve();
}

Curve continueCurveBothDirections(const CurveProblem& problem, const ContinuationOptions& options,
                                  const CurveProgressCallback& progress) {
    Curve backward = continueCurve(problem, options, Direction::Backward, progress);
    Curve forward = continueCurve(problem, options, Direction::Forward, progress);
    return detail::joinDirections(backward, forward);
}

}  // namespace spinscape::core::continuation
