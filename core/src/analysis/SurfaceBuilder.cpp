#include "spinscape/core/analysis/SurfaceBuilder.h"

#include "spinscape/core/analysis/SurfaceRows.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "spinscape/core/Error.h"
#include "spinscape/core/continuation/CurveIterator.h"

namespace spinscape::core::analysis {

using continuation::Branch;
using continuation::ContinuationProblem;
using continuation::Curve;
using continuation::CurveType;
using continuation::SpecialPoint;
using continuation::SpecialPointType;

std::string_view toString(FoldCurveMethod method) {
    switch (method) {
        case FoldCurveMethod::Off: return "off";
        case FoldCurveMethod::Located: return "located";
        case FoldCurveMethod::TwoParameter: return "two-parameter";
    }
    return "?";
}

void SurfaceOptions::validate(const DynamicalSystem& system) const {
    const auto fail = [](const std::string& what) { throw InputError("surface options: " + what); };
    const Eigen::Index np = system.parameterCount(), n = system.stateCount();
    if (parameter1 < 0 || parameter1 >= np || parameter2 < 0 || parameter2 >= np)
        fail("parameter index out of range");
    if (parameter1 == parameter2) fail("parameter 1 and parameter 2 must differ");
    if (lifted_state < 0 || lifted_state >= n) fail("lifted state index out of range");
    if (!(parameter1_min < parameter1_max) || !std::isfinite(parameter1_min) || !std::isfinite(parameter1_max))
        fail("parameter 1 range must be finite with min < max");
    if (!(parameter1_start >= parameter1_min && parameter1_start <= parameter1_max))
        fail("parameter1_start outside the parameter 1 range");
    if (parameter2_values.empty()) fail("no parameter 2 values (rows)");
    for (double v : parameter2_values)
        if (!std::isfinite(v)) fail("parameter 2 value is not finite");
    if (parameters.size() != np || !parameters.allFinite()) fail("base parameters: wrong size or not finite");
    for (const Vector& s : seeds)
        if (s.size() != n || !s.allFinite()) fail("a seed state has the wrong size or is not finite");
    if (seeds.empty() && !discover) fail("no seeds and discovery off: nothing to continue");
    continuation.validate();
}

namespace {

double displayFactor(const Variable& v) {
    return (std::isfinite(v.display_per_internal) && v.display_per_internal > 0) ? v.display_per_internal : 1.0;
}

SurfaceCurvePoint toSurfacePoint(const continuation::CurvePoint& cp) {
    return {cp.state, cp.parameters[0], cp.parameters[1]};
}

/// Whether a located point (p1, p2, x) lies near a computed curve: on a segment whose p2 range
/// holds p2 (or p1 range holds p1), within `gate` scaled units.
bool nearCurve(const SurfaceCurve& c, const SpecialPoint& sp, Eigen::Index i1, Eigen::Index i2,
               const Vector& scale, double s1, double s2, double gate) {
    const double p1 = sp.parameters[i1], p2 = sp.parameters[i2];
    for (const auto& q : c.points) {
        Vector d(scale.size() + 2);
        d[0] = (q.parameter1 - p1) / s1;
        d[1] = (q.parameter2 - p2) / s2;
        d.tail(scale.size()) = (q.state - sp.state).cwiseQuotient(scale);
        if (d.norm() <= gate) return true;
    }
    return false;
}

/// The curve as surface curves: a fold curve whole; a Hopf curve in its Hopf parts only
/// (kappa = omega^2 > 0), since past a BT it goes on as neutral saddles, which are no
/// bifurcation (Kuznetsov sec. 10.2.2). Each part keeps its BT ends and the codimension-two
/// points on it. Parts of fewer than two points are dropped.
std::vector<SurfaceCurve> hopfParts(const Curve& curve, SpecialPointType type) {
    std::vector<SurfaceCurve> parts;
    const std::size_t n = curve.points.size();
    if (type != SpecialPointType::HB) {
        if (n < 2) return parts;
        SurfaceCurve& whole = parts.emplace_back(SurfaceCurve{type, SurfaceCurveSource::TwoParameter, {}, curve.special_points});
        for (const auto& pt : curve.points) whole.points.push_back(toSurfacePoint(pt));
        return parts;
    }
    std::vector<bool> bt(n, false);
    for (const SpecialPoint& cp : curve.special_points)
        if (cp.type == SpecialPointType::BT && cp.point_index < n) bt[cp.point_index] = true;
    auto hopf = [&](std::size_t i) { return curve.points[i].kappa > 0.0 || bt[i]; };
    for (std::size_t i = 0; i < n;) {
        if (!hopf(i)) {
            ++i;
            continue;
        }
        std::size_t end = i + 1;
        while (end < n && hopf(end) && !(bt[end - 1] && end - 1 > i)) ++end;
        if (end - i >= 2) {
            SurfaceCurve sc{type, SurfaceCurveSource::TwoParameter, {}, {}};
            for (std::size_t k = i; k < end; ++k) sc.points.push_back(toSurfacePoint(curve.points[k]));
            for (const SpecialPoint& cp : curve.special_points)
                if (cp.point_index >= i && cp.point_index < end) {
                    sc.special_points.push_back(cp);
                    sc.special_points.back().point_index -= i;
                }
            parts.push_back(std::move(sc));
        }
        i = end;
    }
    return parts;
}

}  // namespace

std::vector<SurfaceCurve> twoParameterCurves(std::shared_ptr<const DynamicalSystem> system,
                                             const EquilibriumSurface& surface,
                                             const SurfaceOptions& o, bool hopf) {
    const Vector scale = o.discovery.discovery.scale.size() ? o.discovery.discovery.scale : displayScale(*system);
    const double s1 = 1.0 / displayFactor(system->parameters()[static_cast<std::size_t>(o.parameter1)]);
    const double s2 = 1.0 / displayFactor(system->parameters()[static_cast<std::size_t>(o.parameter2)]);
    const auto [p2_lo, p2_hi] = std::minmax_element(o.parameter2_values.begin(), o.parameter2_values.end());
    std::vector<SurfaceCurve> curves;
    for (const Branch& b : surface.branches) {
        for (const SpecialPoint& sp : b.special_points) {
            const bool wanted = sp.type == SpecialPointType::LP || (hopf && sp.type == SpecialPointType::HB);
            if (!wanted || !sp.converged) continue;
            bool known = false;
            // A curve passing within 2 scaled units of this point already contains it.
            for (const auto& c : curves)
                if (c.type == sp.type && nearCurve(c, sp, o.parameter1, o.parameter2, scale, s1, s2, 2.0))
                    known = true;
            if (known) continue;
            continuation::CurveProblem cp = continuation::curveProblemFrom(b, system, sp, o.parameter2);
            cp.parameter_min = {o.parameter1_min, *p2_lo};
            cp.parameter_max = {o.parameter1_max, *p2_hi};
            if (*p2_lo == *p2_hi) continue;  // one row: no second parameter range
            Curve curve = continuation::continueCurveBothDirections(cp, o.continuation);
            for (SurfaceCurve& sc : hopfParts(curve, sp.type)) curves.push_back(std::move(sc));
        }
    }
    return curves;
}

std::vector<std::vector<Vector>> surfaceRowStarts(const DynamicalSystem& system, const SurfaceOptions& o) {
    const Vector scale = o.discovery.discovery.scale.size() ? o.discovery.discovery.scale : displayScale(system);
    EquilibriumSolver solver(system, scale, o.discovery.discovery.newton);
    std::vector<std::optional<Vector>> carried(o.seeds.begin(), o.seeds.end());
    std::vector<std::vector<Vector>> rows;
    for (double p2 : o.parameter2_values) {
        Vector p = o.parameters;
        p[o.parameter2] = p2;
        p[o.parameter1] = o.parameter1_start;
        // Carry every seed to this row by Newton at the new parameter 2 (same sheet).
        std::vector<Vector>& starts = rows.emplace_back();
        for (auto& c : carried) {
            if (!c) continue;
            const NewtonResult nr = solver.solve(*c, p);
            if (nr.converged) starts.push_back(*(c = nr.state));
            else c.reset();
        }
    }
    return rows;
}

SurfaceRow computeSurfaceRow(std::shared_ptr<const DynamicalSystem> system, const SurfaceOptions& o,
                             std::size_t r, const std::vector<Vector>& starts) {
    SurfaceRow out;
    if (starts.empty() && !o.discover) return out;
    Vector p = o.parameters;
    p[o.parameter2] = o.parameter2_values.at(r);
    p[o.parameter1] = o.parameter1_start;
    ContinuationProblem base;
    base.system = std::move(system);
    base.free_parameter = o.parameter1;
    base.parameters = p;
    base.parameter_min = o.parameter1_min;
    base.parameter_max = o.parameter1_max;
    if (!starts.empty()) base.start_state = starts.front();
    BranchDiscoveryOptions d = o.discovery;
    d.multistart = o.discover;
    d.extra_start_states.assign(starts.size() > 1 ? starts.begin() + 1 : starts.end(), starts.end());
    BranchDiscoveryResult row = discoverBranches(base, o.continuation, d);
    for (auto& db : row.branches) {
        out.branches.push_back(std::move(db.branch));
        out.origins.push_back(db.origin);
    }
    return out;
}

EquilibriumSurface emptySurface(const DynamicalSystem& system, const SurfaceOptions& o) {
    EquilibriumSurface s;
    s.system_name = system.name();
    s.parameter1 = o.parameter1;
    s.parameter2 = o.parameter2;
    s.lifted_state = o.lifted_state;
    s.parameters = o.parameters;
    s.parameter2_values = o.parameter2_values;
    return s;
}

void addSurfaceRow(EquilibriumSurface& s, int r, SurfaceRow&& row) {
    for (std::size_t k = 0; k < row.branches.size(); ++k) {
        s.branches.push_back(std::move(row.branches[k]));
        s.branch_row.push_back(r);
        s.branch_origin.push_back(row.origins[k]);
    }
}

void completeSurface(std::shared_ptr<const DynamicalSystem> system, const SurfaceOptions& o, EquilibriumSurface& s) {
    const Vector scale = o.discovery.discovery.scale.size() ? o.discovery.discovery.scale : displayScale(*system);
    const double s1 = 1.0 / displayFactor(system->parameters()[static_cast<std::size_t>(o.parameter1)]);
    assembleSurface(s, scale, s1);
    if (o.fold_curves == FoldCurveMethod::TwoParameter) {
        s.fold_curves = twoParameterCurves(system, s, o, o.hopf_curves);
        for (SpecialPointType t : {SpecialPointType::LP, SpecialPointType::HB}) {
            const bool have = std::any_of(s.fold_curves.begin(), s.fold_curves.end(),
                                          [&](const SurfaceCurve& c) { return c.type == t; });
            if (have || (t == SpecialPointType::HB && !o.hopf_curves)) continue;
            for (auto& c : chainLocatedPoints(s, scale, s1))
                if (c.type == t) s.fold_curves.push_back(std::move(c));
        }
    } else if (o.fold_curves == FoldCurveMethod::Located) {
        for (auto& c : chainLocatedPoints(s, scale, s1))
            if (c.type == SpecialPointType::LP || o.hopf_curves) s.fold_curves.push_back(std::move(c));
    }
}

EquilibriumSurface buildEquilibriumSurface(std::shared_ptr<const DynamicalSystem> system,
                                           const SurfaceOptions& o, const SurfaceProgress& progress) {
    if (!system) throw InputError("surface: no system");
    o.validate(*system);
    EquilibriumSurface s = emptySurface(*system, o);
    const std::vector<std::vector<Vector>> starts = surfaceRowStarts(*system, o);
    std::size_t rows_done = 0;
    for (std::size_t r = 0; r < o.parameter2_values.size(); ++r) {
        addSurfaceRow(s, static_cast<int>(r), computeSurfaceRow(system, o, r, starts[r]));
        rows_done = r + 1;
        if (progress && !progress(rows_done, o.parameter2_values.size())) break;
    }
    s.parameter2_values.resize(rows_done);
    completeSurface(system, o, s);
    return s;
}

}  // namespace spinscape::core::analysis
