#pragma once
// The hot path of the table aerodynamic model in a time simulation: terms whose tables are
// 1-D or 2-D over the same axes (Warley's F-111A build-up is 18 tables of alpha and 4 of
// alpha and beta) are evaluated together, with their cell polynomials interleaved cell by
// cell, so the cell is found once and one tight loop runs over the tables.

#include <array>
#include <vector>

#include "spinscape/core/aircraft/Table.h"

namespace spinscape::core {

struct TableTermGroup {
    static constexpr size_t kMaxTerms = 32;  ///< a longer list is split into groups
    int dimension = 1;                    ///< 1 or 2
    std::array<int, 2> axis_ids{-1, -1};  ///< the model's shared-axis index per dimension
    std::vector<int> terms;               ///< indices into the model's terms, one per member
    std::vector<int> coefficient, factor;  ///< of each member's term (0..5, TermFactor)
    std::vector<double> scale;
    int n1_cells = 1;                     ///< cells along the second axis (2-D)
    std::vector<double> packed;           ///< [cell][member][4 or 16] polynomial coefficients

    /// Packs the cells of tables[k] for k in members (all of this group's dimension and
    /// axes, so they have the same cells).
    void pack(const std::vector<const Table*>& members);
    /// values[m] of member m at the located cells and, if d_values is not null, the
    /// derivatives d_values[2 m + k] along axis k (0 where the argument was clamped).
    void evaluate(const TableCell* cells, double* values, double* d_values) const;
    /// C[coefficient[m]] += scale[m] * value_m * factors[factor[m]] over the members: the
    /// whole contribution of the group when no gradient is wanted.
    void accumulate(const TableCell* cells, const double* factors, double* C) const;
};

}  // namespace spinscape::core
