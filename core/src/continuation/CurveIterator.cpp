// Two-parameter continuation of fold and Hopf points with codimension-two events:
// fold curve: CP (fold coefficient a changes sign), BT (<w, v> -> 0), ZH (a complex pair
// crosses the imaginary axis); Hopf curve: BT (kappa = omega^2 -> 0), GH (l1 changes sign),
// ZH (det F / kappa changes sign: a real eigenvalue crosses 0 while the pair is +-i omega).

#include "spinscape/core/continuation/CurveIterator.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "IteratorSupport.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/continuation/AugmentedSystems.h"
#include "spinscape/core/continuation/ContinuationProblem.h"
#include "spinscape/core/continuation/EventLocator.h"
#include "spinscape/core/continuation/NormalForms.h"

namespace spinscape::core::continuation {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct CurveTests {
    bool valid = false;
    double cp = kNaN, bt = kNaN, gh = kNaN, zh = kNaN;
    int unstable_complex = 0;
    int unstable_real = 0;
};
bool signChange(double a, double b) { return std::isfinite(a) && std::isfinite(b) && a * b < 0.0; }
/// ZH on a fold curve: a complex pair crosses the axis; a real collision UU -> L does not count.
bool pairMayHaveCrossed(const CurveTests& a, const CurveTests& b) {
    return detail::pairMayHaveCrossed(a.unstable_real, a.unstable_complex, b.unstable_real,
                                      b.unstable_complex);
}
}  // namespace

struct CurveIterator::Impl {
    CurveProblem problem;
    ContinuationOptions options;
    Direction direction = Direction::Forward;
    Eigen::Index n = 0, ip1 = 0, ip2 = 0;
    std::unique_ptr<FoldEquations> fold;
    std::unique_ptr<HopfEquations> hopf;
    CurveEquations* equations = nullptr;
    std::unique_ptr<ArcStepper> stepper;
    Vector weights, lo, hi, p_work;
    EigenvalueSolver eigen;
    Matrix F;
    Curve curve;
    CurveTests tests;
    double arclength = 0.0;
    bool started = false, finished = false;
    StopReason reason = StopReason::None;
    const std::atomic<bool>* external_cancel = nullptr;
    std::atomic<bool> cancel_requested{false};

