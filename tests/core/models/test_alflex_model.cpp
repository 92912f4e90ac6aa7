// ALFLEX (seed 002): the file, the trivial trim, exact symmetry and Jacobians, the 5/7-state
// consistency, and bad files.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "spinscape/core/Error.h"
#include "spinscape/core/aircraft/ModelFileReader.h"
#include "spinscape/core/models/AlflexModel.h"
#include "spinscape/core/models/MomentBalance.h"
#include "spinscape/core/models/ModelRegistry.h"
#include "SpinscapeTestPaths.h"

namespace spinscape::core {
namespace {

constexpr double kDeg = 1.0 / kDegPerRad;
const std::filesystem::path kFile = std::filesystem::path(SPINSCAPE_RESOURCE_DIR) / "models/alflex/alflex.json";

TEST(Alflex, FileTranscribesTable1) {
    const AlflexData d = loadAlflexData(kFile);
    EXPECT_DOUBLE_EQ(d.mass_kg, 760.0);
    EXPECT_DOUBLE_EQ(d.Ixz, 10.4);
    EXPECT_NEAR(d.alpha0_rad, 8.18 * kDeg, 1e-15);
    EXPECT_NEAR(d.theta0_rad, -9.16 * kDeg, 1e-15);
    EXPECT_DOUBLE_EQ(d.Cl_p, -0.0070);     // per rad/s
    EXPECT_DOUBLE_EQ(d.Cn_delta_r, -0.0990);
    EXPECT_DOUBLE_EQ(d.Cy_r, 0.0);         // "all other derivatives are set equal to zero"
    // Table 1's C_z_alpha from CL, CD and their slopes at alpha0.
    EXPECT_NEAR(d.Cz_alpha(), -2.016 * std::cos(8.18 * kDeg) + 0.2387 * std::sin(8.18 * kDeg) -
                                  0.2714 * std::sin(8.18 * kDeg) - 0.0745 * std::cos(8.18 * kDeg), 1e-15);
}

TEST(Alflex, LevelFlightAtAlpha0IsTheTrivialTrim) {
    for (const char* f : {"alflex5", "alflex7"}) {
        auto sys = loadModel("alflex", f);
        const Vector x = sys->defaultState(), p = sys->defaultParameters();
        EXPECT_NEAR(p[0], 3.0 * kDeg, 1e-15);
        EXPECT_LT((*sys)(x, p).cwiseAbs().maxCoeff(), 1e-14) << f;
        // ... and not an equilibrium at another elevator.
        Vector p2 = p;
        p2[0] += 1.0 * kDeg;
        EXPECT_GT((*sys)(x, p2).cwiseAbs().maxCoeff(), 1e-3) << f;
    }
}

TEST(Alflex, MirrorSymmetryAndJacobiansAreExact) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> U(-1, 1);
    for (const char* f : {"alflex5", "alflex7"}) {
        auto sys = loadModel("alflex", f);
        const auto& S = sys->symmetries().at(0);
        for (int trial = 0; trial < 20; ++trial) {
            Vector x = sys->defaultState();
            for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += (i >= 2 && i <= 4 ? 3.0 : 0.5) * U(rng);
            Vector p(3);
            p << 10 * kDeg * U(rng), 10 * kDeg * U(rng), 5 * kDeg * U(rng);
            const Vector fx = (*sys)(x, p);
            const Vector fm = (*sys)(S.applyToState(x), S.applyToParameters(p));
            EXPECT_LT((fm - S.applyToState(fx)).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, fx.cwiseAbs().maxCoeff()));
            Matrix J(x.size(), x.size()), Jd(x.size(), x.size());
            sys->jacobianState(x, p, J);
            sys->DynamicalSystem::jacobianState(x, p, Jd);
            EXPECT_LT((J - Jd).cwiseAbs().maxCoeff(), 1e-7 * std::max(1.0, J.cwiseAbs().maxCoeff())) << f;
            Matrix Jp(x.size(), 3), Jpd(x.size(), 3);
            sys->jacobianParameters(x, p, Jp);
            sys->DynamicalSystem::jacobianParameters(x, p, Jpd);
            EXPECT_LT((Jp - Jpd).cwiseAbs().maxCoeff(), 1e-7 * std::max(1.0, Jp.cwiseAbs().maxCoeff())) << f;
        }
    }
}

