#include "spinscape/core/cycles/Floquet.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace spinscape::core::cycles {

namespace {
bool isReal(const std::complex<double>& mu) {
    return std::abs(mu.imag()) <= kRealMultiplierTolerance * (1.0 + std::abs(mu));
}

FloquetAnalysis classify(const Eigen::VectorXcd& values) {
    FloquetAnalysis out;
    const Eigen::Index n = values.size();
    out.multipliers.resize(n);
    if (n == 0) return out;
    Eigen::Index trivial = 0;
    for (Eigen::Index i = 1; i < n; ++i) {
        if (std::abs(values[i] - 1.0) < std::abs(values[trivial] - 1.0)) trivial = i;
    }
    std::vector<Eigen::Index> order;
    for (Eigen::Index i = 0; i < n; ++i) {
        if (i != trivial) order.push_back(i);
    }
    std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
        return std::abs(values[a]) > std::abs(values[b]);
    });
    out.multipliers[0] = values[trivial];
    out.trivial_error = std::abs(values[trivial] - 1.0);
    out.pd_test = 1.0;
    out.ns_test = 1.0;
    int real_out = 0, pairs_out = 0;
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::complex<double> mu = values[order[k]];
        out.multipliers[static_cast<Eigen::Index>(k) + 1] = mu;
        if (isReal(mu)) {
            out.pd_test *= mu.real() + 1.0;
            if (mu.real() < -1.0) ++out.n_real_below_minus_one;
            if (std::abs(mu.real()) > 1.0) ++real_out;
        } else if (mu.imag() > 0.0) {
            // Each pair once: (mu + 1)(conj mu + 1) = |mu + 1|^2 > 0 leaves pd_test's sign.
            out.ns_test *= std::norm(mu) - 1.0;
            if (std::abs(mu) > 1.0) ++pairs_out;
        }
    }
    out.stability.n_unstable_real = real_out;
    out.stability.n_unstable_complex = pairs_out;
    out.stability.label = real_out + pairs_out == 0
                              ? "S"
                              : std::string(static_cast<std::size_t>(real_out), 'U') +
                                    std::string(static_cast<std::size_t>(pairs_out), 'L');
    return out;
}
}  // namespace

FloquetAnalysis analyseMonodromy(const Matrix& monodromy) {
    if (!monodromy.allFinite() || monodromy.size() == 0) {
        FloquetAnalysis bad;
        bad.multipliers = Eigen::VectorXcd::Constant(monodromy.rows(), NAN);
        bad.trivial_error = NAN;
        bad.stability.label = "";
        return bad;
    }
    Eigen::EigenSolver<Matrix> solver(monodromy, false);
    return classify(solver.eigenvalues());
}

FloquetAnalysis analyseEquilibrium(const Eigen::VectorXcd& eigenvalues, double period) {
    Eigen::VectorXcd mu(eigenvalues.size());
    for (Eigen::Index i = 0; i < mu.size(); ++i) mu[i] = std::exp(period * eigenvalues[i]);
    return classify(mu);
}

}  // namespace spinscape::core::cycles
