#include "spinscape/core/analysis/EquilibriumSurface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "spinscape/core/Error.h"

namespace spinscape::core::analysis {

using continuation::Branch;
using continuation::SpecialPointType;

namespace {

constexpr int kMatchSamples = 16;

/// A branch as the stitcher sees it: point order (oriented so parameter 1 increases from
/// the first to the last point), scaled coordinates (parameter1, state...) per point.
struct Polyline {
    std::vector<int> order;        ///< indices into branch.points
    std::vector<Vector> coords;    ///< scaled (p1, x), in `order`
    std::vector<double> fraction;  ///< piecewise arclength fraction in [0, 1]
    int turning_points = 0;
};

Vector scaledCoords(const Vector& x, double p1, const Vector& scale, double p1_scale) {
    Vector c(x.size() + 1);
    c[0] = p1 / p1_scale;
    c.tail(x.size()) = x.cwiseQuotient(scale);
    return c;
}

/// Indices (into the oriented order) where parameter 1 reverses: the folds of the sheet.
std::vector<std::size_t> turningPoints(const std::vector<Vector>& c) {
    std::vector<std::size_t> turns;
    double last_sign = 0.0;
    for (std::size_t i = 1; i < c.size(); ++i) {
        const double d = c[i][0] - c[i - 1][0];
        if (d == 0.0) continue;
        const double s = d > 0 ? 1.0 : -1.0;
        if (last_sign != 0.0 && s != last_sign) turns.push_back(i - 1);
        last_sign = s;
    }
    return turns;
}

/// Arclength fraction per piece between breaks (k + s/L) / pieces, or over the whole
/// polyline when pieces == 1.
std::vector<double> fractions(const std::vector<Vector>& c, const std::vector<std::size_t>& breaks_in) {
    std::vector<std::size_t> breaks{0};
    for (std::size_t b : breaks_in) breaks.push_back(b);
    breaks.push_back(c.size() - 1);
    const double pieces = static_cast<double>(breaks.size() - 1);
    std::vector<double> t(c.size(), 0.0);
    for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
        const std::size_t a = breaks[k], b = breaks[k + 1];
        double total = 0.0;
        for (std::size_t i = a; i < b; ++i) total += (c[i + 1] - c[i]).norm();
        double s = 0.0;
        for (std::size_t i = a; i <= b; ++i) {
            if (i > a) s += (c[i] - c[i - 1]).norm();
            const double local = total > 0 ? s / total : (b > a ? double(i - a) / double(b - a) : 0.0);
            t[i] = (static_cast<double>(k) + local) / pieces;
        }
    }
    return t;
}

Polyline makePolyline(const Branch& b, const Vector& scale, double p1_scale) {
    Polyline pl;
    const int n = static_cast<int>(b.points.size());
    pl.order.resize(static_cast<std::size_t>(n));
    std::iota(pl.order.begin(), pl.order.end(), 0);
    if (n >= 2 && b.points.front().parameter > b.points.back().parameter)
        std::reverse(pl.order.begin(), pl.order.end());
    for (int i : pl.order) {
        const auto& pt = b.points[static_cast<std::size_t>(i)];
        pl.coords.push_back(scaledCoords(pt.state, pt.parameter, scale, p1_scale));
    }
    pl.turning_points = static_cast<int>(turningPoints(pl.coords).size());
    return pl;
}

/// Position at whole-branch arclength fraction u in [0, 1].
Vector sampleAt(const Polyline& pl, const std::vector<double>& t, double u) {
    if (pl.coords.size() == 1) return pl.coords[0];
    auto it = std::lower_bound(t.begin(), t.end(), u);
    std::size_t j = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - t.begin()));
    j = std::min(j, t.size() - 1);
    const double w = (t[j] > t[j - 1]) ? (u - t[j - 1]) / (t[j] - t[j - 1]) : 0.0;
    return pl.coords[j - 1] + std::clamp(w, 0.0, 1.0) * (pl.coords[j] - pl.coords[j - 1]);
}

std::vector<Vector> resample(const Polyline& pl) {
    const std::vector<double> t = fractions(pl.coords, {});
    std::vector<Vector> s;
    for (int k = 0; k < kMatchSamples; ++k) s.push_back(sampleAt(pl, t, k / double(kMatchSamples - 1)));
    return s;
}

