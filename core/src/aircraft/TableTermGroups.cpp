#include "spinscape/core/aircraft/TableTermGroups.h"

namespace spinscape::core {

void TableTermGroup::pack(const std::vector<const Table*>& members) {
    const size_t stride = dimension == 1 ? 4 : 16;
    const int n0 = static_cast<int>(members.front()->axis(0).nodes.size()) - 1;
    n1_cells = dimension == 1 ? 1 : static_cast<int>(members.front()->axis(1).nodes.size()) - 1;
    packed.assign(static_cast<size_t>(n0) * static_cast<size_t>(n1_cells) * members.size() * stride, 0.0);
    double* out = packed.data();
    for (int i = 0; i < n0; ++i)
        for (int j = 0; j < n1_cells; ++j)
            for (const Table* t : members) {
                const double* c = t->cellCoefficients(i, j);
                for (size_t k = 0; k < stride; ++k) *out++ = c[k];
            }
}

void TableTermGroup::evaluate(const TableCell* cells, double* values, double* d_values) const {
    const size_t count = terms.size();
    const TableCell& a = cells[0];
    const double s = a.offset;
    if (dimension == 1) {
        const double* k = packed.data() + static_cast<size_t>(a.index) * count * 4;
        for (size_t m = 0; m < count; ++m, k += 4) {
            values[m] = k[0] + s * (k[1] + s * (k[2] + s * k[3]));
            if (d_values) {
                d_values[2 * m] = a.clamped ? 0.0 : k[1] + s * (2.0 * k[2] + 3.0 * s * k[3]);
                d_values[2 * m + 1] = 0.0;
            }
        }
        return;
    }
    const TableCell& b = cells[1];
    const double t = b.offset;
    const double* k = packed.data() +
                      static_cast<size_t>(a.index * n1_cells + b.index) * count * 16;
    for (size_t m = 0; m < count; ++m, k += 16) {
        // Rows in t first (Horner), then the polynomial in s: as Table::evaluateSlice.
        double p[4], dp[4];
        for (int r = 0; r < 4; ++r) {
            const double* c = k + 4 * r;
            p[r] = c[0] + t * (c[1] + t * (c[2] + t * c[3]));
            dp[r] = c[1] + t * (2.0 * c[2] + 3.0 * t * c[3]);
        }
        values[m] = p[0] + s * (p[1] + s * (p[2] + s * p[3]));
        if (d_values) {
            d_values[2 * m] = a.clamped ? 0.0 : p[1] + s * (2.0 * p[2] + 3.0 * s * p[3]);
            d_values[2 * m + 1] = b.clamped ? 0.0 : dp[0] + s * (dp[1] + s * (dp[2] + s * dp[3]));
        }
    }
}

void TableTermGroup::accumulate(const TableCell* cells, const double* factors, double* C) const {
    // Members are sorted by coefficient: each coefficient's run is summed in a register and
    // stored once (a store per term would chain every add through memory).
    const size_t count = terms.size();
    const double s = cells[0].offset;
    const size_t cell = dimension == 1 ? static_cast<size_t>(cells[0].index)
                                       : static_cast<size_t>(cells[0].index * n1_cells + cells[1].index);
    const size_t stride = dimension == 1 ? 4 : 16;
    const double* k = packed.data() + cell * count * stride;
    const double t = dimension == 1 ? 0.0 : cells[1].offset;
    double sum = 0.0;
    for (size_t m = 0; m < count; ++m, k += stride) {
        double v;
        if (dimension == 1) {
            v = k[0] + s * (k[1] + s * (k[2] + s * k[3]));
        } else {
            double p[4];
            for (int r = 0; r < 4; ++r) {
                const double* c = k + 4 * r;
                p[r] = c[0] + t * (c[1] + t * (c[2] + t * c[3]));
            }
            v = p[0] + s * (p[1] + s * (p[2] + s * p[3]));
        }
        sum += scale[m] * factors[factor[m]] * v;
        if (m + 1 == count || coefficient[m + 1] != coefficient[m]) {
            C[coefficient[m]] += sum;
            sum = 0.0;
        }
    }
}

}  // namespace spinscape::core
