// Event detection and location along a branch: LP (tangent's parameter component changes
// sign), BP (det of the bordered Jacobian changes sign while the LP test does not), HB (a
// complex pair crosses the imaginary axis: the count of unstable pairs changes together with
// the total count of eigenvalues with Re > 0, so a collision UU -> L does not qualify; neutral
// saddles leave the pair count unchanged; the located point must have a pair +-i omega). Located on the arc, then polished by Newton on the
// minimally augmented fold system or the standard Hopf system.

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "BranchIteratorImpl.h"
#include "IteratorSupport.h"
#include "spinscape/core/continuation/EventLocator.h"
#include "spinscape/core/continuation/NormalForms.h"

namespace spinscape::core::continuation {
namespace {
/// Located HB points whose nearest complex pair has |Re|/|lambda| above this are dropped
/// (not on the axis); above kHopfConvergedOffset they are kept but marked unconverged.
constexpr double kHopfRejectOffset = 1e-3;
constexpr double kHopfConvergedOffset = 1e-6;

bool hopfCandidate(const PointTests& a, const PointTests& b) {
    return detail::pairMayHaveCrossed(a.unstable_real, a.unstable_complex, b.unstable_real,
                                      b.unstable_complex);
}
}  // namespace

SpecialPoint ContinuationIterator::Impl::describe(SpecialPointType type, const Vector& u) {
    SpecialPoint sp;
    sp.type = type;
    sp.state = u.head(n);
    sp.parameters = problem.parameters;
    sp.parameters[k] = u[n];
    ArcCorrector& corrector = stepper->corrector();
    if (corrector.evaluateAt(u)) {
        F = corrector.jacobian().leftCols(n);
        eigen.compute(F, false);
        sp.eigenvalues = eigen.eigenvalues();
        sp.stability = classifyStability(sp.eigenvalues);
        Vector t(n + 1);
        double det = 0.0;
        if (corrector.tangent(stepper->t(), t, det)) sp.tangent = t;
    }
    return sp;
}

std::size_t ContinuationIterator::Impl::detectEvents(const PointTests& next, const Vector& u_next,
                                                     double sigma_end) {
    const DynamicalSystem& sys = *problem.system;
    ArcCorrector& corrector = stepper->corrector();
    const Vector u_prev = stepper->u();
    const Vector t_prev = stepper->t();
    const bool locate = options.detection == DetectionLevel::Locate;
    std::vector<SpecialPoint> found;
    Vector scratch(n + 1);

    auto finishPoint = [&](SpecialPointType type, const LocatedZero& z, Vector u) {
        const double sigma = corrector.dot(u - u_prev, t_prev);
        SpecialPoint sp = describe(type, u);
        sp.bracket = {u_prev[n], u_next[n]};
        sp.bracket_indices = {branch.points.size() - 1, branch.points.size()};
        sp.bracket_arclength = {arclength, arclength + sigma_end};
        sp.arclength = arclength + std::clamp(sigma, 0.0, sigma_end);
        sp.converged = locate && z.converged;
        sp.test_value = z.test_value;
        if (!locate) sp.note = "detected only";
        return sp;
    };
    auto run = [&](double psi_a, double psi_b, const ArcTestFunction& psi) {
        if (!locate) {
            LocatedZero z;
            z.u = std::abs(psi_a) <= std::abs(psi_b) ? u_prev : u_next;
            z.test_value = std::abs(psi_a) <= std::abs(psi_b) ? psi_a : psi_b;
            return z;
        }
        return locateOnArc(*stepper, sigma_end, psi_a, psi_b, psi, n, options.locate_tolerance,
                           options.locate_max_iterations, cancelFlag());
    };
    auto inBracket = [&](const Vector& u) {
        const double sigma = corrector.dot(u - u_prev, t_prev);
        return sigma >= -1e-12 * (1.0 + sigma_end) && sigma <= sigma_end * (1.0 + 1e-12);
    };

    const bool fold_changed = options.detect_fold && tests.fold * next.fold < 0.0;
    if (fold_changed) {
        auto psi = [&](const Vector&) {
            double det = 0.0;
            return corrector.tangent(t_prev, scratch, det) ? scratch[n]
                                                           : std::numeric_limits<double>::quiet_NaN();
        };
        LocatedZero z = run(tests.fold, next.fold, psi);
        Vector u = z.u;
        double a = std::numeric_limits<double>::quiet_NaN();
        if (locate) {
            // Polish on the minimally augmented fold system f = 0, g = 0 (square in (x, lambda)).
            FoldEquations fold(sys, {k}, problem.parameters);
            fold.initialize(u.head(n), equations->parametersFor(u));
            ArcCorrector polish(fold, weights, options.newton_tolerance * 1e-2,
                                options.newton_max_iterations);
            Vector candidate = u;
            if (polish.solveSquare(candidate).converged && inBracket(candidate)) {
                u = candidate;
                a = fold.foldCoefficient();
                z.converged = true;
            }
        }
        SpecialPoint sp = finishPoint(SpecialPointType::LP, z, u);
        sp.fold_coefficient = std::isfinite(a) ? a : foldNormalForm(sys, sp.state, sp.parameters).a;
        found.push_back(std::move(sp));
    }
    if (options.detect_branch_point && !fold_changed && tests.branch * next.branch < 0.0) {
        auto psi = [&](const Vector&) {
            double det = 0.0;
            return corrector.tangent(t_prev, scratch, det) ? det
                                                           : std::numeric_limits<double>::quiet_NaN();
        };
        LocatedZero z = run(tests.branch, next.branch, psi);
        SpecialPoint sp = finishPoint(SpecialPointType::BP, z, z.u);
        // Second null direction of [F, f_lambda], orthogonal (scaled) to the tangent.
        corrector.evaluateAt(z.u);
        Eigen::JacobiSVD<Matrix> svd(corrector.jacobian(), Eigen::ComputeFullV);
        const Vector phi1 = svd.matrixV().col(n), phi2 = svd.matrixV().col(n - 1);
        Vector t = sp.tangent.size() == n + 1 ? sp.tangent : t_prev;
        Vector d = phi2 * corrector.dot(t, phi1) - phi1 * corrector.dot(t, phi2);
        if (corrector.norm(d) > 0.0) sp.branch_direction = d / corrector.norm(d);
        found.push_back(std::move(sp));
    }
    if (options.detect_hopf && hopfCandidate(tests, next)) {
        const int before = tests.unstable_complex;
        auto psi = [&](const Vector&) {
            F = corrector.jacobian().leftCols(n);
            return hopfCrossingTest(eigen, F, before);
        };
        corrector.evaluateAt(u_prev);
        F = corrector.jacobian().leftCols(n);
        const double psi_a = hopfCrossingTest(eigen, F, before);
        corrector.evaluateAt(u_next);
        F = corrector.jacobian().leftCols(n);
        const double psi_b = hopfCrossingTest(eigen, F, before);
        bool keep_hopf = true;
        if (std::isfinite(psi_a) && std::isfinite(psi_b) && psi_a * psi_b < 0.0) {
            LocatedZero z = run(psi_a, psi_b, psi);
            Vector u = z.u;
            if (locate) {
                HopfEquations hopf(sys, {k}, problem.parameters);
                Vector uh = hopf.initialize(u.head(n), equations->parametersFor(u));
                if (uh.size() > 0) {
                    Vector wh = Vector::Ones(uh.size());
                    ArcCorrector polish(hopf, wh, options.newton_tolerance * 1e-2,
                                        options.newton_max_iterations);
                    Vector candidate(n + 1);
                    if (polish.solveSquare(uh).converged && uh[2 * n] > 0.0) {
                        candidate << uh.head(n), uh[2 * n + 1];
                        if (inBracket(candidate)) {
                            u = candidate;
                            z.converged = true;
                        }
                    }
                }
            }
            SpecialPoint sp = finishPoint(SpecialPointType::HB, z, u);
            // A Hopf point needs a pair +-i omega, omega clearly nonzero, on the axis; a
            // discontinuity of the test (e.g. a real collision next to the crossing) is no
            // special point at all.
            const double offset = sp.eigenvalues.size() == n ? criticalPairOffset(sp.eigenvalues, F)
                                                             : std::numeric_limits<double>::infinity();
            if (!std::isfinite(offset) || (locate && offset > kHopfRejectOffset)) keep_hopf = false;
            if (locate && offset > kHopfConvergedOffset) sp.converged = false;
            const HopfNormalForm nf = hopfNormalForm(sys, sp.state, sp.parameters);
            sp.frequency = nf.frequency;
            sp.lyapunov = nf.lyapunov;
            if (!nf.valid) {
                sp.converged = false;
                sp.note = "no complex pair at the located point";
            }
            if (keep_hopf) found.push_back(std::move(sp));
        }
    }
    std::sort(found.begin(), found.end(),
              [](const SpecialPoint& a, const SpecialPoint& b) { return a.arclength < b.arclength; });
    for (auto& sp : found) branch.special_points.push_back(std::move(sp));
    return found.size();
}

}  // namespace spinscape::core::continuation