    Impl(CurveProblem p, ContinuationOptions o) : problem(std::move(p)), options(std::move(o)) {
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

    bool cancelled() const {
        return cancel_requested.load() || (external_cancel != nullptr && external_cancel->load());
    }
    const std::atomic<bool>* cancelFlag() const {
        return external_cancel != nullptr ? external_cancel : &cancel_requested;
    }
    const Vector& paramsOf(const Vector& u) {
        p_work[problem.free_parameters[0]] = u[ip1];
        p_work[problem.free_parameters[1]] = u[ip2];
        return p_work;
    }
    StepOutcome finish(StopReason why, const std::string& detail = {}) {
        finished = true;
        reason = why;
        curve.stop_forward = why;
        if (!detail.empty()) curve.stop_detail = detail;
        StepOutcome out;
        out.stop = why;
        return out;
    }

    /// Point data and test values at u; the corrector must be evaluated at u.
    CurvePoint describePoint(const Vector& u, CurveTests& t) {
        CurvePoint cp;
        cp.state = u.head(n);
        cp.parameters = {u[ip1], u[ip2]};
        F = stepper->corrector().jacobian().topLeftCorner(n, n);
        eigen.compute(F, false);
        cp.eigenvalues = eigen.eigenvalues();
        cp.stability = classifyStability(cp.eigenvalues);
        t.valid = true;
        t.unstable_complex = cp.stability.n_unstable_complex;
        t.unstable_real = cp.stability.n_unstable_real;
        if (fold) {
            cp.fold_coefficient = fold->foldCoefficient();
            t.cp = fold->cpTest();
            t.bt = fold->btTest();
        } else {
            cp.kappa = u[2 * n];
            t.bt = cp.kappa;
            if (cp.kappa > 0.0) {
                cp.frequency = std::sqrt(cp.kappa);
                const double det = F.determinant();
                t.zh = det / cp.kappa;
                if (options.detect_hopf) {
                    const HopfNormalForm nf = hopfNormalForm(*problem.system, cp.state, paramsOf(u));
                    cp.lyapunov = nf.lyapunov;
                    t.gh = nf.lyapunov;
                }
            }
        }
        return cp;
    }

    std::size_t record(CurvePoint point, int iterations) {
        point.arclength = arclength;
        point.newton_iterations = iterations;
        curve.points.push_back(std::move(point));
        return curve.points.size() - 1;
    }

    StepOutcome start() {
        started = true;
        Vector u;
        if (fold) {
            fold->initialize(problem.start_state, problem.parameters);
            u.resize(n + 2);
            u << problem.start_state, problem.parameters[problem.free_parameters[0]],
                problem.parameters[problem.free_parameters[1]];
        } else {
            u = hopf->initialize(problem.start_state, problem.parameters);
            if (u.size() == 0) return finish(StopReason::NotConverging, "no complex pair at start");
        }
        if (!stepper->pointWithFixedUnknown(ip2, u[ip2], u)) {
            return finish(StopReason::NotConverging, "start did not converge onto the curve");
        }
        Eigen::JacobiSVD<Matrix> svd(stepper->corrector().jacobian(), Eigen::ComputeFullV);
        Vector guess = svd.matrixV().col(u.size() - 1);
        Eigen::Index lead = ip1;
        if (std::abs(guess[ip1]) < 1e-8) lead = ip2;
        if (guess[lead] * static_cast<double>(static_cast<int>(direction)) < 0.0) guess = -guess;
        Vector t(u.size());
        double det = 0.0;
        if (!stepper->corrector().tangent(guess, t, det)) return finish(StopReason::Singular);
        equations->accept(u);
        stepper->corrector().evaluateAt(u);
        CurvePoint point = describePoint(u, tests);
        stepper->reset(u, t, options.ds);
        StepOutcome out;
        out.has_point = true;
        out.point_index = record(std::move(point), 0);
        return out;
    }

    void addEvent(SpecialPointType type, double psi_a, double psi_b, const Vector& u_next,
                  double sigma_end, const std::function<double(const Vector&)>& test) {
        const Vector u_prev = stepper->u();
        LocatedZero z;
        if (options.detection == DetectionLevel::Locate) {
            z = locateOnArc(*stepper, sigma_end, psi_a, psi_b, test, ip1, options.locate_tolerance,
                            options.locate_max_iterations, cancelFlag());
        } else {
            z.u = std::abs(psi_a) <= std::abs(psi_b) ? u_prev : u_next;
            z.test_value = std::abs(psi_a) <= std::abs(psi_b) ? psi_a : psi_b;
        }
        stepper->corrector().evaluateAt(z.u);
        CurveTests scratch;
        const CurvePoint cp = describePoint(z.u, scratch);
        SpecialPoint sp;
        sp.type = type;
        sp.state = cp.state;
        sp.parameters = paramsOf(z.u);
        sp.eigenvalues = cp.eigenvalues;
        sp.stability = cp.stability;
        sp.bracket = {u_prev[ip1], u_next[ip1]};
        sp.bracket_indices = {curve.points.size() - 1, curve.points.size()};
        sp.bracket_arclength = {arclength, arclength + sigma_end};
        sp.arclength = arclength + std::clamp(z.sigma, 0.0, sigma_end);
        sp.converged = options.detection == DetectionLevel::Locate && z.converged;
        sp.test_value = z.test_value;
        sp.second_parameter = problem.free_parameters[1];
        sp.frequency = cp.frequency;
        sp.lyapunov = cp.lyapunov;
        sp.fold_coefficient = cp.fold_coefficient;
        curve.special_points.push_back(std::move(sp));
    }

    void detectEvents(const CurveTests& next, const Vector& u_next, double sigma_end) {
        if (!tests.valid) return;
        const bool use = options.detection == DetectionLevel::Detect ||
                         options.detection == DetectionLevel::Locate;
        if (!use) return;
        auto withTests = [&](auto pick) {
            return [this, pick](const Vector& u) {
                CurveTests t;
                describePoint(u, t);
                return pick(t);
            };
        };
        if (fold) {
            if (options.detect_fold && signChange(tests.cp, next.cp)) {
                addEvent(SpecialPointType::CP, tests.cp, next.cp, u_next, sigma_end,
                         withTests([](const CurveTests& t) { return t.cp; }));
            }
            if (options.detect_hopf && signChange(tests.bt, next.bt)) {
                addEvent(SpecialPointType::BT, tests.bt, next.bt, u_next, sigma_end,
                         withTests([](const CurveTests& t) { return t.bt; }));
            }
            if (options.detect_hopf && pairMayHaveCrossed(tests, next)) {
                const int before = tests.unstable_complex;
                auto zh = [this, before](const Vector&) {
                    F = stepper->corrector().jacobian().topLeftCorner(n, n);
                    return hopfCrossingTest(eigen, F, before);
                };
                stepper->corrector().evaluateAt(stepper->u());
                const double a = zh(stepper->u());
                stepper->corrector().evaluateAt(u_next);
                const double b = zh(u_next);
                if (signChange(a, b)) addEvent(SpecialPointType::ZH, a, b, u_next, sigma_end, zh);
            }
        } else {
            if (signChange(tests.bt, next.bt)) {
                addEvent(SpecialPointType::BT, tests.bt, next.bt, u_next, sigma_end,
                         [this](const Vector& u) { return u[2 * n]; });
            }
            if (options.detect_hopf && signChange(tests.gh, next.gh)) {
                addEvent(SpecialPointType::GH, tests.gh, next.gh, u_next, sigma_end,
                         withTests([](const CurveTests& t) { return t.gh; }));
            }
            if (options.detect_fold && signChange(tests.zh, next.zh)) {
                addEvent(SpecialPointType::ZH, tests.zh, next.zh, u_next, sigma_end,
                         withTests([](const CurveTests& t) { return t.zh; }));
            }
        }
    }

    StepOutcome advance() {
        const ArcStatus status = stepper->advance(cancelFlag());
        if (status == ArcStatus::Cancelled) return finish(StopReason::Cancelled);
        if (status == ArcStatus::Underflow) return finish(StopReason::StepUnderflow);
        if (status == ArcStatus::Singular) return finish(StopReason::Singular);
        const Vector u_next = stepper->nextU();
        const Vector x = u_next.head(n);
        const EvaluationFlags flags = problem.system->flags(x, paramsOf(u_next));
        if (flags.outside_table) return finish(StopReason::OutsideValidRegion, flags.detail);
        StopReason bound = StopReason::None;
        for (int i = 0; i < 2; ++i) {
            const double v = u_next[ip1 + i];
            if (v < problem.parameter_min[static_cast<size_t>(i)] ||
                v > problem.parameter_max[static_cast<size_t>(i)]) {
                bound = StopReason::BoundReached;
            }
        }
        for (Eigen::Index i = 0; i < n; ++i) {
            if (x[i] < lo[i] || x[i] > hi[i]) bound = StopReason::StateBoundReached;
        }
        // Curves stop at the last point inside the bounds (not located on the bound).
        if (bound != StopReason::None) return finish(bound);
        CurveTests next;
        CurvePoint point = describePoint(u_next, next);
        const double sigma_end = stepper->corrector().dot(u_next - stepper->u(), stepper->t());
        const std::size_t before = curve.special_points.size();
        detectEvents(next, u_next, sigma_end);
        arclength += sigma_end;
        const int iterations = stepper->lastIterations();
        stepper->commit();
        tests = next;
        StepOutcome out;
        out.has_point = true;
        out.point_index = record(std::move(point), iterations);
        out.new_special_points = curve.special_points.size() - before;
        if (static_cast<int>(curve.points.size()) >= options.max_steps) {
            finish(StopReason::MaxSteps);
            out.stop = reason;
        }
        return out;
    }
};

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
