// The F-111A (Warley tables) under the formulations: exact Jacobians through the table
// gradients, and the mirror asymmetry of f is exactly the tables' own asymmetry.

#include <gtest/gtest.h>

#include <random>

#include "spinscape/core/aircraft/AircraftLoader.h"
#include "spinscape/core/models/AircraftFormulations.h"
#include "spinscape/core/models/ModelRegistry.h"

namespace spinscape::core {
namespace {

constexpr double kDeg = 1.0 / kDegPerRad;

std::shared_ptr<AircraftData> f111a(Interpolation interpolation = Interpolation::Spline) {
    AircraftLoadOptions o;
    o.interpolation = interpolation;
    return std::make_shared<AircraftData>(loadAircraftData(builtinModelFile("f111a"), o));
}

Vector randomState(std::mt19937& rng, int n) {
    std::uniform_real_distribution<double> U(0, 1);
    Vector x(n);
    x.head<5>() << 0.6 * (U(rng) - 0.5), 0.3 * (U(rng) - 0.5), 0.4 * (U(rng) - 0.5), (2 + 56 * U(rng)) * kDeg,
        (U(rng) - 0.5) * 30 * kDeg;
    if (n >= 6) x[5] = 120 + 100 * U(rng);
    if (n == 8) x.tail<2>() << (U(rng) - 0.5) * 60 * kDeg, (U(rng) - 0.5) * 90 * kDeg;
    return x;
}

TEST(F111A, ExactJacobianMatchesRichardsonDifferencesOnSmoothTables) {
    for (const char* form : {"wind8", "wind5"}) {
        auto sys = makeAircraftSystem(f111a(), form);
        std::mt19937 rng(1);
        for (int trial = 0; trial < 25; ++trial) {
            const Vector x = randomState(rng, static_cast<int>(sys->stateCount()));
            Vector p = sys->defaultParameters();
            p[0] = -5 * kDeg, p[1] = 2 * kDeg, p[2] = -3 * kDeg, p[3] = 60000.0;
            Matrix J(x.size(), x.size());
            sys->jacobianState(x, p, J);
            Matrix Jd(x.size(), x.size());
            for (Eigen::Index j = 0; j < x.size(); ++j) {
                const double h = 1e-4 * std::max(1.0, std::abs(x[j]));
                auto d = [&](double hh) {
                    Vector a = x, b = x;
                    a[j] += hh, b[j] -= hh;
                    return Vector(((*sys)(a, p) - (*sys)(b, p)) / (2 * hh));
                };
                Jd.col(j) = (4 * d(h / 2) - d(h)) / 3;
            }
            EXPECT_LT((J - Jd).cwiseAbs().maxCoeff() / std::max(1.0, Jd.cwiseAbs().maxCoeff()), 1e-6)
                << form << " at alpha " << x[3] / kDeg << " beta " << x[4] / kDeg;
        }
    }
}

// (Cx, Cz, Cm) even and (Cy, Cl, Cn) odd under the mirror: the symmetric part of any model.
class Symmetrised final : public AerodynamicModel {
public:
    explicit Symmetrised(std::shared_ptr<const AerodynamicModel> m) : m_(std::move(m)) {}
    AeroCoefficients coefficients(const AeroState& s, const Controls& u, const ReferenceGeometry& g) const override {
        AeroState sm = s;
        sm.beta_rad = -s.beta_rad, sm.p_radps = -s.p_radps, sm.r_radps = -s.r_radps;
        Controls um = u;
        um.delta_a_rad = -u.delta_a_rad, um.delta_r_rad = -u.delta_r_rad;
        const AeroCoefficients a = m_->coefficients(s, u, g), b = m_->coefficients(sm, um, g);
        return {(a.Cx + b.Cx) / 2, (a.Cy - b.Cy) / 2, (a.Cz + b.Cz) / 2,
                (a.Cl - b.Cl) / 2, (a.Cm + b.Cm) / 2, (a.Cn - b.Cn) / 2};
    }
    EvaluationFlags flags(const AeroState& s, const Controls& u) const override { return m_->flags(s, u); }

private:
    std::shared_ptr<const AerodynamicModel> m_;
};

TEST(F111A, MirrorAsymmetryIsExactlyTheTables) {
    auto raw = f111a(Interpolation::Linear);
    auto sym = std::make_shared<AircraftData>(*raw);
    sym->aerodynamics = std::make_shared<Symmetrised>(raw->aerodynamics);
    auto fs = makeAircraftSystem(sym, "wind8");
    auto fr = makeAircraftSystem(raw, "wind8");
    const Symmetry& S = fr->symmetries().at(0);
    std::mt19937 rng(4);
    double largest_raw = 0.0;
    for (int trial = 0; trial < 40; ++trial) {
        const Vector x = randomState(rng, 8);
        Vector p = fr->defaultParameters();
        p[0] = -4 * kDeg, p[1] = 3 * kDeg, p[2] = 5 * kDeg, p[3] = 50000.0;
        const Vector a = fs->operator()(S.applyToState(x), S.applyToParameters(p)) - S.applyToState((*fs)(x, p));
        EXPECT_LT(a.cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, (*fs)(x, p).cwiseAbs().maxCoeff()));
        // Raw tables: the pitch-acceleration asymmetry is qS cbar (Cm(mirror) - Cm) / Iy (Ixz = 0).
        const Vector b = (*fr)(S.applyToState(x), S.applyToParameters(p)) - S.applyToState((*fr)(x, p));
        AeroState s{x[3], x[4], x[0], x[1], x[2], x[5], 0.0, p[7]};
        AeroState sm{x[3], -x[4], -x[0], x[1], -x[2], x[5], 0.0, p[7]};
        const Controls u{p[0], p[1], p[2], p[3]}, um{p[0], -p[1], -p[2], p[3]};
        const double dCm = raw->aerodynamics->coefficients(sm, um, raw->geometry).Cm -
                           raw->aerodynamics->coefficients(s, u, raw->geometry).Cm;
        const double qSc = 0.5 * raw->atmosphere->density_kgpm3(p[7]) * x[5] * x[5] * raw->geometry.S_m2 *
                           raw->geometry.cbar_m;
        EXPECT_NEAR(b[1], qSc * dCm / raw->mass.Iy_kgm2, 1e-12 * std::max(1.0, std::abs(b[1])));
        largest_raw = std::max(largest_raw, b.cwiseAbs().maxCoeff());
    }
    EXPECT_GT(largest_raw, 1e-6);  // the printed tables are not symmetric (data README)
}

}  // namespace
}  // namespace spinscape::core
