#include "spinscape/core/analysis/BranchDiscovery.h"

#include <algorithm>
#include <cmath>

#include "spinscape/core/Error.h"
#include "spinscape/core/continuation/Continuation.h"

namespace spinscape::core::analysis {

using continuation::Branch;
using continuation::BranchPoint;
using continuation::ContinuationOptions;
using continuation::ContinuationProblem;
using continuation::SpecialPoint;
using continuation::SpecialPointType;

std::string_view toString(BranchOrigin origin) {
    switch (origin) {
        case BranchOrigin::Start: return "start";
        case BranchOrigin::Discovered: return "discovered";
        case BranchOrigin::Mirror: return "mirror";
        case BranchOrigin::Switched: return "switched";
    }
    return "?";
}

namespace {

/// [lo, hi] mapped by a sign: -1 turns it into [-hi, -lo].
void mirrorInterval(double sign, double& lo, double& hi) {
    if (sign < 0) {
        const double l = -hi;
        hi = -lo;
        lo = l;
    }
}

void mirrorBounds(const Vector& signs, Vector& lo, Vector& hi) {
    if (lo.size() != signs.size() || hi.size() != signs.size()) return;
    for (Eigen::Index i = 0; i < signs.size(); ++i) mirrorInterval(signs[i], lo[i], hi[i]);
}

/// (dx, dlambda) of size n + 1 mapped by (S, P_k).
Vector mirrorTangent(const Vector& t, const Symmetry& s, double pk) {
    if (t.size() != s.state_signs.size() + 1) return t;
    Vector m = t;
    m.head(s.state_signs.size()) = s.state_signs.cwiseProduct(t.head(s.state_signs.size()));
    m[m.size() - 1] *= pk;
    return m;
}

SpecialPoint mirrorSpecial(const SpecialPoint& sp, const Symmetry& s, double pk) {
    SpecialPoint m = sp;
    m.state = s.applyToState(sp.state);
    if (sp.parameters.size() == s.parameter_signs.size()) m.parameters = s.applyToParameters(sp.parameters);
    m.bracket = {pk * sp.bracket[0], pk * sp.bracket[1]};
    m.tangent = mirrorTangent(sp.tangent, s, pk);
    m.branch_direction = mirrorTangent(sp.branch_direction, s, pk);
    return m;
}

/// The symmetries that keep every fixed parameter of the branch (so the image is a branch of
/// the same problem, in the same free parameter).
std::vector<Symmetry> branchSymmetries(const DynamicalSystem& system, const Vector& parameters,
                                       Eigen::Index free) {
    std::vector<Symmetry> out;
    for (const Symmetry& s : system.symmetries()) {
        if (s.parameter_signs.size() != parameters.size()) continue;
        bool fixes = true;
        for (Eigen::Index k = 0; k < parameters.size(); ++k)
            if (k != free && s.parameter_signs[k] * parameters[k] != parameters[k]) fixes = false;
        if (fixes) out.push_back(s);
    }
    return out;
}

ContinuationProblem problemAt(const ContinuationProblem& base, const Vector& x, double lambda) {
    ContinuationProblem p = base;
    p.start_state = x;
    p.parameters[base.free_parameter] = lambda;
    return p;
}

}  // namespace

Branch mirrorBranch(const Branch& branch, const Symmetry& s) {
    Branch m = branch;
    const Eigen::Index k = branch.free_parameter;
    const double pk = (k < s.parameter_signs.size()) ? s.parameter_signs[k] : 1.0;
    if (branch.parameters.size() == s.parameter_signs.size())
        m.parameters = s.applyToParameters(branch.parameters);
    mirrorInterval(pk, m.parameter_min, m.parameter_max);
    mirrorBounds(s.state_signs, m.state_min, m.state_max);
    for (BranchPoint& bp : m.points) {
        bp.state = s.applyToState(bp.state);
        bp.parameter *= pk;
        bp.tangent = mirrorTangent(bp.tangent, s, pk);
        if (bp.eigenvectors.rows() == s.state_signs.size())
            bp.eigenvectors = s.state_signs.cast<std::complex<double>>().asDiagonal() * bp.eigenvectors;
    }
    for (SpecialPoint& sp : m.special_points) sp = mirrorSpecial(sp, s, pk);
    return m;
}

std::optional<double> distanceToBranch(const Branch& branch, const Vector& x, double lambda,
                                       const Vector& scale) {
    std::optional<double> best;
    const auto& pts = branch.points;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const double a = pts[i].parameter, b = pts[i + 1].parameter;
        if (lambda < std::min(a, b) || lambda > std::max(a, b)) continue;
        const double t = (b == a) ? 0.0 : (lambda - a) / (b - a);
        const Vector xi = pts[i].state + t * (pts[i + 1].state - pts[i].state);
        const double d = (xi - x).cwiseQuotient(scale).norm();
        if (!best || d < *best) best = d;
    }
    if (pts.size() == 1 && pts[0].parameter == lambda)
        best = (pts[0].state - x).cwiseQuotient(scale).norm();
    return best;
}

namespace {

/// True if equilibrium x at lambda lies on branch b: near its polyline, and Newton from the
/// interpolated point converges to x (a coarse polyline on a curved branch can be further
/// than the merge tolerance from its own roots).
bool liesOn(const Branch& b, const Vector& x, double lambda, const Vector& p,
            EquilibriumSolver& solver, double gate, double merge) {
    const auto& pts = b.points;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const double a = pts[i].parameter, c = pts[i + 1].parameter;
        if (lambda < std::min(a, c) || lambda > std::max(a, c)) continue;
        const double t = (c == a) ? 0.0 : (lambda - a) / (c - a);
        const Vector xi = pts[i].state + t * (pts[i + 1].state - pts[i].state);
        if (solver.distance(xi, x) > gate) continue;
        if (solver.distance(xi, x) <= merge) return true;
        const NewtonResult r = solver.solve(xi, p);
        if (r.converged && solver.distance(r.state, x) <= std::max(merge, 1e-6)) return true;
    }
    return false;
}

}  // namespace