/// Symmetric mean nearest-sample distance of two resampled branches.
double branchDistance(const std::vector<Vector>& a, const std::vector<Vector>& b) {
    auto oneWay = [](const std::vector<Vector>& u, const std::vector<Vector>& v) {
        double sum = 0.0;
        for (const Vector& x : u) {
            double best = std::numeric_limits<double>::infinity();
            for (const Vector& y : v) best = std::min(best, (x - y).norm());
            sum += best;
        }
        return sum / static_cast<double>(u.size());
    };
    return 0.5 * (oneWay(a, b) + oneWay(b, a));
}

/// Pairs (i, j) with i in `a`, j in `b` that are each other's nearest under dist.
template <class Dist>
std::vector<std::pair<std::size_t, std::size_t>> mutualNearest(std::size_t na, std::size_t nb, Dist dist) {
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    if (na == 0 || nb == 0) return pairs;
    Eigen::MatrixXd d(static_cast<Eigen::Index>(na), static_cast<Eigen::Index>(nb));
    for (std::size_t i = 0; i < na; ++i)
        for (std::size_t j = 0; j < nb; ++j) d(Eigen::Index(i), Eigen::Index(j)) = dist(i, j);
    for (std::size_t i = 0; i < na; ++i) {
        Eigen::Index j, i_back;
        d.row(Eigen::Index(i)).minCoeff(&j);
        d.col(j).minCoeff(&i_back);
        if (static_cast<std::size_t>(i_back) == i && std::isfinite(d(Eigen::Index(i), j)))
            pairs.emplace_back(i, static_cast<std::size_t>(j));
    }
    return pairs;
}

/// Sum of distances of a and b resampled at equal whole-branch fractions.
double pairedDistance(const Polyline& a, const Polyline& b) {
    const std::vector<Vector> sa = resample(a), sb = resample(b);
    double sum = 0.0;
    for (std::size_t k = 0; k < sa.size(); ++k) sum += (sa[k] - sb[k]).norm();
    return sum;
}

/// The polyline walked the other way (its vertex indices too).
void reversePolyline(Polyline& p, std::vector<std::uint32_t>& vertices) {
    std::reverse(p.order.begin(), p.order.end());
    std::reverse(p.coords.begin(), p.coords.end());
    std::reverse(vertices.begin(), vertices.end());
}

void zipper(const std::vector<std::uint32_t>& A, const std::vector<double>& ta,
            const std::vector<std::uint32_t>& B, const std::vector<double>& tb,
            std::vector<std::array<std::uint32_t, 3>>& triangles) {
    const std::size_t na = A.size(), nb = B.size();
    if (na == 0 || nb == 0 || (na < 2 && nb < 2)) return;
    std::size_t i = 0, j = 0;
    while (i + 1 < na || j + 1 < nb) {
        const bool advance_a = (j + 1 == nb) || (i + 1 < na && ta[i + 1] <= tb[j + 1]);
        if (advance_a) {
            triangles.push_back({A[i], A[i + 1], B[j]});
            ++i;
        } else {
            triangles.push_back({A[i], B[j + 1], B[j]});
            ++j;
        }
    }
}

std::vector<std::size_t> rowOrder(const EquilibriumSurface& s) {
    std::vector<std::size_t> rows(s.parameter2_values.size());
    std::iota(rows.begin(), rows.end(), 0);
    std::sort(rows.begin(), rows.end(),
              [&](std::size_t a, std::size_t b) { return s.parameter2_values[a] < s.parameter2_values[b]; });
    return rows;
}

}  // namespace

