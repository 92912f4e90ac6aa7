// The aircraft formulations against each other and against invariants: exact Jacobians vs
// differences, exact mirror symmetry of a symmetric aircraft, wind8 and body12 trajectories,
// conservation in torque-free / force-free flight, the moment-balance split.

#include <gtest/gtest.h>

#include <random>

#include "SyntheticAircraft.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/models/AircraftFormulations.h"
#include "spinscape/core/models/MomentBalance.h"
#include "spinscape/core/models/StateConversion.h"

namespace spinscape::core {
namespace {

constexpr double kDeg = 1.0 / kDegPerRad;

Vector randomWindState(std::mt19937& rng, int order) {
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    Vector x(order);
    x.head<5>() << 0.5 * U(rng), 0.3 * U(rng), 0.4 * U(rng), 25 * kDeg * U(rng), 10 * kDeg * U(rng);
    if (order >= 6) x[5] = 150.0 + 40 * U(rng);
    if (order == 8) x.tail<2>() << 30 * kDeg * U(rng), 60 * kDeg * U(rng);
    return x;
}

Vector randomParameters(const DynamicalSystem& s, std::mt19937& rng) {
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    Vector p = s.defaultParameters();
    p[0] = 5 * kDeg * U(rng);
    p[1] = 5 * kDeg * U(rng);
    p[2] = 5 * kDeg * U(rng);
    p[3] = 30000 + 10000 * U(rng);
    p[4] = 3 * kDeg * U(rng);
    p[5] = 3 * kDeg * U(rng);
    p[6] = 500 * U(rng);
    return p;
}

Vector randomState(const DynamicalSystem& s, std::mt19937& rng) {
    if (s.stateCount() != 12) return randomWindState(rng, static_cast<int>(s.stateCount()));
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    return windToBodyState(randomWindState(rng, 8), U(rng), 100 * U(rng), 50 * U(rng), 3000 + 500 * U(rng));
}

// Richardson-extrapolated central differences: an independent Jacobian accurate to ~1e-10.
Matrix differenceJacobian(const DynamicalSystem& s, const Vector& x, const Vector& p) {
    const Eigen::Index n = s.stateCount();
    Matrix J(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {
        const double h = 1e-3 * std::max(1.0, std::abs(x[j]));
        auto d = [&](double hh) {
            Vector xp = x, xm = x;
            xp[j] += hh;
            xm[j] -= hh;
            return Vector((s(xp, p) - s(xm, p)) / (2 * hh));
        };
        J.col(j) = (4.0 * d(h / 2) - d(h)) / 3.0;
    }
    return J;
}

class Formulation : public ::testing::TestWithParam<std::string> {};

TEST_P(Formulation, ExactJacobianMatchesDifferences) {
    auto sys = makeAircraftSystem(testing::syntheticAircraft(), GetParam());
    ASSERT_TRUE(sys->hasExactJacobian());
    std::mt19937 rng(7);
    for (int trial = 0; trial < 20; ++trial) {
        const Vector x = randomState(*sys, rng), p = randomParameters(*sys, rng);
        Matrix J(sys->stateCount(), sys->stateCount());
        sys->jacobianState(x, p, J);
        const Matrix Jd = differenceJacobian(*sys, x, p);
        const double scale = std::max(1.0, Jd.cwiseAbs().maxCoeff());
        EXPECT_LT((J - Jd).cwiseAbs().maxCoeff() / scale, 1e-7) << GetParam() << " trial " << trial;
        // Parameter Jacobian (automatic, one direction) against the base-class differences.
        Matrix Jp(sys->stateCount(), sys->parameterCount());
        sys->jacobianParameters(x, p, Jp);
        Matrix Jpd(sys->stateCount(), sys->parameterCount());
        sys->DynamicalSystem::jacobianParameters(x, p, Jpd);
        for (Eigen::Index k = 0; k < Jp.cols(); ++k) {
            const double s = std::max(1.0, Jpd.col(k).cwiseAbs().maxCoeff());
            EXPECT_LT((Jp.col(k) - Jpd.col(k)).cwiseAbs().maxCoeff() / s, 1e-6)
                << GetParam() << " parameter " << sys->parameters()[static_cast<size_t>(k)].name;
        }
    }
}

TEST_P(Formulation, MirrorSymmetryIsExactForASymmetricAircraft) {
    // Ixz != 0 keeps the mirror symmetry; an engine rotor does not (its gyroscopic moment
    // -r h_e in pitch changes sign under the mirror), so that aircraft declares none.
    EXPECT_TRUE(makeAircraftSystem(testing::syntheticAircraft(true, true), GetParam())->symmetries().empty());
    auto sys = makeAircraftSystem(testing::syntheticAircraft(true, false), GetParam());
    ASSERT_EQ(sys->symmetries().size(), 1u);
    const Symmetry& S = sys->symmetries()[0];
    std::mt19937 rng(11);
    for (int trial = 0; trial < 20; ++trial) {
        const Vector x = randomState(*sys, rng), p = randomParameters(*sys, rng);
        const Vector f = (*sys)(x, p);
        const Vector fm = (*sys)(S.applyToState(x), S.applyToParameters(p));
        const Vector scale = f.cwiseAbs().cwiseMax(1.0);
        EXPECT_LT((fm - S.applyToState(f)).cwiseQuotient(scale).cwiseAbs().maxCoeff(), 1e-12);
    }
}

TEST_P(Formulation, MomentBalanceTermsAddUpToTheRotationalEquations) {
    auto sys = makeAircraftSystem(testing::syntheticAircraft(), GetParam());
    std::mt19937 rng(3);
    const Vector x = randomState(*sys, rng), p = randomParameters(*sys, rng);
    const auto mb = momentBalance(*sys, x, p);
    ASSERT_TRUE(mb.has_value());
    const Vector f = (*sys)(x, p);
    const Eigen::Index ip = sys->requireStateIndex("p");
    EXPECT_NEAR(mb->pdot, f[ip], 1e-12 * std::max(1.0, std::abs(f[ip])));
    EXPECT_NEAR(mb->qdot, f[ip + 1], 1e-12 * std::max(1.0, std::abs(f[ip + 1])));
    EXPECT_NEAR(mb->rdot, f[ip + 2], 1e-12 * std::max(1.0, std::abs(f[ip + 2])));
    EXPECT_GE(mb->terms.size(), 10u);
}

INSTANTIATE_TEST_SUITE_P(All, Formulation, ::testing::Values("wind8", "wind6", "wind5", "body12"));

Vector rk4(const DynamicalSystem& s, Vector x, const Vector& p, double t_end, double dt) {
    for (double t = 0; t < t_end - 1e-12; t += dt) {
        const Vector k1 = s(x, p), k2 = s(x + 0.5 * dt * k1, p), k3 = s(x + 0.5 * dt * k2, p),
                     k4 = s(x + dt * k3, p);
        x += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return x;
}

TEST(Formulations, Wind8AndBody12GiveTheSameTrajectory) {
    auto data = testing::syntheticAircraft();
    auto wind = makeAircraftSystem(data, "wind8");
    auto body = makeAircraftSystem(data, "body12");
    Vector xw(8);
    xw << 0.6, 0.1, -0.2, 12 * kDeg, 4 * kDeg, 160.0, 5 * kDeg, 20 * kDeg;
    const double h0 = 3000.0;
    Vector pw = wind->defaultParameters();
    pw[0] = -3 * kDeg, pw[1] = 4 * kDeg, pw[2] = -2 * kDeg, pw[3] = 35000.0, pw[7] = h0;
    Vector pb = body->defaultParameters();
    pb.head<7>() = pw.head<7>();
    // Density at the initial altitude in both: body12 climbs, so give it constant density.
    auto constant = std::make_shared<AircraftData>(*data);
    constant->atmosphere = std::make_shared<ConstantDensityAtmosphere>(0.9);
    wind = makeAircraftSystem(constant, "wind8");
    body = makeAircraftSystem(constant, "body12");
    const Vector xw_end = rk4(*wind, xw, pw, 3.0, 1e-3);
    const Vector xb_end = rk4(*body, windToBodyState(xw, 0.3, 0, 0, h0), pb, 3.0, 1e-3);
    const Vector xw_from_body = bodyToWindState(xb_end);
    for (int i = 0; i < 8; ++i)
        EXPECT_NEAR(xw_from_body[i], xw_end[i], 1e-7 * std::max(1.0, std::abs(xw_end[i]))) << "state " << i;
    // The trajectory moved far from the start (the comparison is not trivial).
    EXPECT_GT((xw_end - xw).cwiseAbs().maxCoeff(), 0.1);
}

std::shared_ptr<AircraftData> torqueFree() {
    auto d = testing::syntheticAircraft(true);
    auto aero = std::make_shared<LinearDerivativeAerodynamics>();  // all zero
    d->aerodynamics = aero;
    return d;
}

TEST(Formulations, TorqueFreeMotionConservesAngularMomentumAndEnergy) {
    const auto aircraft = torqueFree();
    auto sys = makeAircraftSystem(aircraft, "body12");
    Vector p = sys->defaultParameters();
    p.setZero();  // no controls, no thrust, g = 0
    Vector x = windToBodyState((Vector(8) << 1.2, -0.4, 0.7, 5 * kDeg, 2 * kDeg, 100.0, 10 * kDeg, 15 * kDeg).finished(),
                               0.2, 0, 0, 1000);
    auto invariants = [&](const Vector& s) {
        const MassProperties& m = aircraft->mass;
        Eigen::Matrix3d I;
        I << m.Ix_kgm2, 0, -m.Ixz_kgm2, 0, m.Iy_kgm2, 0, -m.Ixz_kgm2, 0, m.Iz_kgm2;
        const Eigen::Vector3d w(s[3], s[4], s[5]);
        const Eigen::Vector3d H = I * w + Eigen::Vector3d(m.engine_momentum_kgm2ps, 0, 0);
        // |H| is frame-independent; kinetic energy of the airframe rotation and translation.
        return Eigen::Vector3d(H.norm(), 0.5 * w.dot(I * w), s.head<3>().norm());
    };
    const Eigen::Vector3d before = invariants(x);
    x = rk4(*sys, x, p, 5.0, 1e-3);
    const Eigen::Vector3d after = invariants(x);
    EXPECT_NEAR(after[0], before[0], 1e-9 * before[0]);  // angular momentum
    EXPECT_NEAR(after[2], before[2], 1e-9 * before[2]);  // speed (force-free)
    // omega . (I omegadot) = -omega . (omega x H) = 0: the rotational energy of the airframe
    // is conserved too, rotor or not.
    EXPECT_NEAR(after[1], before[1], 1e-9 * before[1]);
    EXPECT_GT(std::abs(x[3] - 1.2), 1e-3);  // the rates did change (Ixz, rotor coupling)
}

TEST(Formulations, FreeFallConservesEnergyInWind8) {
    // No aerodynamics, no thrust: V^2/2 + g h is conserved; h follows h_dot = V sin(gamma).
    auto sys = makeAircraftSystem(torqueFree(), "wind8");
    Vector p = sys->defaultParameters();
    p.head<7>().setZero();
    Vector x(8);
    x << 0, 0, 0, 0, 0, 100.0, 20 * kDeg, 0;
    const double g = p[8], dt = 1e-3;
    double h = 0;
    const double e0 = 0.5 * x[5] * x[5];
    for (int k = 0; k < 3000; ++k) {
        Vector y(sys->outputs().size());
        const Vector x_old = x;
        x = rk4(*sys, x, p, dt, dt);
        sys->evaluateOutputs(x_old, p, y);
        const double hdot0 = y[2];
        sys->evaluateOutputs(x, p, y);
        h += 0.5 * dt * (hdot0 + y[2]);
    }
    EXPECT_NEAR(0.5 * x[5] * x[5] + g * h, e0, 1e-3 * e0);  // trapezoidal h: O(dt^2)
    Vector y(sys->outputs().size());
    sys->evaluateOutputs(x, p, y);
    EXPECT_LT(y[1], 20 * kDeg - 0.1);  // the path bends down (attitude theta stays: q = 0)
}

TEST(Formulations, GravityZeroWind8ReducesToWind6) {
    auto data = testing::syntheticAircraft();
    auto w8 = makeAircraftSystem(data, "wind8");
    auto w6 = makeAircraftSystem(data, "wind6");
    auto w5 = makeAircraftSystem(data, "wind5");
    std::mt19937 rng(5);
    const Vector x8 = randomWindState(rng, 8);
    Vector p8 = randomParameters(*w8, rng);
    p8[8] = 0.0;
    const Vector f8 = (*w8)(x8, p8);
    const Vector f6 = (*w6)(x8.head(6), p8.head(8));
    Vector p5(9);
    p5 << p8.head(8), x8[5];
    const Vector f5 = (*w5)(x8.head(5), p5);
    EXPECT_LT((f8.head(6) - f6).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((f8.head(5) - f5).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Formulations, UnknownFormulationAndBadDataAreInputErrors) {
    EXPECT_THROW(makeAircraftSystem(testing::syntheticAircraft(), "wind7"), InputError);
    auto bad = testing::syntheticAircraft();
    bad->mass.Iy_kgm2 = 0.0;
    EXPECT_THROW(makeAircraftSystem(bad, "wind8"), InputError);
    auto noaero = testing::syntheticAircraft();
    noaero->aerodynamics = nullptr;
    EXPECT_THROW(makeAircraftSystem(noaero, "body12"), InputError);
    auto alphadot = testing::syntheticAircraft();
    auto aero = testing::syntheticAerodynamics();
    aero->derivatives(4, kLinAlphaDot) = -3.0;
    alphadot->aerodynamics = aero;
    EXPECT_THROW(makeAircraftSystem(alphadot, "wind8"), InputError);
}

}  // namespace
}  // namespace spinscape::core
