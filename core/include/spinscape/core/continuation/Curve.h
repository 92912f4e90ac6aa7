#pragma once
// Two-parameter continuation of fold (LP) and Hopf (HB) points: problem, point rows and the
// resulting curve with its codimension-two points (CP, BT, GH, ZH).

#include <array>
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/continuation/Branch.h"
#include "spinscape/core/continuation/ContinuationOptions.h"
#include "spinscape/core/continuation/SpecialPoint.h"

namespace spinscape::core::continuation {

enum class CurveType {
    /// Minimally augmented fold system (Govaerts; MatCont): f = 0, g = 0 where
    /// [F b; c^T 0][v; g] = [0; 1]. The seeds' f = 0, det F = 0 (BACTM eq. 5.10) in regular form.
    Fold,
    /// Standard augmented Hopf system (Kuznetsov sec. 10.2.2): f = 0, (F^2 + kappa I) v = 0,
    /// <v, v0> = 1, <F v, v0> = 0 with kappa = omega^2; continues through BT into neutral
    /// saddles (kappa < 0), which are reported but are not Hopf points.
    Hopf,
};
std::string_view toString(CurveType type);

struct CurveProblem {
    std::shared_ptr<const DynamicalSystem> system;
    CurveType type = CurveType::Fold;
    std::array<Eigen::Index, 2> free_parameters{0, 1};
    Vector parameters;   ///< all parameters, internal units (free ones hold the start)
    Vector start_state;  ///< near a fold / Hopf point of the first free parameter
    std::array<double, 2> parameter_min{-std::numeric_limits<double>::infinity(),
                                        -std::numeric_limits<double>::infinity()};
    std::array<double, 2> parameter_max{std::numeric_limits<double>::infinity(),
                                        std::numeric_limits<double>::infinity()};
    Vector state_min, state_max;  ///< empty: the system's variable ranges

    /// Throws InputError for missing system, bad sizes/indices, equal free parameters, NaN.
    void validate() const;
};

/// Curve problem from a located LP (Fold) or HB (Hopf) of a branch, freeing one more parameter.
/// Throws InputError if the point is not LP/HB or the parameter equals the branch's.
CurveProblem curveProblemFrom(const Branch& branch, std::shared_ptr<const DynamicalSystem> system,
                              const SpecialPoint& point, Eigen::Index second_parameter);

struct CurvePoint {
    Vector state;
    std::array<double, 2> parameters{0.0, 0.0};  ///< the two free parameters
    double arclength = 0.0;
    /// Hopf curves: kappa = omega^2 (negative on a neutral-saddle segment); fold curves: 0.
    double kappa = 0.0;
    double frequency = std::numeric_limits<double>::quiet_NaN();  ///< sqrt(kappa) if > 0
    double lyapunov = std::numeric_limits<double>::quiet_NaN();   ///< Hopf: l1
    double fold_coefficient = std::numeric_limits<double>::quiet_NaN();  ///< Fold: a
    Stability stability;
    Eigen::VectorXcd eigenvalues;
    int newton_iterations = 0;
};

struct Curve {
    std::string system_name;
    CurveType type = CurveType::Fold;
    std::array<Eigen::Index, 2> free_parameters{0, 1};
    Vector parameters;
    Vector state_scale;
    std::array<double, 2> parameter_scale{1.0, 1.0};
    ContinuationOptions options;
    std::vector<CurvePoint> points;
    std::vector<SpecialPoint> special_points;  ///< CP, BT, GH, ZH, EP
    std::size_t start_index = 0;
    StopReason stop_forward = StopReason::None;
    StopReason stop_backward = StopReason::None;
    std::string stop_detail;

    Vector parametersAt(std::size_t i) const;
};

}  // namespace spinscape::core::continuation
