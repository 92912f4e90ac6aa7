#include "spinscape/core/aircraft/Interpolation.h"

#include <cmath>

namespace spinscape::core {

std::optional<Interpolation> parseInterpolation(std::string_view text) {
    if (text == "linear") return Interpolation::Linear;
    if (text == "spline") return Interpolation::Spline;
    if (text == "monotone") return Interpolation::Monotone;
    return std::nullopt;
}

std::string_view interpolationName(Interpolation interpolation) {
    switch (interpolation) {
        case Interpolation::Linear: return "linear";
        case Interpolation::Spline: return "spline";
        case Interpolation::Monotone: return "monotone";
    }
    return "linear";
}

std::vector<double> naturalSplineSlopes(const std::vector<double>& x, const std::vector<double>& y) {
    const size_t n = x.size();
    std::vector<double> slopes(n, 0.0);
    if (n < 2) return slopes;
    std::vector<double> h(n - 1), delta(n - 1);
    for (size_t i = 0; i + 1 < n; ++i) {
        h[i] = x[i + 1] - x[i];
        delta[i] = (y[i + 1] - y[i]) / h[i];
    }
    // Second derivatives M with M_0 = M_{n-1} = 0: the tridiagonal system
    // h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (delta_i - delta_{i-1}),
    // solved by the Thomas algorithm (diagonally dominant, no pivoting needed).
    std::vector<double> M(n, 0.0);
    if (n > 2) {
        const size_t m = n - 2;
        std::vector<double> diag(m), rhs(m);
        for (size_t k = 0; k < m; ++k) {
            diag[k] = 2.0 * (h[k] + h[k + 1]);
            rhs[k] = 6.0 * (delta[k + 1] - delta[k]);
        }
        for (size_t k = 1; k < m; ++k) {
            const double w = h[k] / diag[k - 1];
            diag[k] -= w * h[k];
            rhs[k] -= w * rhs[k - 1];
        }
        M[m] = rhs[m - 1] / diag[m - 1];
        for (size_t k = m - 1; k-- > 0;) M[k + 1] = (rhs[k] - h[k + 1] * M[k + 2]) / diag[k];
    }
    for (size_t i = 0; i + 1 < n; ++i) slopes[i] = delta[i] - h[i] * (2.0 * M[i] + M[i + 1]) / 6.0;
    slopes[n - 1] = delta[n - 2] + h[n - 2] * (M[n - 2] + 2.0 * M[n - 1]) / 6.0;
    return slopes;
}

namespace {

double sign(double v) { return (v > 0.0) - (v < 0.0); }

/// Shape-preserving three-point end slope (pchip end condition).
double endSlope(double h0, double h1, double d0, double d1) {
    double s = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if (sign(s) != sign(d0)) {
        s = 0.0;
    } else if (sign(d0) != sign(d1) && std::abs(s) > std::abs(3.0 * d0)) {
        s = 3.0 * d0;
    }
    return s;
}

}  // namespace

std::vector<double> monotoneSlopes(const std::vector<double>& x, const std::vector<double>& y) {
    const size_t n = x.size();
    std::vector<double> slopes(n, 0.0);
    if (n < 2) return slopes;
    std::vector<double> h(n - 1), delta(n - 1);
    for (size_t i = 0; i + 1 < n; ++i) {
        h[i] = x[i + 1] - x[i];
        delta[i] = (y[i + 1] - y[i]) / h[i];
    }
    if (n == 2) {
        slopes[0] = slopes[1] = delta[0];
        return slopes;
    }
    for (size_t k = 1; k + 1 < n; ++k) {
        if (delta[k - 1] * delta[k] <= 0.0) continue;  // extremum or flat: slope 0
        const double w1 = 2.0 * h[k] + h[k - 1];
        const double w2 = h[k] + 2.0 * h[k - 1];
        slopes[k] = (w1 + w2) / (w1 / delta[k - 1] + w2 / delta[k]);
    }
    slopes[0] = endSlope(h[0], h[1], delta[0], delta[1]);
    slopes[n - 1] = endSlope(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
    return slopes;
}

}  // namespace spinscape::core
