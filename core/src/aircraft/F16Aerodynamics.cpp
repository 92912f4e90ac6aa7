#include "spinscape/core/aircraft/F16Aerodynamics.h"

#include <cmath>

#include "spinscape/core/Error.h"
#include "spinscape/core/Variable.h"

namespace spinscape::core {

namespace {

// NASA TP-1538 / Stevens & Lewis build-up constants (per degree, as the README gives them).
constexpr double kD = kDegPerRad;
constexpr double kCyBeta = -0.02;       // per deg of beta
constexpr double kCyAil = 0.021 / 20.0;  // per deg of ail
constexpr double kCyRdr = 0.086 / 30.0;  // per deg of rdr
constexpr double kCzEl = -0.19 / 25.0;   // per deg of el
constexpr double kBetaNorm = 57.3;       // CZ0 (1 - (beta/57.3)^2), literally 57.3 as NASA

struct Row {  // value and gradient of one coefficient over the AeroVariable columns
    double v = 0.0;
    double d[kAeroVariableCount] = {};
};

}  // namespace

F16Aerodynamics::F16Aerodynamics(F16Tables tables, double xcg, double xcg_ref)
    : t_(std::move(tables)), xcg_(xcg), xcg_ref_(xcg_ref) {
    if (!t_.cx0 || !t_.cm0 || !t_.cz0 || !t_.cl0 || !t_.cn0 || !t_.dlda || !t_.dldr || !t_.dnda || !t_.dndr)
        throw InputError("F16Aerodynamics: a table is missing");
    for (const auto& d : t_.damping)
        if (!d) throw InputError("F16Aerodynamics: a damping table is missing");
    if (!std::isfinite(xcg) || !std::isfinite(xcg_ref)) throw InputError("F16Aerodynamics: xcg must be finite");
}

AeroCoefficients F16Aerodynamics::coefficients(const AeroState& s, const Controls& u, const ReferenceGeometry& g) const {
    return evaluate(s, u, g, nullptr);
}

AeroCoefficients F16Aerodynamics::coefficientsWithGradient(const AeroState& s, const Controls& u,
                                                           const ReferenceGeometry& g,
                                                           AeroCoefficientGradient& grad) const {
    return evaluate(s, u, g, &grad);
}

// The README's build-up (NASA TP-1538 as Stevens & Lewis sec. 2.6 / app. A): each
// coefficient with its partial derivatives by the chain rule through the tables.
AeroCoefficients F16Aerodynamics::evaluate(const AeroState& s, const Controls& u, const ReferenceGeometry& g,
                                           AeroCoefficientGradient* grad) const {
    const double a = s.alpha_rad, b = s.beta_rad, V = s.V_mps;
    const double p = s.p_radps, q = s.q_radps, r = s.r_radps;
    const double de = u.delta_e_rad;
    const double daN = u.delta_a_rad * kD / 20.0, drN = u.delta_r_rad * kD / 30.0;  // ail/20, rdr/30
    const double cq = g.cbar_m * q / (2.0 * V), b2v = g.b_m / (2.0 * V);
    const double sb = b > 0.0 ? 1.0 : (b < 0.0 ? -1.0 : 0.0);

    double gd[kF16DampingCount], dm[kF16DampingCount];
    for (int k = 0; k < kF16DampingCount; ++k) dm[k] = t_.damping[static_cast<size_t>(k)]->evaluateWithGradient(&a, &gd[k]);
    const double xade[2] = {a, de}, xab[2] = {a, std::abs(b)}, xb[2] = {a, b};
    double gcx[2], gcm[2], gcz, gcl[2], gcn[2], glda[2], gldr[2], gnda[2], gndr[2];
    const double cx0 = t_.cx0->evaluateWithGradient(xade, gcx);
    const double cm0 = t_.cm0->evaluateWithGradient(xade, gcm);
    const double cz0 = t_.cz0->evaluateWithGradient(&a, &gcz);
    const double cl0 = t_.cl0->evaluateWithGradient(xab, gcl);
    const double cn0 = t_.cn0->evaluateWithGradient(xab, gcn);
    const double lda = t_.dlda->evaluateWithGradient(xb, glda), ldr = t_.dldr->evaluateWithGradient(xb, gldr);
    const double nda = t_.dnda->evaluateWithGradient(xb, gnda), ndr = t_.dndr->evaluateWithGradient(xb, gndr);

    const double dq_cq = g.cbar_m / (2.0 * V), dV_cq = -cq / V, dV_b2v = -b2v / V;
    Row X, Y, Z, L, M, N;
    X.v = cx0 + cq * dm[kCXq];
    X.d[kAeroAlpha] = gcx[0] + cq * gd[kCXq];
    X.d[kAeroDeltaE] = gcx[1];
    X.d[kAeroQ] = dq_cq * dm[kCXq];
    X.d[kAeroV] = dV_cq * dm[kCXq];

    const double yd = dm[kCYr] * r + dm[kCYp] * p;
    Y.v = kCyBeta * b * kD + kCyAil * u.delta_a_rad * kD + kCyRdr * u.delta_r_rad * kD + b2v * yd;
    Y.d[kAeroAlpha] = b2v * (gd[kCYr] * r + gd[kCYp] * p);
    Y.d[kAeroBeta] = kCyBeta * kD;
    Y.d[kAeroDeltaA] = kCyAil * kD;
    Y.d[kAeroDeltaR] = kCyRdr * kD;
    Y.d[kAeroP] = b2v * dm[kCYp];
    Y.d[kAeroR] = b2v * dm[kCYr];
    Y.d[kAeroV] = dV_b2v * yd;

    const double bn = b * kD / kBetaNorm, bf = 1.0 - bn * bn;
    Z.v = cz0 * bf + kCzEl * de * kD + cq * dm[kCZq];
    Z.d[kAeroAlpha] = gcz * bf + cq * gd[kCZq];
    Z.d[kAeroBeta] = cz0 * (-2.0 * bn * kD / kBetaNorm);
    Z.d[kAeroDeltaE] = kCzEl * kD;
    Z.d[kAeroQ] = dq_cq * dm[kCZq];
    Z.d[kAeroV] = dV_cq * dm[kCZq];

    // sgn(beta) CL0(alpha, |beta|): d/dbeta = CL0_|beta| on both sides (odd extension).
    const double ld = dm[kClr] * r + dm[kClp] * p;
    L.v = sb * cl0 + lda * daN + ldr * drN + b2v * ld;
    L.d[kAeroAlpha] = sb * gcl[0] + glda[0] * daN + gldr[0] * drN + b2v * (gd[kClr] * r + gd[kClp] * p);
    L.d[kAeroBeta] = gcl[1] + glda[1] * daN + gldr[1] * drN;
    L.d[kAeroDeltaA] = lda * kD / 20.0;
    L.d[kAeroDeltaR] = ldr * kD / 30.0;
    L.d[kAeroP] = b2v * dm[kClp];
    L.d[kAeroR] = b2v * dm[kClr];
    L.d[kAeroV] = dV_b2v * ld;

    // Moment reference shift (xcgr - xcg) with the total CZ and CY (constants.json "damping").
    const double dx = xcg_ref_ - xcg_, dxn = dx * g.cbar_m / g.b_m;
    M.v = cm0 + cq * dm[kCmq] + Z.v * dx;
    M.d[kAeroAlpha] = gcm[0] + cq * gd[kCmq];
    M.d[kAeroDeltaE] = gcm[1];
    M.d[kAeroQ] = dq_cq * dm[kCmq];
    M.d[kAeroV] = dV_cq * dm[kCmq];

    const double nd = dm[kCnr] * r + dm[kCnp] * p;
    N.v = sb * cn0 + nda * daN + ndr * drN + b2v * nd - Y.v * dxn;
    N.d[kAeroAlpha] = sb * gcn[0] + gnda[0] * daN + gndr[0] * drN + b2v * (gd[kCnr] * r + gd[kCnp] * p);
    N.d[kAeroBeta] = gcn[1] + gnda[1] * daN + gndr[1] * drN;
    N.d[kAeroDeltaA] = nda * kD / 20.0;
    N.d[kAeroDeltaR] = ndr * kD / 30.0;
    N.d[kAeroP] = b2v * dm[kCnp];
    N.d[kAeroR] = b2v * dm[kCnr];
    N.d[kAeroV] = dV_b2v * nd;
    for (int j = 0; j < kAeroVariableCount; ++j) {
        M.d[j] += dx * Z.d[j];
        N.d[j] -= dxn * Y.d[j];
    }

    if (grad) {
        const Row* rows[6] = {&X, &Y, &Z, &L, &M, &N};
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < kAeroVariableCount; ++j) grad->d(i, j) = rows[i]->d[j];
    }
    return AeroCoefficients{X.v, Y.v, Z.v, L.v, M.v, N.v};
}

