#pragma once
// The generic linear-derivative aerodynamic model: each body-axis coefficient is a constant
// plus constant derivatives times alpha, beta, the rates and the controls (the form of
// ALFLEX Table 1 and of a classical stability-derivative model).

#include <Eigen/Core>
#include <string>

#include "spinscape/core/aircraft/AircraftData.h"

namespace spinscape::core {

/// How the rate derivatives are scaled.
enum class RateScaling {
    Nondimensional,  ///< C_lp multiplies p b/(2V), C_mq multiplies q cbar/(2V) (Warley, Jahnke)
    RadPerSecond,    ///< C_lp multiplies p in rad/s directly (ALFLEX Table 1 as printed)
};

/// Linear-derivative variables, the columns of LinearDerivativeAerodynamics::derivatives.
enum LinearVariable : int {
    kLinAlpha = 0,
    kLinBeta,
    kLinP,
    kLinQ,
    kLinR,
    kLinAlphaDot,
    kLinDeltaE,
    kLinDeltaA,
    kLinDeltaR,
    kLinVariableCount
};

/// C = C0 + D * (alpha - alpha_ref, beta, p~, q~, r~, alphadot~, delta_e - delta_e_ref,
/// delta_a, delta_r), rows (Cx, Cy, Cz, Cl, Cm, Cn); derivatives per rad (and per scaled
/// rate). Exact gradients. Never outside a table, so flags() is always clear.
class LinearDerivativeAerodynamics final : public AerodynamicModel {
public:
    Eigen::Matrix<double, 6, 1> C0 = Eigen::Matrix<double, 6, 1>::Zero();
    Eigen::Matrix<double, 6, kLinVariableCount> derivatives =
        Eigen::Matrix<double, 6, kLinVariableCount>::Zero();
    double alpha_ref_rad = 0.0;
    double delta_e_ref_rad = 0.0;
    RateScaling rate_scaling = RateScaling::Nondimensional;

    AeroCoefficients coefficients(const AeroState& s, const Controls& u,
                                  const ReferenceGeometry& g) const override;
    AeroCoefficients coefficientsWithGradient(const AeroState& s, const Controls& u,
                                              const ReferenceGeometry& g,
                                              AeroCoefficientGradient& grad) const override;
    bool hasExactGradient() const override { return true; }
    EvaluationFlags flags(const AeroState&, const Controls&) const override { return {}; }

    /// Row index of a coefficient name ("Cx".."Cn") and column of a variable name
    /// ("alpha", "beta", "p", "q", "r", "alphadot", "delta_e", "delta_a", "delta_r");
    /// -1 when unknown.
    static int coefficientIndex(const std::string& name);
    static int variableIndex(const std::string& name);

    /// True when the model is exactly mirror-symmetric: Cy, Cl, Cn odd and Cx, Cz, Cm even
    /// in (beta, p, r, delta_a, delta_r).
    bool isLaterallySymmetric() const;
};

}  // namespace spinscape::core
