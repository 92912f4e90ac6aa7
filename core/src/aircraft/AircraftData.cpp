#include "spinscape/core/aircraft/AircraftData.h"

#include <array>

namespace spinscape::core {

namespace {

/// Pointer to the state or control entry that AeroVariable k denotes.
double* variableSlot(AeroState& s, Controls& u, int k) {
    switch (k) {
        case kAeroAlpha: return &s.alpha_rad;
        case kAeroBeta: return &s.beta_rad;
        case kAeroP: return &s.p_radps;
        case kAeroQ: return &s.q_radps;
        case kAeroR: return &s.r_radps;
        case kAeroV: return &s.V_mps;
        case kAeroAlphaDot: return &s.alpha_dot_radps;
        case kAeroDeltaE: return &u.delta_e_rad;
        case kAeroDeltaA: return &u.delta_a_rad;
        default: return &u.delta_r_rad;
    }
}

std::array<double, 6> asArray(const AeroCoefficients& c) {
    return {c.Cx, c.Cy, c.Cz, c.Cl, c.Cm, c.Cn};
}

}  // namespace

AeroCoefficients AerodynamicModel::coefficientsWithGradient(const AeroState& s, const Controls& u,
                                                            const ReferenceGeometry& g,
                                                            AeroCoefficientGradient& grad) const {
    AeroState sh = s;
    Controls uh = u;
    for (int k = 0; k < kAeroVariableCount; ++k) {
        double* slot = variableSlot(sh, uh, k);
        const double x0 = *slot;
        const double h = centralDifferenceStep(x0);
        *slot = x0 + h;
        const auto plus = asArray(coefficients(sh, uh, g));
        *slot = x0 - h;
        const auto minus = asArray(coefficients(sh, uh, g));
        *slot = x0;
        for (int i = 0; i < 6; ++i) grad.d(i, k) = (plus[i] - minus[i]) / (2.0 * h);
    }
    return coefficients(s, u, g);
}

double Atmosphere::densityGradient_kgpm4(double h_m) const {
    const double h = centralDifferenceStep(h_m) * 10.0;
    return (density_kgpm3(h_m + h) - density_kgpm3(h_m - h)) / (2.0 * h);
}

}  // namespace spinscape::core
