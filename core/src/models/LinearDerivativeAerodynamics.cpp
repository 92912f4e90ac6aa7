#include "spinscape/core/models/LinearDerivativeAerodynamics.h"

#include <array>

namespace spinscape::core {

namespace {
// Scale factors of the rate columns: b/(2V) for p, r; cbar/(2V) for q, alphadot.
std::array<double, kLinVariableCount> rateScales(RateScaling scaling, const ReferenceGeometry& g,
                                                 double V) {
    std::array<double, kLinVariableCount> k{};
    k.fill(1.0);
    if (scaling == RateScaling::Nondimensional) {
        k[kLinP] = k[kLinR] = g.b_m / (2.0 * V);
        k[kLinQ] = k[kLinAlphaDot] = g.cbar_m / (2.0 * V);
    }
    return k;
}

AeroCoefficients fromVector(const Eigen::Matrix<double, 6, 1>& v) {
    return {v[0], v[1], v[2], v[3], v[4], v[5]};
}
}  // namespace

AeroCoefficients LinearDerivativeAerodynamics::coefficients(const AeroState& s, const Controls& u,
                                                            const ReferenceGeometry& g) const {
    AeroCoefficientGradient grad;
    return coefficientsWithGradient(s, u, g, grad);
}

AeroCoefficients LinearDerivativeAerodynamics::coefficientsWithGradient(
    const AeroState& s, const Controls& u, const ReferenceGeometry& g,
    AeroCoefficientGradient& grad) const {
    auto& J = grad.d;
    const auto k = rateScales(rate_scaling, g, s.V_mps);
    Eigen::Matrix<double, kLinVariableCount, 1> z;
    z << s.alpha_rad - alpha_ref_rad, s.beta_rad, s.p_radps * k[kLinP], s.q_radps * k[kLinQ],
        s.r_radps * k[kLinR], s.alpha_dot_radps * k[kLinAlphaDot], u.delta_e_rad - delta_e_ref_rad,
        u.delta_a_rad, u.delta_r_rad;
    J.setZero();
    J.col(kAeroAlpha) = derivatives.col(kLinAlpha);
    J.col(kAeroBeta) = derivatives.col(kLinBeta);
    J.col(kAeroP) = derivatives.col(kLinP) * k[kLinP];
    J.col(kAeroQ) = derivatives.col(kLinQ) * k[kLinQ];
    J.col(kAeroR) = derivatives.col(kLinR) * k[kLinR];
    J.col(kAeroAlphaDot) = derivatives.col(kLinAlphaDot) * k[kLinAlphaDot];
    J.col(kAeroDeltaE) = derivatives.col(kLinDeltaE);
    J.col(kAeroDeltaA) = derivatives.col(kLinDeltaA);
    J.col(kAeroDeltaR) = derivatives.col(kLinDeltaR);
    if (rate_scaling == RateScaling::Nondimensional) {
        // d(p b/2V)/dV = -p b/(2V^2): the scaled rates fall with speed.
        const double V = s.V_mps;
        J.col(kAeroV) = -(derivatives.col(kLinP) * z[kLinP] + derivatives.col(kLinQ) * z[kLinQ] +
                          derivatives.col(kLinR) * z[kLinR] +
                          derivatives.col(kLinAlphaDot) * z[kLinAlphaDot]) / V;
    }
    return fromVector(C0 + derivatives * z);
}

int LinearDerivativeAerodynamics::coefficientIndex(const std::string& name) {
    static const std::array<const char*, 6> names{"Cx", "Cy", "Cz", "Cl", "Cm", "Cn"};
    for (int i = 0; i < 6; ++i)
        if (name == names[static_cast<size_t>(i)]) return i;
    return -1;
}

int LinearDerivativeAerodynamics::variableIndex(const std::string& name) {
    static const std::array<const char*, kLinVariableCount> names{
        "alpha", "beta", "p", "q", "r", "alphadot", "delta_e", "delta_a", "delta_r"};
    for (int i = 0; i < kLinVariableCount; ++i)
        if (name == names[static_cast<size_t>(i)]) return i;
    return -1;
}

bool LinearDerivativeAerodynamics::isLaterallySymmetric() const {
    // Longitudinal rows (Cx, Cz, Cm) must not depend on the odd variables, lateral rows
    // (Cy, Cl, Cn) not on the even ones nor have a constant.
    const std::array<int, 5> odd{kLinBeta, kLinP, kLinR, kLinDeltaA, kLinDeltaR};
    const std::array<int, 4> even{kLinAlpha, kLinQ, kLinAlphaDot, kLinDeltaE};
    for (int row : {0, 2, 4})
        for (int c : odd)
            if (derivatives(row, c) != 0.0) return false;
    for (int row : {1, 3, 5}) {
        if (C0[row] != 0.0) return false;
        for (int c : even)
            if (derivatives(row, c) != 0.0) return false;
    }
    return true;
}

}  // namespace spinscape::core
