#include "spinscape/core/cycles/PeriodicOrbit.h"

#include <algorithm>
#include <cmath>

namespace spinscape::core::cycles {

Vector PeriodicOrbit::at(const CollocationBasis& basis, double t) const {
    t -= std::floor(t);
    const int n_int = ntst();
    const int m = basis.ncol();
    // Interval containing t (the last one for t = 1).
    const auto it = std::upper_bound(mesh.data(), mesh.data() + mesh.size(), t);
    int j = static_cast<int>(it - mesh.data()) - 1;
    j = std::clamp(j, 0, n_int - 1);
    const double s = (t - mesh[j]) / (mesh[j + 1] - mesh[j]);
    return nodes.middleCols(static_cast<Eigen::Index>(j) * m, m + 1) * basis.lagrangeAt(s);
}

Vector PeriodicOrbit::nodeTimes() const {
    const int m = ncol();
    Vector t(nodes.cols());
    for (int j = 0; j < ntst(); ++j) {
        for (int i = 0; i < m; ++i) t[j * m + i] = mesh[j] + (mesh[j + 1] - mesh[j]) * i / m;
    }
    t[t.size() - 1] = 1.0;
    return t;
}

PeriodicOrbit remesh(const PeriodicOrbit& orbit, const CollocationBasis& basis,
                     const Vector& new_mesh) {
    PeriodicOrbit out;
    out.mesh = new_mesh;
    out.period = orbit.period;
    out.parameter = orbit.parameter;
    const int m = basis.ncol();
    const int n_int = static_cast<int>(new_mesh.size()) - 1;
    out.nodes.resize(orbit.dimension(), static_cast<Eigen::Index>(n_int) * m + 1);
    for (int j = 0; j < n_int; ++j) {
        for (int i = 0; i < m; ++i) {
            const double t = new_mesh[j] + (new_mesh[j + 1] - new_mesh[j]) * i / m;
            out.nodes.col(j * m + i) = orbit.at(basis, t);
        }
    }
    // Keep the end exactly equal to the start, as the periodicity condition requires.
    out.nodes.col(out.nodes.cols() - 1) = orbit.nodes.col(orbit.nodes.cols() - 1);
    return out;
}

Vector uniformMesh(int ntst) {
    return Vector::LinSpaced(ntst + 1, 0.0, 1.0);
}

Vector adaptedMesh(const PeriodicOrbit& orbit, const CollocationBasis& basis,
                   const Vector& state_scale, int ntst) {
    const int n_int = orbit.ntst();
    const int m = basis.ncol();
    // NCOL-th derivative per interval (constant on the interval), in scaled states.
    Matrix dm(orbit.dimension(), n_int);
    for (int j = 0; j < n_int; ++j) {
        const double h = orbit.mesh[j + 1] - orbit.mesh[j];
        dm.col(j) = (orbit.nodes.middleCols(static_cast<Eigen::Index>(j) * m, m + 1) *
                     basis.highestDerivative())
                        .cwiseQuotient(state_scale) /
                    std::pow(h, m);
    }
    // (NCOL+1)-th derivative from the jumps, averaged onto each interval (periodic ends).
    Vector density(n_int);
    for (int j = 0; j < n_int; ++j) {
        const int prev = (j + n_int - 1) % n_int, next = (j + 1) % n_int;
        const double h = orbit.mesh[j + 1] - orbit.mesh[j];
        const double hp = orbit.mesh[prev + 1] - orbit.mesh[prev];
        const double hn = orbit.mesh[next + 1] - orbit.mesh[next];
        const double left = (dm.col(j) - dm.col(prev)).norm() / (0.5 * (h + hp));
        const double right = (dm.col(next) - dm.col(j)).norm() / (0.5 * (h + hn));
        density[j] = std::pow(0.5 * (left + right), 1.0 / (m + 1));
    }
    // A floor keeps intervals finite where the orbit is locally a polynomial.
    const double floor = 1e-3 * std::max(density.maxCoeff(), 1e-300);
    Vector cumulative(n_int + 1);
    cumulative[0] = 0.0;
    for (int j = 0; j < n_int; ++j) {
        cumulative[j + 1] =
            cumulative[j] + std::max(density[j], floor) * (orbit.mesh[j + 1] - orbit.mesh[j]);
    }
    if (!(cumulative[n_int] > 0.0) || !std::isfinite(cumulative[n_int])) return uniformMesh(ntst);
    Vector mesh(ntst + 1);
    mesh[0] = 0.0;
    mesh[ntst] = 1.0;
    int j = 0;
    for (int k = 1; k < ntst; ++k) {
        const double target = cumulative[n_int] * k / ntst;
        while (j < n_int - 1 && cumulative[j + 1] < target) ++j;
        const double frac = (target - cumulative[j]) / (cumulative[j + 1] - cumulative[j]);
        mesh[k] = orbit.mesh[j] + frac * (orbit.mesh[j + 1] - orbit.mesh[j]);
    }
    return mesh;
}

}  // namespace spinscape::core::cycles
