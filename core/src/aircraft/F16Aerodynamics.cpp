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

namespace {

// Table values and their gradients at one (alpha, beta, delta_e), plus the rate factors.
struct Lookup {
    double dm[kF16DampingCount], gd[kF16DampingCount];
    double cx0, cm0, cz0, cl0, cn0, lda, ldr, nda, ndr;
    double gcx[2], gcm[2], gcz, gcl[2], gcn[2], glda[2], gldr[2], gnda[2], gndr[2];
    double cq, b2v, dq_cq, dV_cq, dV_b2v, sb;
};

Lookup lookUp(const F16Tables& t, const AeroState& s, const Controls& u, const ReferenceGeometry& g) {
    Lookup k;
    const double a = s.alpha_rad, b = s.beta_rad, V = s.V_mps;
    for (int i = 0; i < kF16DampingCount; ++i)
        k.dm[i] = t.damping[static_cast<size_t>(i)]->evaluateWithGradient(&a, &k.gd[i]);
    const double xade[2] = {a, u.delta_e_rad}, xab[2] = {a, std::abs(b)}, xb[2] = {a, b};
    k.cx0 = t.cx0->evaluateWithGradient(xade, k.gcx);
    k.cm0 = t.cm0->evaluateWithGradient(xade, k.gcm);
    k.cz0 = t.cz0->evaluateWithGradient(&a, &k.gcz);
    k.cl0 = t.cl0->evaluateWithGradient(xab, k.gcl);
    k.cn0 = t.cn0->evaluateWithGradient(xab, k.gcn);
    k.lda = t.dlda->evaluateWithGradient(xb, k.glda), k.ldr = t.dldr->evaluateWithGradient(xb, k.gldr);
    k.nda = t.dnda->evaluateWithGradient(xb, k.gnda), k.ndr = t.dndr->evaluateWithGradient(xb, k.gndr);
    k.cq = g.cbar_m * s.q_radps / (2.0 * V), k.b2v = g.b_m / (2.0 * V);
    k.dq_cq = g.cbar_m / (2.0 * V), k.dV_cq = -k.cq / V, k.dV_b2v = -k.b2v / V;
    k.sb = b > 0.0 ? 1.0 : (b < 0.0 ? -1.0 : 0.0);
    return k;
}

// CX, CZ and Cm before the reference shift (README build-up, NASA TP-1538).
void longitudinal(const Lookup& k, const AeroState& s, const Controls& u, Row& X, Row& Z, Row& M) {
    X.v = k.cx0 + k.cq * k.dm[kCXq];
    X.d[kAeroAlpha] = k.gcx[0] + k.cq * k.gd[kCXq];
    X.d[kAeroDeltaE] = k.gcx[1];
    X.d[kAeroQ] = k.dq_cq * k.dm[kCXq];
    X.d[kAeroV] = k.dV_cq * k.dm[kCXq];

    const double bn = s.beta_rad * kD / kBetaNorm, bf = 1.0 - bn * bn;
    Z.v = k.cz0 * bf + kCzEl * u.delta_e_rad * kD + k.cq * k.dm[kCZq];
    Z.d[kAeroAlpha] = k.gcz * bf + k.cq * k.gd[kCZq];
    Z.d[kAeroBeta] = k.cz0 * (-2.0 * bn * kD / kBetaNorm);
    Z.d[kAeroDeltaE] = kCzEl * kD;
    Z.d[kAeroQ] = k.dq_cq * k.dm[kCZq];
    Z.d[kAeroV] = k.dV_cq * k.dm[kCZq];

    M.v = k.cm0 + k.cq * k.dm[kCmq];
    M.d[kAeroAlpha] = k.gcm[0] + k.cq * k.gd[kCmq];
    M.d[kAeroDeltaE] = k.gcm[1];
    M.d[kAeroQ] = k.dq_cq * k.dm[kCmq];
    M.d[kAeroV] = k.dV_cq * k.dm[kCmq];
}

// CY, Cl and Cn before the reference shift. sgn(beta) CL0(alpha, |beta|) has
// d/dbeta = CL0_|beta| on both sides (odd extension).
void lateral(const Lookup& k, const AeroState& s, const Controls& u, Row& Y, Row& L, Row& N) {
    const double p = s.p_radps, r = s.r_radps;
    const double daN = u.delta_a_rad * kD / 20.0, drN = u.delta_r_rad * kD / 30.0;  // ail/20, rdr/30
    const double yd = k.dm[kCYr] * r + k.dm[kCYp] * p;
    Y.v = kCyBeta * s.beta_rad * kD + kCyAil * u.delta_a_rad * kD + kCyRdr * u.delta_r_rad * kD + k.b2v * yd;
    Y.d[kAeroAlpha] = k.b2v * (k.gd[kCYr] * r + k.gd[kCYp] * p);
    Y.d[kAeroBeta] = kCyBeta * kD;
    Y.d[kAeroDeltaA] = kCyAil * kD;
    Y.d[kAeroDeltaR] = kCyRdr * kD;
    Y.d[kAeroP] = k.b2v * k.dm[kCYp];
    Y.d[kAeroR] = k.b2v * k.dm[kCYr];
    Y.d[kAeroV] = k.dV_b2v * yd;

    auto moment = [&](Row& R, double t0, const double* g0, double tda, const double* gda, double tdr,
                      const double* gdr, int ir, int ip) {
        const double rd = k.dm[ir] * r + k.dm[ip] * p;
        R.v = k.sb * t0 + tda * daN + tdr * drN + k.b2v * rd;
        R.d[kAeroAlpha] = k.sb * g0[0] + gda[0] * daN + gdr[0] * drN + k.b2v * (k.gd[ir] * r + k.gd[ip] * p);
        R.d[kAeroBeta] = g0[1] + gda[1] * daN + gdr[1] * drN;
        R.d[kAeroDeltaA] = tda * kD / 20.0;
        R.d[kAeroDeltaR] = tdr * kD / 30.0;
        R.d[kAeroP] = k.b2v * k.dm[ip];
        R.d[kAeroR] = k.b2v * k.dm[ir];
        R.d[kAeroV] = k.dV_b2v * rd;
    };
    moment(L, k.cl0, k.gcl, k.lda, k.glda, k.ldr, k.gldr, kClr, kClp);
    moment(N, k.cn0, k.gcn, k.nda, k.gnda, k.ndr, k.gndr, kCnr, kCnp);
}

}  // namespace

// The README's build-up (NASA TP-1538 as Stevens & Lewis sec. 2.6 / app. A): each
// coefficient with its partial derivatives by the chain rule through the tables.
AeroCoefficients F16Aerodynamics::evaluate(const AeroState& s, const Controls& u, const ReferenceGeometry& g,
                                           AeroCoefficientGradient* grad) const {
    const Lookup k = lookUp(t_, s, u, g);
    Row X, Y, Z, L, M, N;
    longitudinal(k, s, u, X, Z, M);
    lateral(k, s, u, Y, L, N);
    // Moment reference shift (xcgr - xcg) with the total CZ and CY (constants.json "damping").
    const double dx = xcg_ref_ - xcg_, dxn = dx * g.cbar_m / g.b_m;
    M.v += Z.v * dx;
    N.v -= Y.v * dxn;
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