EvaluationFlags F16Aerodynamics::flags(const AeroState& s, const Controls& u) const {
    EvaluationFlags f;
    const double xade[2] = {s.alpha_rad, u.delta_e_rad}, xab[2] = {s.alpha_rad, std::abs(s.beta_rad)};
    const int ia = t_.cx0->outsideAxis(xade);
    const int ib = t_.cl0->outsideAxis(xab);
    if (ia < 0 && ib < 0) return f;
    f.outside_table = true;
    auto range = [](const Table& t, int k) {
        const auto& n = t.axis(k).nodes;
        return " outside [" + std::to_string(n.front() * kD) + ", " + std::to_string(n.back() * kD) + "] deg";
    };
    if (ia == 0) f.detail = "F-16 tables: alpha = " + std::to_string(s.alpha_rad * kD) + " deg" + range(*t_.cx0, 0);
    else if (ia == 1) f.detail = "F-16 tables: delta_e = " + std::to_string(u.delta_e_rad * kD) + " deg" + range(*t_.cx0, 1);
    if (ib == 1) {
        if (!f.detail.empty()) f.detail += "; ";
        f.detail += "F-16 tables: |beta| = " + std::to_string(std::abs(s.beta_rad) * kD) + " deg" + range(*t_.cl0, 1);
    } else if (ib == 0 && f.detail.empty()) {
        f.detail = "F-16 tables: alpha = " + std::to_string(s.alpha_rad * kD) + " deg" + range(*t_.cl0, 0);
    }
    return f;
}

}  // namespace spinscape::core
