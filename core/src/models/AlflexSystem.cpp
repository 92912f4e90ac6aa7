// ALFLEX equations 1-7 (seed 002) with Table 1 aerodynamics; see AlflexModel.h for the
// interpretation. States (beta, alpha, p, q, r[, phi, theta]), parameters (delta_e,
// delta_a, delta_r).

#include <cmath>

#include "spinscape/core/models/AlflexModel.h"
#include "spinscape/core/models/AircraftVariables.h"
#include "spinscape/core/models/AutoDiffSystem.h"
#include "spinscape/core/models/MomentBalance.h"

namespace spinscape::core {

namespace {

template <int N>
class AlflexSystem final : public AutoDiffSystem<AlflexSystem<N>, N>, public MomentBalanceProvider {
    static_assert(N == 5 || N == 7);

public:
    explicit AlflexSystem(const AlflexData& d) : d_(d) {
        qS_ = 0.5 * d.rho_kgpm3 * d.V_mps * d.V_mps * d.S_m2;
        k_force_ = qS_ / (d.mass_kg * d.V_mps);  // y-hat = (g/WV) qbar S Cy = qS Cy/(m V)
        Cz_alpha_ = d.Cz_alpha();
        Cz_delta_e_ = d.Cz_delta_e();
        a_ = d.Ixz / d.Ix;  // eq. 3: pdot - (Ixz/Ix) rdot
        c_ = d.Ixz / d.Iz;  // eq. 5: rdot - (Ixz/Iz) pdot
        jk_ = jacobianConstants();
        buildVariables();
    }

    std::string name() const override { return d_.name + std::to_string(N); }

    template <class T>
    void rhs(const T* x, const T* p, T* f) const {
        using std::cos;
        using std::sin;
        using std::tan;
        const T &beta = x[0], &alpha = x[1], &P = x[2], &Q = x[3], &R = x[4];
        const T &de = p[0], &da = p[1], &dr = p[2];
        const T dalpha = alpha - d_.alpha0_rad;
        const T dde = de - d_.delta_e0_rad;
        const double gV = d_.g_mps2 / d_.V_mps;
        // Table 1: y-hat, z-hat with z-hat-0 = -(g/V) cos(theta0) (C_z0 = -W cos theta0/(qS)).
        const T yhat = k_force_ * (d_.Cy_beta * beta + d_.Cy_r * R + d_.Cy_delta_r * dr);
        const T zhat = -gV * std::cos(d_.theta0_rad) +
                       k_force_ * (Cz_alpha_ * dalpha + Cz_delta_e_ * dde);
        f[0] = P * sin(alpha) - R * cos(alpha) + yhat;  // eq. 1
        f[1] = -P * beta + Q + zhat;                    // eq. 2
        if constexpr (N == 7) {
            const T &phi = x[5], &theta = x[6];
            f[0] += gV * sin(phi) * cos(theta);
            f[1] += gV * cos(phi) * cos(theta);
            f[5] = P + (Q * sin(phi) + R * cos(phi)) * tan(theta);  // eq. 6
            f[6] = Q * cos(phi) - R * sin(phi);                       // eq. 7
        } else {
            f[1] += gV * std::cos(d_.theta0_rad);  // frozen at phi = 0, theta = theta0
        }
        const T Cl = d_.Cl_beta * beta + d_.Cl_p * P + d_.Cl_r * R + d_.Cl_delta_a * da +
                     d_.Cl_delta_r * dr;
        const T Cn = d_.Cn_beta * beta + d_.Cn_p * P + d_.Cn_r * R + d_.Cn_delta_a * da +
                     d_.Cn_delta_r * dr;
        // Right-hand sides of eqs 3 and 5: i1(-qr + ia pq + l-hat), i3(-pq - ic qr + n-hat).
        const T b1 = -(d_.Iz - d_.Iy) / d_.Ix * Q * R + a_ * P * Q + qS_ * d_.b_m / d_.Ix * Cl;
        const T b3 = -(d_.Iy - d_.Ix) / d_.Iz * P * Q - c_ * Q * R + qS_ * d_.b_m / d_.Iz * Cn;
        const double det = 1.0 - a_ * c_;
        f[2] = (b1 + a_ * b3) / det;
        f[4] = (b3 + c_ * b1) / det;
        // Eq. 4; Delta alpha-dot of m-hat is eq. 2's alpha-dot (alpha0 is constant).
        const T Cm = d_.Cm_alpha * dalpha + d_.Cm_alphadot * f[1] + d_.Cm_q * Q + d_.Cm_delta_e * dde;
        f[3] = (d_.Iz - d_.Ix) / d_.Iy * R * P + d_.Ixz / d_.Iy * (R * R - P * P) +
               qS_ * d_.cbar_m / d_.Iy * Cm;
    }

