#pragma once
// One-dimensional building blocks of the table interpolants: the node slopes that turn
// tabulated data into a piecewise cubic Hermite curve. The same Hermite form represents
// the natural cubic spline (BACTM ch. VI-B) and the monotone Fritsch-Carlson scheme.

#include <optional>
#include <string_view>
#include <vector>

namespace spinscape::core {

/// How a table is interpolated between its nodes.
enum class Interpolation {
    Linear,    ///< piecewise (multi)linear, as Warley app. D subroutine GYRATES (C0)
    Spline,    ///< natural cubic spline / tensor-product natural bicubic (C2 / C1 across cells)
    Monotone,  ///< Fritsch-Carlson piecewise cubic Hermite (PCHIP), C1, no overshoot
};

/// "linear", "spline", "monotone" -> the enum; anything else -> nullopt.
std::optional<Interpolation> parseInterpolation(std::string_view text);
/// The file spelling of an interpolation.
std::string_view interpolationName(Interpolation interpolation);

/// Slopes dy/dx at the nodes of the natural cubic spline through (x, y) (second derivative
/// zero at both ends). Precondition: x strictly increasing, x.size() == y.size() >= 2.
/// With these slopes the cubic Hermite interpolant is exactly the natural spline.
std::vector<double> naturalSplineSlopes(const std::vector<double>& x, const std::vector<double>& y);

/// Fritsch-Carlson (1980) monotone slopes with the weighted harmonic mean of Fritsch and
/// Butland (1984) for unequal spacing and the shape-preserving three-point end formula
/// (Moler, "Numerical Computing with MATLAB", pchip). A local extremum or a flat segment in
/// the data gets slope 0, so the interpolant never overshoots the data between nodes.
std::vector<double> monotoneSlopes(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace spinscape::core