// The state Jacobian is written by hand (AlflexSystem::stateJacobian): held to Richardson-
// extrapolated central differences (error O(h^4)) far from the trim, every entry, both
// formulations, including phi and theta near the Euler singularity's neighbourhood.
TEST(Alflex, HandWrittenJacobianEqualsExtrapolatedDifferences) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> U(-1, 1);
    for (const char* f : {"alflex5", "alflex7"}) {
        auto sys = loadModel("alflex", f);
        const Eigen::Index n = sys->stateCount();
        for (int trial = 0; trial < 30; ++trial) {
            Vector x(n), p(3);
            x.head(5) << 0.6 * U(rng), 0.3 + 0.8 * U(rng), 4.0 * U(rng), 2.0 * U(rng), 4.0 * U(rng);
            if (n == 7) x.tail(2) << 3.0 * U(rng), 1.3 * U(rng);
            p << 10 * kDeg * U(rng), 20 * kDeg * U(rng), 5 * kDeg * U(rng);
            Matrix J(n, n), Jf(n, n);
            Vector f(n);
            sys->jacobianState(x, p, J);
            sys->evaluateWithJacobian(x, p, f, Jf);
            EXPECT_EQ(J, Jf) << f;
            EXPECT_EQ(f, (*sys)(x, p));
            auto central = [&](Eigen::Index j, double h) {
                Vector xp = x, xm = x;
                xp[j] += h;
                xm[j] -= h;
                return Vector(((*sys)(xp, p) - (*sys)(xm, p)) / (2 * h));
            };
            for (Eigen::Index j = 0; j < n; ++j) {
                const double h = 1e-3;
                const Vector richardson = (4.0 * central(j, h / 2) - central(j, h)) / 3.0;
                for (Eigen::Index i = 0; i < n; ++i)
                    EXPECT_NEAR(J(i, j), richardson[i], 1e-9 * std::max(1.0, std::abs(richardson[i])))
                        << f << " df" << i << "/dx" << j << " trial " << trial;
            }
        }
    }
}