void assembleSurface(EquilibriumSurface& s, const Vector& scale, double p1_scale) {
    if (s.branch_row.size() != s.branches.size())
        throw InputError("equilibrium surface: branch_row needs one entry per branch");
    s.vertices.clear();
    s.triangles.clear();
    std::vector<Polyline> lines;
    std::vector<std::vector<std::uint32_t>> vidx(s.branches.size());
    std::vector<std::vector<Vector>> samples;
    for (std::size_t b = 0; b < s.branches.size(); ++b) {
        const Branch& br = s.branches[b];
        lines.push_back(makePolyline(br, scale, p1_scale));
        const int row = s.branch_row[b];
        for (int i : lines.back().order) {
            const auto& pt = br.points[static_cast<std::size_t>(i)];
            vidx[b].push_back(static_cast<std::uint32_t>(s.vertices.size()));
            s.vertices.push_back({pt.state, pt.parameter,
                                  s.parameter2_values.at(static_cast<std::size_t>(row)), pt.stability,
                                  row, static_cast<int>(b), i});
        }
        samples.push_back(resample(lines.back()));
    }
    const std::vector<std::size_t> rows = rowOrder(s);
    for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
        std::vector<std::size_t> ra, rb;
        for (std::size_t b = 0; b < s.branches.size(); ++b) {
            if (static_cast<std::size_t>(s.branch_row[b]) == rows[k]) ra.push_back(b);
            if (static_cast<std::size_t>(s.branch_row[b]) == rows[k + 1]) rb.push_back(b);
        }
        const auto pairs = mutualNearest(ra.size(), rb.size(), [&](std::size_t i, std::size_t j) {
            return branchDistance(samples[ra[i]], samples[rb[j]]);
        });
        for (const auto& [i, j] : pairs) {
            const Polyline& a = lines[ra[i]];
            Polyline b = lines[rb[j]];
            std::vector<std::uint32_t> vb = vidx[rb[j]];
            // Orientation by the end parameters is ambiguous on a folded branch (either end
            // may have the smaller parameter 1): walk b the way that runs alongside a.
            Polyline b_reversed = b;
            std::vector<std::uint32_t> vb_reversed = vb;
            reversePolyline(b_reversed, vb_reversed);
            if (pairedDistance(a, b_reversed) < pairedDistance(a, b)) {
                b = std::move(b_reversed);
                vb = std::move(vb_reversed);
            }
            // Fold-aware fractions only when the fold counts agree (see header).
            const bool folds_match = a.turning_points == b.turning_points;
            const auto ta = fractions(a.coords, folds_match ? turningPoints(a.coords) : std::vector<std::size_t>{});
            const auto tb = fractions(b.coords, folds_match ? turningPoints(b.coords) : std::vector<std::size_t>{});
            zipper(vidx[ra[i]], ta, vb, tb, s.triangles);
        }
    }
}

std::vector<SurfaceCurve> chainLocatedPoints(const EquilibriumSurface& s, const Vector& scale,
                                             double p1_scale) {
    struct Located {
        SpecialPointType type;
        SurfaceCurvePoint point;
        Vector coords;
        int curve = -1;
    };
    const std::vector<std::size_t> rows = rowOrder(s);
    std::vector<std::vector<Located>> per_row(s.parameter2_values.size());
    for (std::size_t b = 0; b < s.branches.size(); ++b) {
        const auto row = static_cast<std::size_t>(s.branch_row[b]);
        for (const auto& sp : s.branches[b].special_points) {
            if ((sp.type != SpecialPointType::LP && sp.type != SpecialPointType::HB) || !sp.converged) continue;
            const double p1 = sp.parameters[s.parameter1];
            per_row[row].push_back({sp.type, {sp.state, p1, s.parameter2_values[row]},
                                    scaledCoords(sp.state, p1, scale, p1_scale)});
        }
    }
    std::vector<SurfaceCurve> curves;
    auto startCurve = [&](Located& l) {
        l.curve = static_cast<int>(curves.size());
        curves.push_back({l.type, SurfaceCurveSource::Located, {l.point}, {}});
    };
    for (std::size_t k = 0; k < rows.size(); ++k) {
        auto& cur = per_row[rows[k]];
        if (k > 0) {
            auto& prev = per_row[rows[k - 1]];
            const auto pairs = mutualNearest(prev.size(), cur.size(), [&](std::size_t i, std::size_t j) {
                return prev[i].type == cur[j].type ? (prev[i].coords - cur[j].coords).norm()
                                                   : std::numeric_limits<double>::infinity();
            });
            for (const auto& [i, j] : pairs) {
                cur[j].curve = prev[i].curve;
                curves[static_cast<std::size_t>(cur[j].curve)].points.push_back(cur[j].point);
            }
        }
        for (auto& l : cur)
            if (l.curve < 0) startCurve(l);
    }
    return curves;
}

}  // namespace spinscape::core::analysis