BranchDiscoveryResult discoverBranches(const ContinuationProblem& problem,
                                       const ContinuationOptions& options,
                                       const BranchDiscoveryOptions& d) {
    if (!problem.system) throw InputError("branch discovery: no system");
    const DynamicalSystem& system = *problem.system;
    const Vector scale = d.discovery.scale.size() ? d.discovery.scale : displayScale(system);
    EquilibriumSolver solver(system, scale, d.discovery.newton);
    BranchDiscoveryResult result;
    const Eigen::Index free = problem.free_parameter;
    const std::vector<Symmetry> symmetries =
        d.mirror_images ? branchSymmetries(system, problem.parameters, free) : std::vector<Symmetry>{};

    auto onAnyBranch = [&](const Vector& x, double lambda) {
        Vector p = problem.parameters;
        p[free] = lambda;
        for (const DiscoveredBranch& db : result.branches)
            if (liesOn(db.branch, x, lambda, p, solver, d.on_branch_tolerance, d.discovery.merge_tolerance))
                return true;
        return false;
    };
    auto add = [&](Branch b, BranchOrigin origin, int parent) {
        if (b.points.empty() || static_cast<int>(result.branches.size()) >= d.max_branches) return;
        const int index = static_cast<int>(result.branches.size());
        result.branches.push_back({std::move(b), origin, parent});
        for (const Symmetry& s : symmetries) {
            Branch image = mirrorBranch(result.branches[static_cast<std::size_t>(index)].branch, s);
            const BranchPoint& mid = image.points[image.points.size() / 2];
            if (onAnyBranch(mid.state, mid.parameter)) continue;  // self-symmetric or known
            if (static_cast<int>(result.branches.size()) >= d.max_branches) return;
            result.branches.push_back({std::move(image), BranchOrigin::Mirror, index});
        }
    };

    // A root accepted near a fold (residual up to sqrt(tolerance)) can converge under the
    // continuation's tighter Newton to a neighbouring point of a known branch, which then
    // came out twice (the F-111A elevator branch four times): the corrected start decides.
    // A root outside the model's tables gives a one-point branch that cannot be traced.
    auto addUnlessKnown = [&](Branch b, BranchOrigin origin) {
        if (b.points.empty()) return;
        if (b.points.size() == 1 && b.stop_forward == continuation::StopReason::OutsideValidRegion &&
            b.stop_backward == continuation::StopReason::OutsideValidRegion) {
            ++result.outside_valid_region;
            return;
        }
        const BranchPoint& start = b.points[std::min(b.start_index, b.points.size() - 1)];
        if (onAnyBranch(start.state, start.parameter)) return;
        add(std::move(b), origin, -1);
    };

    if (problem.start_state.size() != 0) add(continuation::continueBothDirections(problem, options),
                                             BranchOrigin::Start, -1);
    const double lambda0 = problem.parameters[free];
    for (const Vector& x : d.extra_start_states) {
        if (x.size() != system.stateCount() || !x.allFinite())
            throw InputError("branch discovery: an extra start state has the wrong size or is not finite");
        if (onAnyBranch(x, lambda0)) continue;
        addUnlessKnown(continuation::continueBothDirections(problemAt(problem, x, lambda0), options),
                       BranchOrigin::Start);
    }
    std::vector<double> samples = d.multistart ? d.sample_parameters : std::vector<double>{};
    if (samples.empty() && d.multistart) {
        if (!std::isfinite(problem.parameter_min) || !std::isfinite(problem.parameter_max))
            throw InputError("branch discovery: give sample_parameters or finite parameter bounds");
        if (d.sample_count < 2) throw InputError("branch discovery: sample_count must be at least 2");
        const double span = problem.parameter_max - problem.parameter_min;
        for (int k = 0; k < d.sample_count; ++k)
            samples.push_back(k + 1 == d.sample_count ? problem.parameter_max
                                                      : problem.parameter_min + span * k / (d.sample_count - 1));
    }
    for (double lambda : samples) {
        Vector p = problem.parameters;
        p[free] = lambda;
        const DiscoveryResult found = findEquilibria(system, p, d.discovery);
        result.equilibria_found += static_cast<int>(found.equilibria.size());
        result.newton_solves += found.newton_solves + found.deflated_solves;
        for (const Vector& x : found.equilibria) {
            if (onAnyBranch(x, lambda)) continue;
            addUnlessKnown(continuation::continueBothDirections(problemAt(problem, x, lambda), options),
                           BranchOrigin::Discovered);
        }
    }
    if (d.switch_at_branch_points) {
        for (std::size_t i = 0; i < result.branches.size(); ++i) {
            const Branch parent = result.branches[i].branch;  // copy: the vector grows below
            const ContinuationProblem pp =
                problemAt(problem, parent.points[parent.start_index].state,
                          parent.points[parent.start_index].parameter);
            for (const SpecialPoint& sp : parent.special_points) {
                if (sp.type != SpecialPointType::BP || !sp.converged) continue;
                for (Branch& nb : continuation::switchBranch(pp, sp, options)) {
                    if (nb.points.size() < 3) continue;
                    const BranchPoint& probe = nb.points[std::min<std::size_t>(3, nb.points.size() - 1)];
                    if (onAnyBranch(probe.state, probe.parameter)) continue;
                    add(std::move(nb), BranchOrigin::Switched, static_cast<int>(i));
                }
            }
        }
    }
    return result;
}

}  // namespace spinscape::core::analysis
