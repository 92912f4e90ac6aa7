// HB detection must report only complex pairs crossing the imaginary axis. Two unstable real
// eigenvalues colliding into an unstable complex pair (UU -> L) change the number of unstable
// pairs without any eigenvalue crossing Re = 0; the old count-of-pairs test reported an HB
// there with omega ~ 0 and a huge l1 (F-111A wind8 at delta_e = -31.6 deg, ALFLEX rolling).

#include <gtest/gtest.h>

#include <cmath>

#include "NormalFormSystems.h"
#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/core/continuation/Stability.h"

namespace spinscape::core::continuation {
namespace {

using testing::vec;

constexpr double kA = 2.0;  // > sqrt(max mu) = 1: both eigenvalues unstable throughout

/// x' = A(mu) x with A(mu) = [[a, 1], [mu, a]] (eigenvalues a +- sqrt(mu): real for mu > 0,
/// complex for mu < 0, never on the imaginary axis), optionally with a decoupled stable focus
/// y' = [[-1, 2], [-2, -1]] y (eigenvalues -1 +- 2i) so a complex pair exists on both sides
/// of the collision, as on the aircraft branches.
std::shared_ptr<testing::LambdaSystem> collisionSystem(bool with_stable_focus) {
    const Eigen::Index n = with_stable_focus ? 4 : 2;
    std::vector<std::string> states{"x1", "x2"};
    if (with_stable_focus) states.insert(states.end(), {"y1", "y2"});
    auto jac = [n](const Vector&, const Vector& p, MatrixRef J) {
        J.setZero();
        J(0, 0) = kA;
        J(0, 1) = 1.0;
        J(1, 0) = p[0];
        J(1, 1) = kA;
        if (n == 4) {
            J(2, 2) = -1.0;
            J(2, 3) = 2.0;
            J(3, 2) = -2.0;
            J(3, 3) = -1.0;
        }
    };
    return std::make_shared<testing::LambdaSystem>(
        "collision", states, std::vector<std::string>{"mu"},
        [jac, n](const Vector& x, const Vector& p, VectorRef f) {
            Matrix J(n, n);
            jac(x, p, J);
            f = J * x;
        },
        jac,
        [n](const Vector& x, const Vector&, Eigen::Index, VectorRef d) {
            d.setZero();
            d[1] = x[0];
            (void)n;
        });
}

TEST(HopfDetection, RealCollisionIntoAnUnstablePairIsNotAHopfPoint) {
    for (bool focus : {false, true}) {
        auto sys = collisionSystem(focus);
        const Vector x0 = Vector::Zero(focus ? 4 : 2);
        ContinuationProblem problem = makeProblem(sys, "mu", vec({1.0}), x0, -1.0, 1.0);
        const Branch b = continueBranch(problem, ContinuationOptions{}, Direction::Backward);
        // Premise: the branch runs from mu = 1 (UU) to mu = -1 (L) through the collision.
        ASSERT_GT(b.points.size(), 5u);
        EXPECT_GT(b.points.front().parameter, 0.5) << "focus " << focus;
        EXPECT_LT(b.points.back().parameter, -0.5) << "focus " << focus;
        EXPECT_EQ(b.points.front().stability.label, "UU");
        EXPECT_EQ(b.points.back().stability.label, "L");
        for (const auto& sp : b.special_points) {
            EXPECT_NE(sp.type, SpecialPointType::HB)
                << "focus " << focus << ": HB at mu = " << sp.parameters[0]
                << " omega = " << sp.frequency << " l1 = " << sp.lyapunov;
        }
    }
}

TEST(HopfDetection, CountCriterionNeedsTheTotalUnstableCountToChange) {
    Stability uu, l, s, u, u_l;
    uu.n_unstable_real = 2;
    l.n_unstable_complex = 1;
    u.n_unstable_real = 1;
    u_l.n_unstable_real = 1;
    u_l.n_unstable_complex = 1;
    EXPECT_FALSE(complexPairMayHaveCrossed(uu, l));  // collision: total stays 2
    EXPECT_FALSE(complexPairMayHaveCrossed(l, uu));  // splitting
    EXPECT_TRUE(complexPairMayHaveCrossed(s, l));    // Hopf: total 0 -> 2
    EXPECT_TRUE(complexPairMayHaveCrossed(u_l, u));  // Hopf beside a real root: total 3 -> 1
    EXPECT_FALSE(complexPairMayHaveCrossed(uu, s));  // two real roots, no pair involved
}

TEST(HopfDetection, CriticalPairNeedsANonzeroFrequency) {
    Matrix F(2, 2);
    F << 0.0, 1.0, -4.0, 0.0;  // +-2i
    Eigen::VectorXcd mu(2);
    mu << std::complex<double>(0.0, 2.0), std::complex<double>(0.0, -2.0);
    EXPECT_LT(criticalPairOffset(mu, F), 1e-15);
    mu << std::complex<double>(1e-3, 2.0), std::complex<double>(1e-3, -2.0);
    EXPECT_NEAR(criticalPairOffset(mu, F), 1e-3 / std::abs(std::complex<double>(1e-3, 2.0)), 1e-15);
    // A collision of two real eigenvalues: a "pair" with omega ~ 0 is not a critical pair.
    mu << std::complex<double>(0.0, 1e-9), std::complex<double>(0.0, -1e-9);
    EXPECT_TRUE(std::isinf(criticalPairOffset(mu, F)));
    // Neutral saddle (+k, -k): no complex eigenvalue at all.
    mu << std::complex<double>(1.0, 0.0), std::complex<double>(-1.0, 0.0);
    EXPECT_TRUE(std::isinf(criticalPairOffset(mu, F)));
}

}  // namespace
}  // namespace spinscape::core::continuation
