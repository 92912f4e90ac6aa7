// Two-parameter continuation of fold and Hopf points: the step loop (predict, correct, test,
// record), with the end on a parameter or state bound located on the bound (EP) as on
// branches. Events: CurveEvents.cpp.

#include "spinscape/core/continuation/CurveIterator.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "CurveIteratorImpl.h"
#include "IteratorSupport.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/continuation/ContinuationProblem.h"

namespace spinscape::core::continuation {

CurveIterator::Impl::Impl(CurveProblem p, ContinuationOptions o)
    : problem(std::move(p)), options(std::move(o)) {
    problem.validate();
    options.validate();
    const DynamicalSystem& sys = *problem.system;
    n = sys.stateCount();
    std::vector<Eigen::Index> free{problem.free_parameters[0], problem.free_parameters[1]};
    const Scaling scaling = resolveScaling(sys, options);
    const bool is_fold = problem.type == CurveType::Fold;
    const Eigen::Index m = is_fold ? n + 2 : 2 * n + 3;
    ip1 = m - 2;
    ip2 = m - 1;
    weights = Vector::Ones(m);
    weights.head(n) = scaling.state.array().square().inverse().matrix();
    weights[ip1] = 1.0 / std::pow(scaling.parameter[free[0]], 2);
    weights[ip2] = 1.0 / std::pow(scaling.parameter[free[1]], 2);
    if (is_fold) {
        fold = std::make_unique<FoldEquations>(sys, free, problem.parameters);
        equations = fold.get();
    } else {
        hopf = std::make_unique<HopfEquations>(sys, free, problem.parameters);
        equations = hopf.get();
    }
    stepper = std::make_unique<ArcStepper>(*equations, weights, options);
    lo = problem.state_min.size() ? problem.state_min : Vector::Constant(n, -INFINITY);
    hi = problem.state_max.size() ? problem.state_max : Vector::Constant(n, INFINITY);
    for (Eigen::Index i = 0; problem.state_min.size() == 0 && i < n; ++i) lo[i] = sys.states()[i].lower;
    for (Eigen::Index i = 0; problem.state_max.size() == 0 && i < n; ++i) hi[i] = sys.states()[i].upper;
    eigen = EigenvalueSolver(n);
    F = Matrix::Zero(n, n);
    p_work = problem.parameters;
    curve.system_name = sys.name();
    curve.type = problem.type;
    curve.free_parameters = problem.free_parameters;
    curve.parameters = problem.parameters;
    curve.state_scale = scaling.state;
    curve.parameter_scale = {scaling.parameter[free[0]], scaling.parameter[free[1]]};
    curve.options = options;
}

const Vector& CurveIterator::Impl::paramsOf(const Vector& u) {
    p_work[problem.free_parameters[0]] = u[ip1];
    p_work[problem.free_parameters[1]] = u[ip2];
    return p_work;
}

StepOutcome CurveIterator::Impl::finish(StopReason why, const std::string& detail) {
    finished = true;
    reason = why;
    curve.stop_forward = why;
    if (!detail.empty()) curve.stop_detail = detail;
    StepOutcome out;
    out.stop = why;
    return out;
}

std::size_t CurveIterator::Impl::record(CurvePoint point, int iterations) {
    point.arclength = arclength;
    point.newton_iterations = iterations;
    ++computed_points;
    curve.points.push_back(std::move(point));
    return curve.points.size() - 1;
}

bool CurveIterator::Impl::locateBound(Vector& u_next, StopReason& why, std::string& note, bool& ok) {
    const Vector& u_prev = stepper->u();
    detail::FirstBoundCrossed crossed(u_prev, u_next);
    for (std::size_t i = 0; i < 2; ++i) {
        crossed.check(ip1 + static_cast<Eigen::Index>(i), problem.parameter_min[i], problem.parameter_max[i]);
    }
    crossed.checkAll(lo, hi);
    const Eigen::Index which = crossed.which;
    if (which < 0) return false;
    const bool parameter = which >= ip1;
    why = parameter ? StopReason::BoundReached : StopReason::StateBoundReached;
    const Variable& v = parameter ? problem.system->parameters()[static_cast<std::size_t>(
                                        problem.free_parameters[static_cast<std::size_t>(which - ip1)])]
                                  : problem.system->states()[static_cast<std::size_t>(which)];
    Vector end;
    const detail::BoundEnd at = detail::locateEndAtBound(*stepper, crossed, end);
    ok = at.located;
    note = detail::boundNote(v, at, crossed.bound);
    if (ok) u_next = end;
    return true;
}

StepOutcome CurveIterator::Impl::advance() {
    const ArcStatus status = stepper->advance(cancelFlag());
    if (status == ArcStatus::Cancelled) return finish(StopReason::Cancelled);
    if (status == ArcStatus::Underflow) return finish(StopReason::StepUnderflow);
    if (status == ArcStatus::Singular) return finish(StopReason::Singular);
    Vector u_next = stepper->nextU();
    const EvaluationFlags flags = problem.system->flags(u_next.head(n), paramsOf(u_next));
    if (flags.outside_table) return finish(StopReason::OutsideValidRegion, flags.detail);
    StopReason bound_reason = StopReason::None;
    std::string bound_note;
    bool bound_ok = true;
    const bool at_bound = locateBound(u_next, bound_reason, bound_note, bound_ok);
    if (at_bound && bound_ok && u_next == stepper->u()) {
        // Already on the bound (a start there, heading out): the last point is the end point.
        return finish(bound_reason, bound_note);
    }
    if (at_bound && !bound_ok) {
        return finish(bound_reason, "bound crossed but the end point did not converge");
    }
    if (at_bound) stepper->corrector().evaluateAt(u_next);
    CurveTests next;
    CurvePoint point = describePoint(u_next, next);
    const double sigma_end = stepper->corrector().dot(u_next - stepper->u(), stepper->t());
    const std::size_t before = curve.special_points.size();
    detectEvents(next, u_next, sigma_end);
    arclength += sigma_end;
    const int iterations = stepper->lastIterations();
    stepper->commit();
    tests = next;
    SpecialPoint ep;
    if (at_bound) ep = specialAt(SpecialPointType::EP, u_next, point);
    StepOutcome out;
    out.has_point = true;
    out.point_index = record(std::move(point), iterations);
    if (at_bound) {
        ep.bracket = {u_next[ip1], u_next[ip1]};
        ep.bracket_indices = {out.point_index, out.point_index};
        ep.point_index = out.point_index;
        ep.bracket_arclength = {arclength, arclength};
        ep.arclength = arclength;
        ep.converged = true;
        ep.note = bound_note;
        curve.special_points.push_back(std::move(ep));
        finish(bound_reason);
        out.stop = reason;
    } else if (computed_points >= options.max_steps) {
        finish(StopReason::MaxSteps);
        out.stop = reason;
    }
    out.new_special_points = curve.special_points.size() - before;
    return out;
}

StepOutcome CurveIterator::Impl::start() {
    started = true;
    Vector u;
    if (fold) {
        fold->initialize(problem.start_state, problem.parameters);
        u.resize(n + 2);
        u << problem.start_state, problem.parameters[problem.free_parameters[0]],
            problem.parameters[problem.free_parameters[1]];
    } else {
        // A double zero eigenvalue (a fold curve's BT) starts on kappa = 0 itself, held
        // there by the correction, so the BT is the curve's first point (HopfBogdanovTakensStart.cpp).
        u = hopf->initializeAtBogdanovTakens(problem.start_state, problem.parameters);
        at_bogdanov_takens = u.size() > 0;
        if (!at_bogdanov_takens) u = hopf->initialize(problem.start_state, problem.parameters);
        if (u.size() == 0) {
            return finish(StopReason::NotConverging,
                          "no complex pair and no double zero eigenvalue (BT) at start");
        }
    }
    const Eigen::Index held = at_bogdanov_takens ? 2 * n : ip2;
    if (!stepper->pointWithFixedUnknown(held, u[held], u)) {
        return finish(StopReason::NotConverging, at_bogdanov_takens
                                                     ? "start did not converge onto the Hopf curve at the BT"
                                                     : "start did not converge onto the curve");
    }
    Eigen::JacobiSVD<Matrix> svd(stepper->corrector().jacobian(), Eigen::ComputeFullV);
    Vector guess = svd.matrixV().col(u.size() - 1);
    Eigen::Index lead = ip1;
    if (std::abs(guess[ip1]) < 1e-8) lead = ip2;
    // From a BT, Forward is the Hopf side (kappa = omega^2 grows), Backward the neutral saddles.
    if (at_bogdanov_takens) lead = 2 * n;
    if (guess[lead] * static_cast<double>(static_cast<int>(direction)) < 0.0) guess = -guess;
    Vector t(u.size());
    double det = 0.0;
    if (!stepper->corrector().tangent(guess, t, det)) return finish(StopReason::Singular);
    equations->accept(u);
    stepper->corrector().evaluateAt(u);
    CurvePoint point = describePoint(u, tests);
    tests.at_start = true;
    stepper->reset(u, t, options.ds);
    StepOutcome out;
    out.has_point = true;
    out.point_index = record(std::move(point), 0);
    return out;
}


CurveIterator::CurveIterator(CurveProblem problem, ContinuationOptions options, Direction direction)
    : impl_(std::make_unique<Impl>(std::move(problem), std::move(options))) {
    impl_->direction = direction;
}
CurveIterator::~CurveIterator() = default;
CurveIterator::CurveIterator(CurveIterator&&) noexcept = default;
CurveIterator& CurveIterator::operator=(CurveIterator&&) noexcept = default;

StepOutcome CurveIterator::step() { return detail::stepIterator(*impl_); }
StopReason CurveIterator::run() {
    while (!finished()) step();
    return stopReason();
}
bool CurveIterator::finished() const { return impl_->finished; }
StopReason CurveIterator::stopReason() const { return impl_->reason; }
const Curve& CurveIterator::curve() const { return impl_->curve; }
Curve CurveIterator::takeCurve() { return std::move(impl_->curve); }
void CurveIterator::setCancelFlag(const std::atomic<bool>* flag) { impl_->external_cancel = flag; }
void CurveIterator::requestCancel() { impl_->cancel_requested.store(true); }

}  // namespace spinscape::core::continuation