    /// df/dx by hand: eqs 1-7 are linear in the Table 1 derivatives, so the Jacobian is a few
    /// dozen products where forward AD carried a 5-entry gradient through every operation (a
    /// third of a scripted `continue --discover`, issue 9). A test holds it to AD's.
    void jacobianState(ConstVectorRef x, ConstVectorRef, MatrixRef J) const override { stateJacobian(x.data(), J); }
    void evaluateWithJacobian(ConstVectorRef x, ConstVectorRef p, VectorRef f, MatrixRef J) const override {
        this->evaluate(x, p, f);
        stateJacobian(x.data(), J);
    }

    /// Delta alpha = alpha - alpha0 and Delta delta_e = delta_e - delta_e0 (the paper's axes).
    void evaluateOutputs(ConstVectorRef x, ConstVectorRef p, VectorRef y) const override {
        y[0] = x[1] - d_.alpha0_rad;
        y[1] = p[0] - d_.delta_e0_rad;
    }

    MomentBalance momentBalance(ConstVectorRef x, ConstVectorRef p) const override;

private:
    void buildVariables();
    MomentTerm term(std::string name, std::string group, double l, double m, double n) const {
        // l, n: eq. 3 / eq. 5 right-hand-side contributions; solve the Ixz coupling.
        const double det = 1.0 - a_ * c_;
        return {std::move(name), std::move(group), (l + a_ * n) / det, m, (n + c_ * l) / det};
    }

    void stateJacobian(const double* x, MatrixRef out) const {
        // Filled in a local N x N array and copied: Eigen's setZero and indexing on a
        // strided Ref cost as much as the products themselves.
        Eigen::Matrix<double, N, N> J = Eigen::Matrix<double, N, N>::Zero();
        fill(x, J);
        double* m = out.data();
        const Eigen::Index ld = out.outerStride();
        for (int j = 0; j < N; ++j)
            for (int i = 0; i < N; ++i) m[i + j * ld] = J(i, j);
    }

    void fill(const double* x, Eigen::Matrix<double, N, N>& J) const {
        const double beta = x[0], alpha = x[1], P = x[2], Q = x[3], R = x[4];
        const double gV = d_.g_mps2 / d_.V_mps;
        const double sa = std::sin(alpha), ca = std::cos(alpha);
        // Eq. 1: P sin(alpha) - R cos(alpha) + y-hat;  eq. 2: -P beta + Q + z-hat.
        J(0, 0) = k_force_ * d_.Cy_beta;
        J(0, 1) = P * ca + R * sa;
        J(0, 2) = sa;
        J(0, 4) = -ca + k_force_ * d_.Cy_r;
        J(1, 0) = -P;
        J(1, 1) = k_force_ * Cz_alpha_;
        J(1, 2) = -beta;
        J(1, 3) = 1.0;
        if constexpr (N == 7) {
            const double phi = x[5], theta = x[6];
            const double sp = std::sin(phi), cp = std::cos(phi), st = std::sin(theta), ct = std::cos(theta);
            const double tt = st / ct;
            J(0, 5) = gV * cp * ct;
            J(0, 6) = -gV * sp * st;
            J(1, 5) = -gV * sp * ct;
            J(1, 6) = -gV * cp * st;
            // Eq. 6: P + (Q sin(phi) + R cos(phi)) tan(theta);  eq. 7: Q cos(phi) - R sin(phi).
            J(5, 2) = 1.0;
            J(5, 3) = sp * tt;
            J(5, 4) = cp * tt;
            J(5, 5) = (Q * cp - R * sp) * tt;
            J(5, 6) = (Q * sp + R * cp) / (ct * ct);
            J(6, 3) = cp;
            J(6, 4) = -sp;
            J(6, 5) = -Q * sp - R * cp;
        }
        // Eqs 3 and 5 through b1 and b3 (see rhs), then the Ixz coupling solved.
        const JacobianConstants& k = jk_;
        const double db1[5] = {k.l_beta, 0.0, a_ * Q + k.l_p, k.i1 * R + a_ * P, k.i1 * Q + k.l_r};
        const double db3[5] = {k.n_beta, 0.0, k.i3 * Q + k.n_p, k.i3 * P - c_ * R, -c_ * Q + k.n_r};
        for (int j = 0; j < 5; ++j) {
            J(2, j) = (db1[j] + a_ * db3[j]) * k.inv_det;
            J(4, j) = (db3[j] + c_ * db1[j]) * k.inv_det;
        }
        // Eq. 4 with C_m's alpha-dot term through eq. 2.
        for (int j = 0; j < N; ++j) J(3, j) = k.m_alphadot * J(1, j);
        J(3, 1) += k.m_alpha;
        J(3, 2) += k.m_rp * R - k.m_ixz2 * P;
        J(3, 3) += k.m_q;
        J(3, 4) += k.m_rp * P + k.m_ixz2 * R;
    }