TEST(Alflex, SevenStateEqualsFiveStateAtTheReferenceAttitude) {
    auto s5 = loadModel("alflex", "alflex5");
    auto s7 = loadModel("alflex", "alflex7");
    Vector x5(5), p(3);
    x5 << 0.05, 12 * kDeg, 1.2, 0.3, -0.4;
    p << 5 * kDeg, 2 * kDeg, -1 * kDeg;
    Vector x7(7);
    x7 << x5, 0.0, -9.16 * kDeg;
    EXPECT_LT(((*s7)(x7, p).head(5) - (*s5)(x5, p)).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Alflex, EquationsMatchTheLinearisationOfEq14AtTheOrigin) {
    // At the trivial trim the exact Jacobian must equal eq. 14 with bar values zero
    // (the sin/cos entries are then exact): e.g. F(1,1) = y_beta, F(1,3) = sin(alpha0),
    // F(1,5) = y_r - cos(alpha0), F(2,2) = z_alpha, F(2,4) = 1.
    auto sys = loadModel("alflex");
    const AlflexData d = loadAlflexData(kFile);
    Matrix J(5, 5);
    sys->jacobianState(sys->defaultState(), sys->defaultParameters(), J);
    const double k = 0.5 * d.rho_kgpm3 * d.V_mps * d.S_m2 / d.mass_kg;  // qS/(mV)
    EXPECT_NEAR(J(0, 0), k * d.Cy_beta, 1e-12);
    EXPECT_NEAR(J(0, 2), std::sin(d.alpha0_rad), 1e-12);
    EXPECT_NEAR(J(0, 4), -std::cos(d.alpha0_rad), 1e-12);
    EXPECT_NEAR(J(1, 1), k * d.Cz_alpha(), 1e-12);
    EXPECT_NEAR(J(1, 3), 1.0, 1e-12);
    EXPECT_NEAR(J(1, 0), 0.0, 1e-12);  // -p-bar
    const double qSc = 0.5 * d.rho_kgpm3 * d.V_mps * d.V_mps * d.S_m2 * d.cbar_m;
    EXPECT_NEAR(J(3, 3), qSc * d.Cm_q / d.Iy, 1e-12);
}

TEST(Alflex, MomentBalanceAddsUp) {
    auto sys = loadModel("alflex");
    Vector x(5), p(3);
    x << 0.1, 20 * kDeg, 1.5, 0.2, 0.3;
    p << 7 * kDeg, 2 * kDeg, 1 * kDeg;
    const auto mb = momentBalance(*sys, x, p);
    ASSERT_TRUE(mb);
    const Vector f = (*sys)(x, p);
    EXPECT_NEAR(mb->pdot, f[2], 1e-12);
    EXPECT_NEAR(mb->qdot, f[3], 1e-12);
    EXPECT_NEAR(mb->rdot, f[4], 1e-12);
}

std::string errorOf(const std::string& text) {
    try {
        parseAlflexData(nlohmann::json::parse(text), "bad.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(Alflex, BadFilesNameThePathAndTheProblem) {
    nlohmann::json good = readJsonFile(kFile);
    auto mutate = [&](auto change) {
        nlohmann::json j = good;
        change(j);
        return errorOf(j.dump());
    };
    std::string e = mutate([](auto& j) { j["derivatives"]["Cl_q"] = {{"value", 1.0}, {"unit", "1/rad"}}; });
    EXPECT_NE(e.find("/derivatives/Cl_q"), std::string::npos) << e;
    e = mutate([](auto& j) { j["derivatives"]["Cl_p"]["unit"] = "1/rad"; });
    EXPECT_NE(e.find("/derivatives/Cl_p/unit"), std::string::npos) << e;
    e = mutate([](auto& j) { j["mass"]["unit"] = "stone"; });
    EXPECT_NE(e.find("unknown unit 'stone'"), std::string::npos) << e;
    e = mutate([](auto& j) { j.erase("inertia"); });
    EXPECT_NE(e.find("inertia"), std::string::npos) << e;
    e = mutate([](auto& j) { j["reference"]["theta0"]["value"] = -5.0; });
    EXPECT_NE(e.find("/reference/theta0"), std::string::npos) << e;
    e = mutate([](auto& j) { j["inertia"]["Iy"] = -1.0; });
    EXPECT_NE(e.find("/inertia/Iy"), std::string::npos) << e;
    {  // unknown keys are warnings, as in the other model kinds (docs/model-format.md)
        nlohmann::json j = good;
        j["colour"] = "red";
        const AlflexData d = parseAlflexData(j, "bad.json");
        ASSERT_EQ(d.warnings.size(), 1u);
        EXPECT_NE(d.warnings[0].find("colour"), std::string::npos) << d.warnings[0];
    }
    e = mutate([](auto& j) { j["derivatives"]["Cm_q"]["value"] = "x"; });
    EXPECT_NE(e.find("/derivatives/Cm_q/value"), std::string::npos) << e;
    // A missing derivative is an error, not a silent zero (issue 9 item 11).
    e = mutate([](auto& j) { j["derivatives"].erase("Cn_r"); });
    EXPECT_NE(e.find("/derivatives: missing derivative 'Cn_r'"), std::string::npos) << e;
    EXPECT_TRUE(mutate([](auto&) {}).empty());
}

}  // namespace
}  // namespace spinscape::core
