#include "spinscape/core/simulation/FlightKinematics.h"

#include <cmath>

namespace spinscape::core {
namespace {
int indexOf(const std::vector<Variable>& vars, std::initializer_list<const char*> names) {
    for (const char* name : names)
        for (size_t i = 0; i < vars.size(); ++i)
            if (vars[i].name == name) return static_cast<int>(i);
    return -1;
}
constexpr double kStandardGravity = 9.80665;
}  // namespace

const char* FlightKinematics::auxName(Aux a) {
    static const char* names[] = {"phi", "theta", "psi", "x", "y", "h"};
    return names[a];
}

FlightKinematics::FlightKinematics(const DynamicalSystem& system, double reference_speed)
    : reference_speed_(reference_speed) {
    const auto& s = system.states();
    const auto& p = system.parameters();
    iu_ = indexOf(s, {"u"});
    iv_ = indexOf(s, {"v"});
    iw_ = indexOf(s, {"w"});
    ialpha_ = indexOf(s, {"alpha"});
    ibeta_ = indexOf(s, {"beta"});
    iV_ = indexOf(s, {"V"});
    ip_ = indexOf(s, {"p"});
    iq_ = indexOf(s, {"q"});
    ir_ = indexOf(s, {"r"});
    pV_ = indexOf(p, {"V", "V0"});
    pg_ = indexOf(p, {"g"});
    ph_ = indexOf(p, {"h", "h0"});
    ptheta0_ = indexOf(p, {"theta0"});
    palpha0_ = indexOf(p, {"alpha0"});
    const bool rates = ip_ >= 0 && iq_ >= 0 && ir_ >= 0;
    if (rates && iu_ >= 0 && iv_ >= 0 && iw_ >= 0) formulation_ = "body", kind_ = Kind::Body;
    else if (rates && ialpha_ >= 0 && ibeta_ >= 0 && iV_ >= 0) formulation_ = "wind", kind_ = Kind::Wind;
    else if (rates && ialpha_ >= 0 && ibeta_ >= 0 && (pV_ >= 0 || std::isfinite(reference_speed)))
        formulation_ = "angles", kind_ = Kind::Angles;
    if (!isFlight()) return;
    for (int a = 0; a < kAuxCount; ++a) {
        istate_[a] = indexOf(s, {auxName(static_cast<Aux>(a))});
        iaux_[a] = -1;
        if (istate_[a] < 0) {
            iaux_[a] = static_cast<int>(aux_.size());
            aux_.push_back(static_cast<Aux>(a));
        }
    }
}

double FlightKinematics::auxiliaryInitial(Aux a, ConstVectorRef p) const {
    if (a == kTheta && ptheta0_ >= 0) return p[ptheta0_];
    if (a == kH && ph_ >= 0) return p[ph_];
    return 0.0;
}

double FlightKinematics::gravity(ConstVectorRef p) const {
    return pg_ >= 0 ? p[pg_] : kStandardGravity;
}

void FlightKinematics::state(const double* x, ConstVectorRef p, const double* aux,
                             FlightState& s) const {
    if (!isFlight()) return;
    s.p = x[ip_];
    s.q = x[iq_];
    s.r = x[ir_];
    if (kind_ == Kind::Body) {
        s.u = x[iu_], s.v = x[iv_], s.w = x[iw_];
        s.V = std::sqrt(s.u * s.u + s.v * s.v + s.w * s.w);
        s.alpha = std::atan2(s.w, s.u);                       // BACTM E.1
        s.beta = s.V > 0.0 ? std::asin(s.v / s.V) : 0.0;      // BACTM E.2
    } else {
        s.alpha = x[ialpha_];
        s.beta = x[ibeta_];
        s.V = kind_ == Kind::Wind ? x[iV_] : pV_ >= 0 ? p[pV_] : reference_speed_;
        const double cb = std::cos(s.beta);
        s.u = s.V * std::cos(s.alpha) * cb;
        s.v = s.V * std::sin(s.beta);
        s.w = s.V * std::sin(s.alpha) * cb;
    }
    double* out[kAuxCount] = {&s.phi, &s.theta, &s.psi, &s.x, &s.y, &s.h};
    for (int a = 0; a < kAuxCount; ++a)
        *out[a] = istate_[a] >= 0 ? x[istate_[a]] : aux[iaux_[a]];
}

void FlightKinematics::rates(const FlightState& s, const double* f, FlightRates& d) const {
    if (!isFlight()) return;
    d.pdot = f[ip_];
    d.qdot = f[iq_];
    d.rdot = f[ir_];
    const double V = std::max(s.V, 1e-9);
    if (kind_ == Kind::Body) {
        d.udot = f[iu_], d.vdot = f[iv_], d.wdot = f[iw_];
        d.Vdot = (s.u * d.udot + s.v * d.vdot + s.w * d.wdot) / V;   // BACTM E.11
        const double uw2 = std::max(s.u * s.u + s.w * s.w, 1e-18);
        d.alphadot = (s.u * d.wdot - s.w * d.udot) / uw2;
        d.betadot = (V * d.vdot - s.v * d.Vdot) / (V * std::sqrt(uw2));
    } else {
        d.alphadot = f[ialpha_];
        d.betadot = f[ibeta_];
        d.Vdot = kind_ == Kind::Wind ? f[iV_] : 0.0;
        const double ca = std::cos(s.alpha), sa = std::sin(s.alpha);
        const double cb = std::cos(s.beta), sb = std::sin(s.beta);
        d.udot = d.Vdot * ca * cb - s.V * (sa * cb * d.alphadot + ca * sb * d.betadot);
        d.vdot = d.Vdot * sb + s.V * cb * d.betadot;
        d.wdot = d.Vdot * sa * cb + s.V * (ca * cb * d.alphadot - sa * sb * d.betadot);
    }
    // Euler-angle kinematics (BACTM E.4, Warley eqs B-10..B-12).
    const double sp = std::sin(s.phi), cp = std::cos(s.phi);
    const double st = std::sin(s.theta), ct = std::cos(s.theta);
    const double ss = std::sin(s.psi), cs = std::cos(s.psi);
    d.sin_phi = sp, d.cos_phi = cp, d.sin_theta = st, d.cos_theta = ct;
    const double ct_safe = std::abs(ct) < 1e-9 ? std::copysign(1e-9, ct) : ct;
    d.phidot = s.p + (s.q * sp + s.r * cp) * st / ct_safe;
    d.thetadot = s.q * cp - s.r * sp;
    d.psidot = (s.q * sp + s.r * cp) / ct_safe;
    // Earth-axis velocity (x north/down-range, y east/cross-range, h up; BACTM E.7).
    d.xdot = s.u * ct * cs + s.v * (sp * st * cs - cp * ss) + s.w * (cp * st * cs + sp * ss);
    d.ydot = s.u * ct * ss + s.v * (sp * st * ss + cp * cs) + s.w * (cp * st * ss - sp * cs);
    d.hdot = s.u * st - (s.v * sp + s.w * cp) * ct;
}

void FlightKinematics::auxiliaryRates(const FlightRates& d, double* daux) const {
    const double all[kAuxCount] = {d.phidot, d.thetadot, d.psidot, d.xdot, d.ydot, d.hdot};
    for (size_t k = 0; k < aux_.size(); ++k) daux[k] = all[aux_[k]];
}

}  // namespace spinscape::core
