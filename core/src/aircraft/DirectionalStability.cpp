#include "spinscape/core/aircraft/DirectionalStability.h"

#include <cmath>

namespace spinscape::core {

DirectionalStabilityPoint directionalStability(const AerodynamicModel& aero, const ReferenceGeometry& geometry,
                                               const MassProperties& mass, double alpha_rad,
                                               const DirectionalStabilityOptions& options) {
    AeroState s;
    s.alpha_rad = alpha_rad;
    s.V_mps = options.V_mps;
    Controls u;
    AeroCoefficientGradient grad;
    aero.coefficientsWithGradient(s, u, geometry, grad);
    DirectionalStabilityPoint out;
    out.alpha_rad = alpha_rad;
    if (options.beta_step_rad > 0.0) {
        AeroState plus = s, minus = s;
        plus.beta_rad = options.beta_step_rad;
        minus.beta_rad = -options.beta_step_rad;
        const AeroCoefficients cp = aero.coefficients(plus, u, geometry);
        const AeroCoefficients cm = aero.coefficients(minus, u, geometry);
        out.Cn_beta = (cp.Cn - cm.Cn) / (2.0 * options.beta_step_rad);
        out.Cl_beta = (cp.Cl - cm.Cl) / (2.0 * options.beta_step_rad);
    } else {
        out.Cn_beta = grad.d(5, kAeroBeta);
        out.Cl_beta = grad.d(3, kAeroBeta);
    }
    out.Cn_delta_a = grad.d(5, kAeroDeltaA);
    out.Cl_delta_a = grad.d(3, kAeroDeltaA);
    // Warley eq. 20 (and list of symbols).
    out.Cn_beta_dyn = out.Cn_beta * std::cos(alpha_rad) - (mass.Iz_kgm2 / mass.Ix_kgm2) * out.Cl_beta * std::sin(alpha_rad);
    // Lateral control divergence parameter; undefined (NaN) where Cl_delta_a = 0.
    out.LCDP = out.Cl_delta_a != 0.0 ? out.Cn_beta - out.Cl_beta * out.Cn_delta_a / out.Cl_delta_a
                                     : std::nan("");
    return out;
}

namespace {

double pick(const DirectionalStabilityPoint& p, StabilityQuantity q) {
    switch (q) {
        case StabilityQuantity::CnBeta: return p.Cn_beta;
        case StabilityQuantity::ClBeta: return p.Cl_beta;
        case StabilityQuantity::CnBetaDyn: return p.Cn_beta_dyn;
        case StabilityQuantity::LCDP: return p.LCDP;
    }
    return 0.0;
}

}  // namespace

std::vector<StabilitySignChange> findStabilitySignChanges(const AerodynamicModel& aero,
                                                          const ReferenceGeometry& geometry,
                                                          const MassProperties& mass, StabilityQuantity quantity,
                                                          double alpha_lo_rad, double alpha_hi_rad,
                                                          double sample_step_rad,
                                                          const DirectionalStabilityOptions& options) {
    auto value = [&](double a) { return pick(directionalStability(aero, geometry, mass, a, options), quantity); };
    std::vector<StabilitySignChange> out;
    const int n = std::max(1, static_cast<int>(std::ceil((alpha_hi_rad - alpha_lo_rad) / sample_step_rad)));
    double a0 = alpha_lo_rad, f0 = value(a0);
    for (int i = 1; i <= n; ++i) {
        const double a1 = i == n ? alpha_hi_rad : alpha_lo_rad + i * sample_step_rad;
        const double f1 = value(a1);
        // An exact zero is skipped: the bracket then runs from the last non-zero sample, so
        // a touch without a sign change is not reported and a crossing is reported once.
        if (f1 == 0.0 || !std::isfinite(f1)) continue;
        if (std::isfinite(f0) && f0 != 0.0 && (f0 < 0.0) != (f1 < 0.0)) {
            double lo = a0, hi = a1;
            while (hi - lo > 1e-10) {
                const double mid = 0.5 * (lo + hi);
                const double fm = value(mid);
                if (fm == 0.0) {
                    lo = hi = mid;
                } else if ((fm < 0.0) == (f0 < 0.0)) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            out.push_back({0.5 * (lo + hi), f0 < 0.0 ? +1 : -1});
        }
        a0 = a1;
        f0 = f1;
    }
    return out;
}

}  // namespace spinscape::core
