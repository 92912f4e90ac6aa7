#include "spinscape/core/models/MomentBalance.h"

#include <Eigen/Core>

#include "spinscape/core/models/AircraftLoads.h"

namespace spinscape::core {

std::optional<MomentBalance> momentBalance(const DynamicalSystem& system, ConstVectorRef x,
                                           ConstVectorRef p) {
    if (const auto* provider = dynamic_cast<const MomentBalanceProvider*>(&system))
        return provider->momentBalance(x, p);
    return std::nullopt;
}

namespace {
// Angular accelerations of a pure (L, M, N): the inverse inertia tensor (Warley B-4a..B-6a).
MomentTerm accelerations(const MassProperties& m, std::string name, std::string group, double L,
                         double M, double N) {
    const double gamma = m.Ix_kgm2 * m.Iz_kgm2 - m.Ixz_kgm2 * m.Ixz_kgm2;
    return {std::move(name), std::move(group), (m.Iz_kgm2 * L + m.Ixz_kgm2 * N) / gamma,
            M / m.Iy_kgm2, (m.Ixz_kgm2 * L + m.Ix_kgm2 * N) / gamma};
}

Eigen::Vector3d aeroMoments(const AircraftData& a, const AeroState& s, const Controls& u) {
    const AeroCoefficients c = a.aerodynamics->coefficients(s, u, a.geometry);
    const double rho = a.atmosphere ? a.atmosphere->density_kgpm3(s.h_m) : 1.225;
    const double qS = 0.5 * rho * s.V_mps * s.V_mps * a.geometry.S_m2;
    return {qS * a.geometry.b_m * c.Cl, qS * a.geometry.cbar_m * c.Cm, qS * a.geometry.b_m * c.Cn};
}
}  // namespace

MomentBalance aircraftMomentBalance(const AircraftData& a, const AeroState& s, const Controls& u) {
    const MassProperties& m = a.mass;
    const double p = s.p_radps, q = s.q_radps, r = s.r_radps, he = m.engine_momentum_kgm2ps;
    MomentBalance out;
    auto add = [&](MomentTerm t) { out.terms.push_back(std::move(t)); };
    // Inertial coupling, Warley eqs B-4..B-6 moved to the right-hand side.
    add(accelerations(m, "inertial (Iy-Iz)qr", "inertial", (m.Iy_kgm2 - m.Iz_kgm2) * q * r, 0, 0));
    add(accelerations(m, "inertial (Iz-Ix)pr", "inertial", 0, (m.Iz_kgm2 - m.Ix_kgm2) * p * r, 0));
    add(accelerations(m, "inertial (Ix-Iy)pq", "inertial", 0, 0, (m.Ix_kgm2 - m.Iy_kgm2) * p * q));
    add(accelerations(m, "inertial Ixz products", "inertial", m.Ixz_kgm2 * p * q,
                      m.Ixz_kgm2 * (r * r - p * p), -m.Ixz_kgm2 * q * r));
    add(accelerations(m, "engine gyroscopic", "inertial", 0, -he * r, he * q));

    Controls none = u;
    none.delta_e_rad = none.delta_a_rad = none.delta_r_rad = 0.0;
    AeroState still = s;
    still.p_radps = still.q_radps = still.r_radps = still.alpha_dot_radps = 0.0;
    const Eigen::Vector3d base = aeroMoments(a, still, none);
    const Eigen::Vector3d damped = aeroMoments(a, s, none) - base;
    Eigen::Vector3d sum = base + damped;
    add(accelerations(m, "aero static", "aerodynamic", base[0], base[1], base[2]));
    add(accelerations(m, "aero damping", "aerodynamic", damped[0], damped[1], damped[2]));
    const std::array<std::pair<const char*, double Controls::*>, 3> controls{
        {{"aero delta_e", &Controls::delta_e_rad},
         {"aero delta_a", &Controls::delta_a_rad},
         {"aero delta_r", &Controls::delta_r_rad}}};
    for (const auto& [name, member] : controls) {
        Controls one = none;
        one.*member = u.*member;
        const Eigen::Vector3d d = aeroMoments(a, still, one) - base;
        sum += d;
        add(accelerations(m, name, "control", d[0], d[1], d[2]));
    }
    const Eigen::Vector3d rest = aeroMoments(a, s, u) - sum;
    add(accelerations(m, "aero interaction", "aerodynamic", rest[0], rest[1], rest[2]));

    Eigen::Matrix<double, 6, 6> unused;
    const BodyForcesMoments fm = detail::propulsionAndJacobian(a, s, u, {}, unused);
    add(accelerations(m, "propulsion", "propulsion", fm.L, fm.M, fm.N));
    for (const auto& t : out.terms) {
        out.pdot += t.pdot;
        out.qdot += t.qdot;
        out.rdot += t.rdot;
    }
    return out;
}

}  // namespace spinscape::core
