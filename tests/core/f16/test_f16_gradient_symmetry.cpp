// F-16 aerodynamics: analytic gradients vs central differences (linear and spline tables),
// the lateral mirror of the build-up, and the wind8 system's symmetry declaration.
#include <gtest/gtest.h>

#include <cmath>

#include "F16TestSupport.h"
#include "spinscape/core/Variable.h"
#include "spinscape/core/models/AircraftFormulations.h"

namespace spinscape::core {
namespace {

AeroState point(double a_deg, double b_deg, double p, double q, double r, double V) {
    AeroState s;
    s.alpha_rad = a_deg / kDegPerRad, s.beta_rad = b_deg / kDegPerRad;
    s.p_radps = p, s.q_radps = q, s.r_radps = r, s.V_mps = V;
    return s;
}

Controls controls(double de_deg, double da_deg, double dr_deg) {
    Controls u;
    u.delta_e_rad = de_deg / kDegPerRad, u.delta_a_rad = da_deg / kDegPerRad, u.delta_r_rad = dr_deg / kDegPerRad;
    return u;
}

void perturb(AeroState& s, Controls& u, int j, double h) {
    switch (j) {
        case kAeroAlpha: s.alpha_rad += h; break;
        case kAeroBeta: s.beta_rad += h; break;
        case kAeroP: s.p_radps += h; break;
        case kAeroQ: s.q_radps += h; break;
        case kAeroR: s.r_radps += h; break;
        case kAeroV: s.V_mps += h; break;
        case kAeroAlphaDot: s.alpha_dot_radps += h; break;
        case kAeroDeltaE: u.delta_e_rad += h; break;
        case kAeroDeltaA: u.delta_a_rad += h; break;
        case kAeroDeltaR: u.delta_r_rad += h; break;
        default: break;
    }
}

Eigen::Matrix<double, 6, 1> vec(const AeroCoefficients& c) {
    Eigen::Matrix<double, 6, 1> v;
    v << c.Cx, c.Cy, c.Cz, c.Cl, c.Cm, c.Cn;
    return v;
}

// Points inside table cells (no breakpoint within the difference step), both beta signs.
void checkGradients(const AircraftData& a) {
    const AeroState points[] = {point(16.2, -3.24, 0.56, -0.76, -0.94, 91.44), point(7.3, 12.7, -0.2, 0.1, 0.3, 150.0),
                                point(33.1, -21.4, 1.1, 0.4, -0.6, 60.0), point(-7.6, 2.2, 0.0, 0.0, 0.0, 200.0)};
    const Controls us[] = {controls(4.567, 7.654, -2.991), controls(-8.0, -3.0, 11.0), controls(17.0, 13.0, -19.0),
                           controls(-21.0, 1.0, 2.0)};
    for (int k = 0; k < 4; ++k) {
        AeroCoefficientGradient g;
        (void)a.aerodynamics->coefficientsWithGradient(points[k], us[k], a.geometry, g);
        for (int j = 0; j < kAeroVariableCount; ++j) {
            const double h = j == kAeroV ? 1e-4 : 1e-6;
            AeroState sp = points[k], sm = points[k];
            Controls up = us[k], um = us[k];
            perturb(sp, up, j, h);
            perturb(sm, um, j, -h);
            const Eigen::Matrix<double, 6, 1> fd = (vec(a.aerodynamics->coefficients(sp, up, a.geometry)) -
                             vec(a.aerodynamics->coefficients(sm, um, a.geometry))) / (2 * h);
            for (int i = 0; i < 6; ++i)
                EXPECT_NEAR(g.d(i, j), fd[i], 1e-7 * std::max(1.0, std::abs(fd[i]))) << "point " << k << " row " << i
                                                                                       << " col " << j;
        }
    }
}

TEST(F16Gradient, AnalyticMatchesCentralDifferencesLinear) {
    const AircraftData a = testing::loadF16();
    EXPECT_TRUE(a.aerodynamics->hasExactGradient());
    checkGradients(a);
}

TEST(F16Gradient, AnalyticMatchesCentralDifferencesSpline) {
    registerF16Aerodynamics();
    AircraftLoadOptions o;
    o.interpolation = Interpolation::Spline;
    checkGradients(loadAircraftData(builtinModelFile("f16"), o));
}

AeroCoefficients mirrorCoefficients(const AeroCoefficients& c) { return {c.Cx, -c.Cy, c.Cz, -c.Cl, c.Cm, -c.Cn}; }

TEST(F16Symmetry, BuildUpIsMirrorSymmetricWithoutLateralControls) {
    // sgn(beta) CL0(alpha, |beta|), -0.02 beta and CZ0 (1 - beta^2) are mirror-symmetric by
    // construction; the damping terms are odd in p, r. So with ail = rdr = 0 the mirror
    // holds to rounding.
    const AircraftData a = testing::loadF16();
    for (double b : {-27.0, -8.3, 0.0, 4.1, 19.9}) {
        AeroState s = point(12.3, b, 0.4, -0.2, 0.7, 120.0);
        const Controls u = controls(-3.0, 0.0, 0.0);
        AeroState m = s;
        m.beta_rad = -s.beta_rad, m.p_radps = -s.p_radps, m.r_radps = -s.r_radps;
        const Eigen::Matrix<double, 6, 1> lhs = vec(a.aerodynamics->coefficients(m, u, a.geometry));
        const Eigen::Matrix<double, 6, 1> rhs = vec(mirrorCoefficients(a.aerodynamics->coefficients(s, u, a.geometry)));
        EXPECT_LE((lhs - rhs).cwiseAbs().maxCoeff(), 1e-10) << "beta " << b;
    }
}

TEST(F16Symmetry, ControlPowerTablesBreakTheMirrorByTheirOwnAsymmetry) {
    // DLDA, DLDR, DNDA, DNDR are tabulated over signed beta and are not even in beta
    // (e.g. DLDA(20 deg, -30) = -0.082, DLDA(20 deg, +30) = -0.003): with ail, rdr != 0 and
    // beta != 0 the mirror fails by exactly the tables' odd part, which we assert.
    const AircraftData a = testing::loadF16();
    const auto& t = dynamic_cast<const F16Aerodynamics&>(*a.aerodynamics).tables();
    const double ad = 20.0, bd = 17.0, ail = 9.0, rdr = -12.0;
    const AeroState s = point(ad, bd, 0.0, 0.0, 0.0, 120.0);
    AeroState m = s;
    m.beta_rad = -s.beta_rad;
    const Controls u = controls(0.0, ail, rdr), um = controls(0.0, -ail, -rdr);
    const Eigen::Matrix<double, 6, 1> lhs = vec(a.aerodynamics->coefficients(m, um, a.geometry));
    const Eigen::Matrix<double, 6, 1> rhs = vec(mirrorCoefficients(a.aerodynamics->coefficients(s, u, a.geometry)));
    const double xp[2] = {s.alpha_rad, s.beta_rad}, xm[2] = {s.alpha_rad, -s.beta_rad};
    const double dl = (t.dlda->evaluate(xp) - t.dlda->evaluate(xm)) * ail / 20.0 +
                      (t.dldr->evaluate(xp) - t.dldr->evaluate(xm)) * rdr / 30.0;
    const double dn = (t.dnda->evaluate(xp) - t.dnda->evaluate(xm)) * ail / 20.0 +
                      (t.dndr->evaluate(xp) - t.dndr->evaluate(xm)) * rdr / 30.0;
    // f(Sx, Pp) - S f(x, p): Cl row = -DLDA(-b) ail/20 - ... + DLDA(b) ail/20 + ... = dl.
    EXPECT_NEAR(lhs[3] - rhs[3], dl, 1e-12);
    EXPECT_NEAR(lhs[5] - rhs[5], dn, 1e-12);
    EXPECT_GT(std::abs(dl), 1e-3);
    for (int i : {0, 1, 2, 4}) EXPECT_NEAR(lhs[i], rhs[i], 1e-12) << i;
}

TEST(F16Symmetry, EngineRotorRemovesTheDeclaredMirror) {
    auto a = std::make_shared<AircraftData>(testing::loadF16());
    EXPECT_TRUE(makeAircraftSystem(a, "wind8")->symmetries().empty());  // hx = 160 slug ft^2/s
    auto b = std::make_shared<AircraftData>(*a);
    b->mass.engine_momentum_kgm2ps = 0.0;
    auto sys = makeAircraftSystem(b, "wind8");
    ASSERT_EQ(sys->symmetries().size(), 1u);
    // Without lateral controls the system mirror is exact.
    Vector x = sys->defaultState(), p = sys->defaultParameters();
    x[sys->requireStateIndex("alpha")] = 0.2, x[sys->requireStateIndex("beta")] = 0.07;
    x[sys->requireStateIndex("p")] = 0.3, x[sys->requireStateIndex("r")] = -0.1;
    x[sys->requireStateIndex("phi")] = 0.4;
    const Symmetry& S = sys->symmetries()[0];
    Vector f(sys->stateCount()), fm(sys->stateCount());
    sys->evaluate(x, p, f);
    sys->evaluate(S.applyToState(x), S.applyToParameters(p), fm);
    EXPECT_LE((fm - S.applyToState(f)).cwiseAbs().maxCoeff(), 1e-10);
}

}  // namespace
}  // namespace spinscape::core
