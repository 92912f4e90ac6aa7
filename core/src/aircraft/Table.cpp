#include "spinscape/core/aircraft/Table.h"

#include <algorithm>
#include <cmath>

#include "spinscape/core/Error.h"

namespace spinscape::core {

namespace {

/// Hermite basis matrix: p(u) = sum_m (M [f0 f1 h*d0 h*d1]^T)_m u^m on u in [0, 1].
constexpr double kHermite[4][4] = {{1, 0, 0, 0}, {0, 0, 1, 0}, {-3, 3, -2, -1}, {2, -2, 1, 1}};

/// Slopes along one grid line of the chosen interpolation (linear has none).
std::vector<double> lineSlopes(Interpolation interpolation, const std::vector<double>& x,
                               const std::vector<double>& y) {
    return interpolation == Interpolation::Spline ? naturalSplineSlopes(x, y) : monotoneSlopes(x, y);
}

}  // namespace

Table::Table(std::string name, std::vector<TableAxis> axes, std::vector<double> values,
             Interpolation interpolation)
    : name_(std::move(name)), axes_(std::move(axes)), values_(std::move(values)),
      interpolation_(interpolation) {
    if (axes_.empty() || axes_.size() > 3) throw InputError("a table needs 1 to 3 axes");
    size_t count = 1;
    for (const TableAxis& a : axes_) {
        if (a.nodes.size() < 2) throw InputError("axis " + a.variable + " needs at least 2 nodes");
        for (size_t i = 0; i < a.nodes.size(); ++i) {
            if (!std::isfinite(a.nodes[i])) throw InputError("axis " + a.variable + " has a non-finite node");
            if (i > 0 && !(a.nodes[i] > a.nodes[i - 1])) {
                throw InputError("axis " + a.variable + " is not strictly increasing at node " +
                                 std::to_string(i + 1));
            }
        }
        count *= a.nodes.size();
        AxisLookup l;
        l.lo = a.nodes.front();
        l.hi = a.nodes.back();
        const double step = (l.hi - l.lo) / static_cast<double>(a.nodes.size() - 1);
        l.uniform = true;
        for (size_t i = 0; i + 1 < a.nodes.size(); ++i) {
            if (std::abs(a.nodes[i + 1] - a.nodes[i] - step) > 1e-9 * (l.hi - l.lo)) l.uniform = false;
        }
        l.inv_step = 1.0 / step;
        lookup_.push_back(l);
    }
    if (values_.size() != count) {
        throw InputError("table has " + std::to_string(values_.size()) + " values, its axes need " +
                         std::to_string(count));
    }
    for (double v : values_) {
        if (!std::isfinite(v)) throw InputError("table has a non-finite value");
    }
    buildCells();
}

double Table::node(int i0, int i1, int i2) const {
    const size_t n1 = axes_.size() > 1 ? axes_[1].nodes.size() : 1;
    const size_t n2 = axes_.size() > 2 ? axes_[2].nodes.size() : 1;
    return values_[(static_cast<size_t>(i0) * n1 + static_cast<size_t>(axes_.size() > 1 ? i1 : 0)) * n2 +
                   static_cast<size_t>(axes_.size() > 2 ? i2 : 0)];
}

void Table::buildCells() {
    const size_t n0 = axes_[0].nodes.size();
    if (axes_.size() == 1) {
        cell_stride_ = 4;
        slice_stride_ = static_cast<int>((n0 - 1) * 4);
        cells_.assign(static_cast<size_t>(slice_stride_), 0.0);
        buildSlice1D(values_, cells_.data());
        return;
    }
    const size_t n1 = axes_[1].nodes.size();
    const size_t n2 = axes_.size() > 2 ? axes_[2].nodes.size() : 1;
    cell_stride_ = 16;
    n1_cells_ = static_cast<int>(n1) - 1;
    slice_stride_ = static_cast<int>((n0 - 1) * (n1 - 1) * 16);
    cells_.assign(static_cast<size_t>(slice_stride_) * n2, 0.0);
    std::vector<double> slice(n0 * n1);
    for (size_t k = 0; k < n2; ++k) {
        for (size_t i = 0; i < n0 * n1; ++i) slice[i] = values_[i * n2 + k];
        buildSlice2D(slice, cells_.data() + k * static_cast<size_t>(slice_stride_));
    }
}

void Table::buildSlice1D(const std::vector<double>& y, double* out) const {
    const std::vector<double>& x = axes_[0].nodes;
    std::vector<double> d;
    if (interpolation_ != Interpolation::Linear) d = lineSlopes(interpolation_, x, y);
    for (size_t i = 0; i + 1 < x.size(); ++i) {
        const double h = x[i + 1] - x[i];
        const double delta = (y[i + 1] - y[i]) / h;
        double* c = out + 4 * i;
        c[0] = y[i];
        if (interpolation_ == Interpolation::Linear) {
            c[1] = delta;
            continue;
        }
        c[1] = d[i];
        c[2] = (3.0 * delta - 2.0 * d[i] - d[i + 1]) / h;
        c[3] = (d[i] + d[i + 1] - 2.0 * delta) / (h * h);
    }
}

void Table::buildSlice2D(const std::vector<double>& f, double* out) const {
    const std::vector<double>& x = axes_[0].nodes;
    const std::vector<double>& y = axes_[1].nodes;
    const size_t n0 = x.size(), n1 = y.size();
    // Nodal derivatives fx, fy and the twist fxy. For the tensor-product natural spline
    // they are exact: rows and columns of the surface are natural splines, and so is
    // d/dx along y. The monotone scheme uses zero twist, which keeps C1 (each cell edge
    // depends only on the data of its own two nodes) and the pchip curves on grid lines.
    std::vector<double> fx(n0 * n1, 0.0), fy(n0 * n1, 0.0), fxy(n0 * n1, 0.0);
    if (interpolation_ != Interpolation::Linear) {
        std::vector<double> line0(n0), line1(n1);
        for (size_t j = 0; j < n1; ++j) {
            for (size_t i = 0; i < n0; ++i) line0[i] = f[i * n1 + j];
            const auto s = lineSlopes(interpolation_, x, line0);
            for (size_t i = 0; i < n0; ++i) fx[i * n1 + j] = s[i];
        }
        for (size_t i = 0; i < n0; ++i) {
            for (size_t j = 0; j < n1; ++j) line1[j] = f[i * n1 + j];
            const auto s = lineSlopes(interpolation_, y, line1);
            for (size_t j = 0; j < n1; ++j) fy[i * n1 + j] = s[j];
            if (interpolation_ == Interpolation::Spline) {
                for (size_t j = 0; j < n1; ++j) line1[j] = fx[i * n1 + j];
                const auto t = naturalSplineSlopes(y, line1);
                for (size_t j = 0; j < n1; ++j) fxy[i * n1 + j] = t[j];
            }
        }
    }
    for (size_t i = 0; i + 1 < n0; ++i) {
        for (size_t j = 0; j + 1 < n1; ++j) {
            const double hx = x[i + 1] - x[i], hy = y[j + 1] - y[j];
            auto at = [&](const std::vector<double>& v, size_t a, size_t b) { return v[(i + a) * n1 + j + b]; };
            double A[4][4] = {};
            if (interpolation_ == Interpolation::Linear) {
                A[0][0] = at(f, 0, 0);
                A[1][0] = at(f, 1, 0) - at(f, 0, 0);
                A[0][1] = at(f, 0, 1) - at(f, 0, 0);
                A[1][1] = at(f, 1, 1) - at(f, 1, 0) - at(f, 0, 1) + at(f, 0, 0);
            } else {
                double F[4][4];
                for (size_t a = 0; a < 2; ++a) {
                    for (size_t b = 0; b < 2; ++b) {
                        F[a][b] = at(f, a, b);
                        F[a][b + 2] = hy * at(fy, a, b);
                        F[a + 2][b] = hx * at(fx, a, b);
                        F[a + 2][b + 2] = hx * hy * at(fxy, a, b);
                    }
                }
                double MF[4][4] = {};
                for (int m = 0; m < 4; ++m)
                    for (int k = 0; k < 4; ++k)
                        for (int l = 0; l < 4; ++l) MF[m][k] += kHermite[m][l] * F[l][k];
                for (int m = 0; m < 4; ++m)
                    for (int n = 0; n < 4; ++n)
                        for (int k = 0; k < 4; ++k) A[m][n] += MF[m][k] * kHermite[n][k];
            }
            double* c = out + 16 * (i * (n1 - 1) + j);
            for (int m = 0; m < 4; ++m)
                for (int n = 0; n < 4; ++n) c[4 * m + n] = A[m][n] / (std::pow(hx, m) * std::pow(hy, n));
        }
    }
}

Table::Cell Table::locate(int axis, double x) const {
    const AxisLookup& l = lookup_[static_cast<size_t>(axis)];
    const std::vector<double>& nodes = axes_[static_cast<size_t>(axis)].nodes;
    const int last = static_cast<int>(nodes.size()) - 2;
    Cell c{0, 0.0, false};
    if (std::isnan(x)) {
        c.offset = x;
        return c;
    }
    if (x < l.lo) {
        x = l.lo;
        c.clamped = true;
    } else if (x > l.hi) {
        x = l.hi;
        c.clamped = true;
    }
    int i;
    if (l.uniform) {
        i = static_cast<int>((x - l.lo) * l.inv_step);
    } else {
        i = static_cast<int>(std::upper_bound(nodes.begin(), nodes.end(), x) - nodes.begin()) - 1;
    }
    c.index = std::clamp(i, 0, last);
    c.offset = x - nodes[static_cast<size_t>(c.index)];
    return c;
}

double Table::evaluateSlice(int slice, const Cell* c, double* g) const {
    const double* base = cells_.data() + static_cast<size_t>(slice) * static_cast<size_t>(slice_stride_);
    const double s = c[0].offset;
    if (axes_.size() == 1) {
        const double* k = base + 4 * c[0].index;
        if (g) g[0] = c[0].clamped ? 0.0 : k[1] + s * (2.0 * k[2] + 3.0 * s * k[3]);
        return k[0] + s * (k[1] + s * (k[2] + s * k[3]));
    }
    const double* k = base + 16 * (c[0].index * n1_cells_ + c[1].index);
    const double t = c[1].offset;
    double p[4], dp[4];
    for (int m = 0; m < 4; ++m) {
        const double* r = k + 4 * m;
        p[m] = r[0] + t * (r[1] + t * (r[2] + t * r[3]));
        dp[m] = r[1] + t * (2.0 * r[2] + 3.0 * t * r[3]);
    }
    if (g) {
        g[0] = c[0].clamped ? 0.0 : p[1] + s * (2.0 * p[2] + 3.0 * s * p[3]);
        g[1] = c[1].clamped ? 0.0 : dp[0] + s * (dp[1] + s * (dp[2] + s * dp[3]));
    }
    return p[0] + s * (p[1] + s * (p[2] + s * p[3]));
}

double Table::evaluate(const double* x) const { return evaluateWithGradient(x, nullptr); }

double Table::evaluateWithGradient(const double* x, double* grad) const {
    Cell c[3];
    const int dim = dimension();
    for (int k = 0; k < dim; ++k) c[k] = locate(k, x[k]);
    return evaluateAt(c, grad);
}

double Table::evaluateAt(const TableCell* c, double* grad) const {
    if (axes_.size() < 3) return evaluateSlice(0, c, grad);
    // Third axis: linear between the neighbouring 2-D slices.
    const std::vector<double>& z = axes_[2].nodes;
    const double h = z[static_cast<size_t>(c[2].index) + 1] - z[static_cast<size_t>(c[2].index)];
    const double w = c[2].offset / h;
    double g0[2], g1[2];
    const double f0 = evaluateSlice(c[2].index, c, grad ? g0 : nullptr);
    const double f1 = evaluateSlice(c[2].index + 1, c, grad ? g1 : nullptr);
    if (grad) {
        grad[0] = (1.0 - w) * g0[0] + w * g1[0];
        grad[1] = (1.0 - w) * g0[1] + w * g1[1];
        grad[2] = c[2].clamped ? 0.0 : (f1 - f0) / h;
    }
    return (1.0 - w) * f0 + w * f1;
}

int Table::outsideAxis(const double* x) const {
    for (int k = 0; k < dimension(); ++k) {
        const AxisLookup& l = lookup_[static_cast<size_t>(k)];
        if (!(x[k] >= l.lo && x[k] <= l.hi)) return k;
    }
    return -1;
}

}  // namespace spinscape::core
