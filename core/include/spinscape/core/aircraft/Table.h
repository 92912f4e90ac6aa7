#pragma once
// A tabulated function of 1 to 3 variables with precomputed piecewise-polynomial cells
// (BACTM ch. VI-B: "the spline coefficients only need to be evaluated once").
//
// Interpolation in the first two axes is linear, natural (bi)cubic spline or monotone
// (Fritsch-Carlson) cubic Hermite; a third axis, if present, is always interpolated
// linearly between 2-D slices (BACTM used linear interpolation for its 3-variable tables).
// No extrapolation: arguments are clamped to the table edges, as BACTM ch. VI-B states
// ("no extrapolation was accomplished"), and the derivative with respect to a clamped
// argument is zero. (Warley's GYRATES clamps the cell index JA, JB but not the fraction
// DLOS, DBLOT, so beyond 90 deg alpha or 40 deg beta it extrapolates the edge cell
// linearly; we clamp, as issue 3 asks, and flag the state instead.)

#include <string>
#include <vector>

#include "spinscape/core/aircraft/Interpolation.h"

namespace spinscape::core {

/// One axis of a table: a variable name and strictly increasing nodes (internal units).
struct TableAxis {
    std::string variable;       ///< "alpha", "beta", "delta_e", "omega_hat", ...
    std::vector<double> nodes;  ///< at least 2, strictly increasing
};

/// Where an argument falls on one axis: the cell and the offset from its left node, after
/// clamping. Computed once per axis and shared by tables with identical axes.
struct TableCell {
    int index = 0;        ///< cell index along the axis (0 .. n-2)
    double offset = 0.0;  ///< x - node[index] after clamping
    bool clamped = false;
};

class Table {
public:
    /// values are ordered with the first axis slowest: value(i0, i1, i2) =
    /// values[(i0 * n1 + i1) * n2 + i2]. Throws InputError (message without file context)
    /// if an axis has fewer than 2 nodes or is not strictly increasing, if the value count
    /// does not match the axes, or if a value is not finite.
    Table(std::string name, std::vector<TableAxis> axes, std::vector<double> values,
          Interpolation interpolation);

    const std::string& name() const { return name_; }
    int dimension() const { return static_cast<int>(axes_.size()); }
    const TableAxis& axis(int k) const { return axes_[static_cast<size_t>(k)]; }
    Interpolation interpolation() const { return interpolation_; }
    /// The tabulated value at node indices (i0, i1, i2); unused indices are ignored.
    double node(int i0, int i1 = 0, int i2 = 0) const;

    /// Interpolated value at x[0..dimension()-1] (internal units), clamped to the edges.
    double evaluate(const double* x) const;
    /// Value and partial derivatives grad[k] = d value / d x[k] (0 where x[k] is clamped).
    double evaluateWithGradient(const double* x, double* grad) const;
    /// Index of the first axis whose argument lies outside the nodes, or -1.
    int outsideAxis(const double* x) const;
    /// The cell of argument x on axis k (clamped); evaluateAt(cells) with one cell per axis
    /// equals evaluateWithGradient(x). Lets a model locate shared axes once per call.
    TableCell locate(int axis, double x) const;
    double evaluateAt(const TableCell* cells, double* grad) const;
    /// The polynomial of cell (i0, i1) of the first 2-D slice: 4 coefficients for a 1-D
    /// table (value = sum_m c[m] s^m), 16 for a 2-D one (value = sum_mn c[4m + n] s^m t^n),
    /// s and t the offsets of TableCell. Lets a model pack the cells of tables that share
    /// their axes (TableTermGroups). Precondition: dimension() <= 2, indices in range.
    const double* cellCoefficients(int i0, int i1 = 0) const {
        return cells_.data() + static_cast<size_t>(cell_stride_) *
                                   static_cast<size_t>(axes_.size() == 1 ? i0 : i0 * n1_cells_ + i1);
    }
    /// True if axis k of this table and axis j of other have the same nodes.
    bool sameAxis(int k, const Table& other, int j) const {
        return axes_[static_cast<size_t>(k)].nodes == other.axes_[static_cast<size_t>(j)].nodes;
    }

private:
    struct AxisLookup {
        double lo = 0.0, hi = 0.0, inv_step = 0.0;
        bool uniform = false;
    };
    using Cell = TableCell;
    void buildCells();
    void buildSlice1D(const std::vector<double>& y, double* out) const;
    void buildSlice2D(const std::vector<double>& f, double* out) const;
    double evaluateSlice(int slice, const Cell* c, double* g) const;

    std::string name_;
    std::vector<TableAxis> axes_;
    std::vector<AxisLookup> lookup_;
    std::vector<double> values_;
    Interpolation interpolation_;
    int n1_cells_ = 1;      ///< cells along axis 1 (row stride of a 2-D slice)
    int cell_stride_ = 0;   ///< doubles per cell: 4 (1-D) or 16 (2-D)
    int slice_stride_ = 0;  ///< doubles per 2-D slice
    std::vector<double> cells_;
};

}  // namespace spinscape::core
