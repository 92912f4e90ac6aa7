#include "spinscape/core/analysis/CatastropheMap.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>

#include "spinscape/core/Error.h"
#include "spinscape/core/continuation/SpecialPoint.h"

namespace spinscape::core::analysis {

void CountGridOptions::validate(const DynamicalSystem& system) const {
    const auto fail = [](const std::string& what) { throw InputError("count grid: " + what); };
    const Eigen::Index np = system.parameterCount();
    if (parameter1 < 0 || parameter1 >= np || parameter2 < 0 || parameter2 >= np || parameter1 == parameter2)
        fail("two different parameter indices are needed");
    if (!(parameter1_min < parameter1_max) || !(parameter2_min < parameter2_max) ||
        !std::isfinite(parameter1_min + parameter1_max + parameter2_min + parameter2_max))
        fail("parameter ranges must be finite with min < max");
    if (steps1 < 2 || steps2 < 2 || steps1 > 2001 || steps2 > 2001) fail("steps must be in [2, 2001]");
    if (parameters.size() != np || !parameters.allFinite()) fail("base parameters: wrong size or not finite");
}

namespace {

bool isStable(const DynamicalSystem& system, const Vector& x, const Vector& p, Matrix& J) {
    system.jacobianState(x, p, J);
    Eigen::EigenSolver<Matrix> es(J, false);
    if (es.info() != Eigen::Success) return false;
    return (es.eigenvalues().real().array() < 0.0).all();
}

}  // namespace

namespace {

/// Counts at node (i, j) into g by discovery with options d; `roots` receives its roots.
long countNode(const DynamicalSystem& system, const CountGridOptions& o, const DiscoveryOptions& d, int i, int j,
               std::vector<Vector>& roots, CountGrid& g, Matrix& J) {
    Vector p = o.parameters;
    p[o.parameter1] = g.parameter1_values[static_cast<std::size_t>(i)];
    p[o.parameter2] = g.parameter2_values[static_cast<std::size_t>(j)];
    const DiscoveryResult r = findEquilibria(system, p, d);
    g.counts(j, i) = static_cast<int>(r.equilibria.size());
    int stable = 0;
    for (const Vector& x : r.equilibria) stable += isStable(system, x, p, J) ? 1 : 0;
    g.stable_counts(j, i) = stable;
    roots = r.equilibria;
    return r.newton_solves + r.deflated_solves;
}

/// The node's discovery options: the grid's, with the warm starts in front.
DiscoveryOptions nodeDiscovery(const CountGridOptions& o, const std::vector<Vector>& warm) {
    DiscoveryOptions d = o.discovery;
    d.accept_outside_box = d.accept_outside_box || o.count_outside_box;
    if (o.warm_start) d.extra_starts.insert(d.extra_starts.begin(), warm.begin(), warm.end());
    return d;
}

/// Counts at node (i, j), warm-started from `previous` (replaced by this node's roots).
long countNode(const DynamicalSystem& system, const CountGridOptions& o, int i, int j, std::vector<Vector>& previous,
               CountGrid& g, Matrix& J) {
    return countNode(system, o, nodeDiscovery(o, previous), i, j, previous, g, J);
}

}  // namespace

namespace {

/// Node (i, j) counted again from the starts of d (a later pass along the row); its count and
/// roots are replaced only when no root an earlier pass had is lost.
long recountNode(const DynamicalSystem& system, const CountGridOptions& o, const DiscoveryOptions& d, int i, int j,
                 CountGrid& grid, std::vector<Vector>& roots, Matrix& J) {
    const int before = grid.counts(j, i), stable_before = grid.stable_counts(j, i);
    std::vector<Vector> found;
    const long solves = countNode(system, o, d, i, j, found, grid, J);
    if (grid.counts(j, i) < before) {
        grid.counts(j, i) = before;
        grid.stable_counts(j, i) = stable_before;
    } else {
        roots = std::move(found);
    }
    return solves;
}

/// The node of row j whose parameters are the image P p of node (i, j)'s under symmetry,
/// or -1 (no such node, e.g. a grid not centred on delta_a = 0, or a symmetry that also
/// flips the row's own parameter). Equal within a thousandth of the grid step.
int mirrorColumn(const CountGridOptions& o, const CountGrid& g, const Symmetry& symmetry, int i, int j) {
    Vector p = o.parameters;
    p[o.parameter1] = g.parameter1_values[static_cast<std::size_t>(i)];
    p[o.parameter2] = g.parameter2_values[static_cast<std::size_t>(j)];
    const Vector image = symmetry.applyToParameters(p);
    if (symmetry.parameter_signs[o.parameter2] < 0 && p[o.parameter2] != 0) return -1;  // another row
    for (Eigen::Index k = 0; k < p.size(); ++k)
        if (k != o.parameter1 && k != o.parameter2 && image[k] != p[k]) return -1;  // base parameters must be fixed
    const double step = (o.parameter1_max - o.parameter1_min) / (o.steps1 - 1);
    for (int m = 0; m < o.steps1; ++m)
        if (std::abs(g.parameter1_values[static_cast<std::size_t>(m)] - image[o.parameter1]) < 1e-3 * step) return m;
    return -1;
}

/// Mirror pass along row j: Newton at each node also from the images S x of the roots of
/// its mirror node (f(S x, P p) = S f(x, p), so each image is an exact root there). A far
/// root that the random starts found on one side of delta_a = 0 but not on the other is
/// then counted on both (issue 12: at the ALFLEX map's right edge a few nodes counted 2
/// where their mirror nodes counted 3). One pass suffices: node i takes the union of its
/// roots and the images of i's mirror's, and the mirror, processed after or before, then
/// gets the images of that union. Returns the solves spent.
long mirrorPass(const DynamicalSystem& system, const CountGridOptions& o, int j, CountGrid& grid,
                std::vector<std::vector<Vector>>& roots, Matrix& J) {
    long solves = 0;
    DiscoveryOptions mirror = nodeDiscovery(o, {});
    mirror.random_starts = 0;
    mirror.sampling = Sampling::Random;
    mirror.deflation = false;
    for (const Symmetry& symmetry : system.symmetries()) {
        for (int i = 0; i < o.steps1; ++i) {
            const int m = mirrorColumn(o, grid, symmetry, i, j);
            if (m < 0) continue;
            const auto& image_of = roots[static_cast<std::size_t>(m)];
            auto& own = roots[static_cast<std::size_t>(i)];
            DiscoveryOptions d = mirror;
            d.extra_starts = own;
            for (const Vector& x : image_of) d.extra_starts.push_back(symmetry.applyToState(x));
            if (d.extra_starts.size() == own.size()) continue;  // nothing to add
            solves += recountNode(system, o, d, i, j, grid, own, J);
        }
    }
    return solves;
}

}  // namespace

CountGrid emptyCountGrid(const CountGridOptions& o) {
    CountGrid g;
    g.parameter1 = o.parameter1;
    g.parameter2 = o.parameter2;
    for (int i = 0; i < o.steps1; ++i)
        g.parameter1_values.push_back(o.parameter1_min + (o.parameter1_max - o.parameter1_min) * i / (o.steps1 - 1));
    for (int j = 0; j < o.steps2; ++j)
        g.parameter2_values.push_back(o.parameter2_min + (o.parameter2_max - o.parameter2_min) * j / (o.steps2 - 1));
    g.counts = Eigen::MatrixXi::Constant(o.steps2, o.steps1, -1);
    g.stable_counts = Eigen::MatrixXi::Constant(o.steps2, o.steps1, -1);
    return g;
}

long countEquilibriaRow(const DynamicalSystem& system, const CountGridOptions& o, int j, CountGrid& grid) {
    o.validate(system);
    if (j < 0 || j >= o.steps2 || grid.counts.rows() != o.steps2 || grid.counts.cols() != o.steps1)
        throw InputError("count grid: row " + std::to_string(j) + " is outside the grid");
    Matrix J(system.stateCount(), system.stateCount());
    std::vector<std::vector<Vector>> roots(static_cast<std::size_t>(o.steps1));
    std::vector<Vector> previous;
    long solves = 0;
    for (int i = 0; i < o.steps1; ++i) {
        solves += countNode(system, o, i, j, previous, grid, J);
        roots[static_cast<std::size_t>(i)] = previous;
    }
    if (!o.warm_start) return solves + mirrorPass(system, o, j, grid, roots, J);
    // Back along the row: Newton from the right neighbour's roots (and the node's own), no
    // new random starts. A sheet that the random starts first met somewhere inside the row
    // reaches the row's first nodes too (issue 12: with roots outside the box counted, the
    // spin sheet at |r| > 200 deg/s was found at some edge nodes and not at their
    // neighbours). Still within the row, so rows stay independent chunks.
    DiscoveryOptions back = nodeDiscovery(o, {});
    back.random_starts = 0;
    back.sampling = Sampling::Random;
    back.deflation = false;
    back.extra_starts.clear();
    for (int i = o.steps1 - 2; i >= 0; --i) {
        const auto& own = roots[static_cast<std::size_t>(i)];
        const auto& right = roots[static_cast<std::size_t>(i + 1)];
        if (right.empty()) continue;
        DiscoveryOptions d = back;
        d.extra_starts = own;
        d.extra_starts.insert(d.extra_starts.end(), right.begin(), right.end());
        solves += recountNode(system, o, d, i, j, grid, roots[static_cast<std::size_t>(i)], J);
    }
    return solves + mirrorPass(system, o, j, grid, roots, J);
}

CountGrid countEquilibriaGrid(const DynamicalSystem& system, const CountGridOptions& o,
                              const std::function<bool(int, int)>& progress) {
    o.validate(system);
    CountGrid g = emptyCountGrid(o);
    Matrix J(system.stateCount(), system.stateCount());
    std::vector<Vector> previous;
    for (int j = 0; j < o.steps2; ++j) {
        for (int k = 0; k < o.steps1; ++k) {
            const int i = (j % 2 == 0) ? k : o.steps1 - 1 - k;  // serpentine: neighbours in turn
            g.newton_solves += countNode(system, o, i, j, previous, g, J);
        }
        if (progress && !progress(j + 1, o.steps2)) break;
    }
    return g;
}

std::vector<MapRegion> labelRegions(const CountGrid& g) {
    const int rows = static_cast<int>(g.counts.rows()), cols = static_cast<int>(g.counts.cols());
    Eigen::MatrixXi label = Eigen::MatrixXi::Constant(rows, cols, -1);
    std::vector<MapRegion> regions;
    std::vector<std::pair<int, int>> stack;
    for (int j0 = 0; j0 < rows; ++j0) {
        for (int i0 = 0; i0 < cols; ++i0) {
            if (label(j0, i0) >= 0 || g.counts(j0, i0) < 0) continue;
            MapRegion region;
            region.count = g.counts(j0, i0);
            const int id = static_cast<int>(regions.size());
            stack.assign(1, {j0, i0});
            label(j0, i0) = id;
            while (!stack.empty()) {
                const auto [j, i] = stack.back();
                stack.pop_back();
                ++region.nodes;
                region.parameter1_centroid += g.parameter1_values[static_cast<std::size_t>(i)];
                region.parameter2_centroid += g.parameter2_values[static_cast<std::size_t>(j)];
                const int nj[4] = {j - 1, j + 1, j, j}, ni[4] = {i, i, i - 1, i + 1};
                for (int q = 0; q < 4; ++q) {
                    if (nj[q] < 0 || nj[q] >= rows || ni[q] < 0 || ni[q] >= cols) continue;
                    if (label(nj[q], ni[q]) >= 0 || g.counts(nj[q], ni[q]) != region.count) continue;
                    label(nj[q], ni[q]) = id;
                    stack.push_back({nj[q], ni[q]});
                }
            }
            region.parameter1_centroid /= region.nodes;
            region.parameter2_centroid /= region.nodes;
            regions.push_back(region);
        }
    }
    return regions;
}

namespace {

/// Proper intersection of segments ab and cd in the plane.
bool segmentsCross(double ax, double ay, double bx, double by, double cx, double cy, double dx,
                   double dy) {
    const auto orient = [](double px, double py, double qx, double qy, double rx, double ry) {
        return (qx - px) * (ry - py) - (qy - py) * (rx - px);
    };
    const double o1 = orient(ax, ay, bx, by, cx, cy), o2 = orient(ax, ay, bx, by, dx, dy);
    const double o3 = orient(cx, cy, dx, dy, ax, ay), o4 = orient(cx, cy, dx, dy, bx, by);
    return (o1 * o2 <= 0.0) && (o3 * o4 <= 0.0);
}

}  // namespace

void crossCheckCurves(CatastropheMap& map) {
    const CountGrid& g = map.grid;
    map.count_changes = 0;
    map.count_changes_on_folds = 0;
    const auto& x = g.parameter1_values;
    const auto& y = g.parameter2_values;
    auto crossedByFold = [&](double ax, double ay, double bx, double by) {
        for (const SurfaceCurve& c : map.curves) {
            if (c.type != continuation::SpecialPointType::LP) continue;
            for (std::size_t k = 0; k + 1 < c.points.size(); ++k)
                if (segmentsCross(ax, ay, bx, by, c.points[k].parameter1, c.points[k].parameter2,
                                  c.points[k + 1].parameter1, c.points[k + 1].parameter2))
                    return true;
        }
        return false;
    };
    for (Eigen::Index j = 0; j < g.counts.rows(); ++j) {
        for (Eigen::Index i = 0; i < g.counts.cols(); ++i) {
            const std::size_t ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
            if (i + 1 < g.counts.cols() && g.counts(j, i) >= 0 && g.counts(j, i + 1) >= 0 &&
                g.counts(j, i) != g.counts(j, i + 1)) {
                ++map.count_changes;
                if (crossedByFold(x[ui], y[uj], x[ui + 1], y[uj])) ++map.count_changes_on_folds;
            }
            if (j + 1 < g.counts.rows() && g.counts(j, i) >= 0 && g.counts(j + 1, i) >= 0 &&
                g.counts(j, i) != g.counts(j + 1, i)) {
                ++map.count_changes;
                if (crossedByFold(x[ui], y[uj], x[ui], y[uj + 1])) ++map.count_changes_on_folds;
            }
        }
    }
}

CatastropheMap makeCatastropheMap(std::string system_name, CountGrid grid, std::vector<SurfaceCurve> curves) {
    CatastropheMap map;
    map.system_name = std::move(system_name);
    map.grid = std::move(grid);
    map.regions = labelRegions(map.grid);
    map.curves = std::move(curves);
    crossCheckCurves(map);
    return map;
}

}  // namespace spinscape::core::analysis