    /// The constant factors of stateJacobian, formed once.
    struct JacobianConstants {
        double l_beta, l_p, l_r, n_beta, n_p, n_r, i1, i3, inv_det, m_alphadot, m_alpha, m_q, m_rp, m_ixz2;
    };
    JacobianConstants jacobianConstants() const {
        const double kl = qS_ * d_.b_m / d_.Ix, kn = qS_ * d_.b_m / d_.Iz, km = qS_ * d_.cbar_m / d_.Iy;
        return {kl * d_.Cl_beta, kl * d_.Cl_p, kl * d_.Cl_r, kn * d_.Cn_beta, kn * d_.Cn_p, kn * d_.Cn_r,
                -(d_.Iz - d_.Iy) / d_.Ix, -(d_.Iy - d_.Ix) / d_.Iz, 1.0 / (1.0 - a_ * c_), km * d_.Cm_alphadot,
                km * d_.Cm_alpha, km * d_.Cm_q, (d_.Iz - d_.Ix) / d_.Iy, 2.0 * d_.Ixz / d_.Iy};
    }

    AlflexData d_;
    double qS_ = 0, k_force_ = 0, Cz_alpha_ = 0, Cz_delta_e_ = 0, a_ = 0, c_ = 0;
    JacobianConstants jk_{};
};

template <int N>
MomentBalance AlflexSystem<N>::momentBalance(ConstVectorRef x, ConstVectorRef p) const {
    Vector f(N);
    this->evaluate(x, p, f);
    const double beta = x[0], dalpha = x[1] - d_.alpha0_rad, P = x[2], Q = x[3], R = x[4];
    const double kl = qS_ * d_.b_m / d_.Ix, kn = qS_ * d_.b_m / d_.Iz, km = qS_ * d_.cbar_m / d_.Iy;
    MomentBalance out;
    out.terms = {
        term("inertial (Iy-Iz)qr", "inertial", -(d_.Iz - d_.Iy) / d_.Ix * Q * R, 0, 0),
        term("inertial (Iz-Ix)pr", "inertial", 0, (d_.Iz - d_.Ix) / d_.Iy * R * P, 0),
        term("inertial (Ix-Iy)pq", "inertial", 0, 0, -(d_.Iy - d_.Ix) / d_.Iz * P * Q),
        term("inertial Ixz products", "inertial", a_ * P * Q, d_.Ixz / d_.Iy * (R * R - P * P),
             -c_ * Q * R),
        term("aero static", "aerodynamic", kl * d_.Cl_beta * beta, km * d_.Cm_alpha * dalpha,
             kn * d_.Cn_beta * beta),
        term("aero damping", "aerodynamic", kl * (d_.Cl_p * P + d_.Cl_r * R),
             km * (d_.Cm_q * Q + d_.Cm_alphadot * f[1]), kn * (d_.Cn_p * P + d_.Cn_r * R)),
        term("aero delta_e", "control", 0, km * d_.Cm_delta_e * (p[0] - d_.delta_e0_rad), 0),
        term("aero delta_a", "control", kl * d_.Cl_delta_a * p[1], 0, kn * d_.Cn_delta_a * p[1]),
        term("aero delta_r", "control", kl * d_.Cl_delta_r * p[2], 0, kn * d_.Cn_delta_r * p[2]),
    };
    for (const auto& t : out.terms) {
        out.pdot += t.pdot;
        out.qdot += t.qdot;
        out.rdot += t.rdot;
    }
    return out;
}

template <int N>
void AlflexSystem<N>::buildVariables() {
    auto& S = this->states_;
    S = {angleVariable("beta", 0.0, -kPi / 2, kPi / 2, "sideslip angle"),
         angleVariable("alpha", d_.alpha0_rad, -kPi / 2, kPi / 2,
                       "angle of attack (absolute; alpha0 + Delta alpha)"),
         rateVariable("p", "roll rate"), rateVariable("q", "pitch rate"),
         rateVariable("r", "yaw rate")};
    if (N == 7) {
        S.push_back(angleVariable("phi", 0.0, -kPi, kPi, "roll angle"));
        S.push_back(angleVariable("theta", d_.theta0_rad, -kPi / 2, kPi / 2, "pitch angle"));
    }
    this->parameters_ = {
        angleVariable("delta_e", d_.delta_e0_rad, d_.delta_e_min, d_.delta_e_max,
                      "elevator (absolute; reference delta_e0)"),
        angleVariable("delta_a", 0.0, d_.delta_a_min, d_.delta_a_max, "aileron"),
        angleVariable("delta_r", 0.0, d_.delta_r_min, d_.delta_r_max, "rudder")};
    this->outputs_ = {angleVariable("delta_alpha", 0, -kPi, kPi, "alpha - alpha0"),
                      angleVariable("delta_delta_e", 0, -kPi, kPi, "delta_e - delta_e0")};
    Vector ss(N), ps(3);
    ss.head<5>() << -1, 1, -1, 1, -1;
    if (N == 7) ss.tail<2>() << -1, 1;
    ps << 1, -1, -1;
    this->symmetries_ = {Symmetry{"lateral mirror", ss, ps}};
}

}  // namespace

std::unique_ptr<DynamicalSystem> makeAlflexSystem(const AlflexData& data, int state_count) {
    if (state_count == 7) return std::make_unique<AlflexSystem<7>>(data);
    return std::make_unique<AlflexSystem<5>>(data);
}

}  // namespace spinscape::core
