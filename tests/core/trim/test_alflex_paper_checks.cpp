// What the ALFLEX model (the interpretation of issue 3) gives at the points seed 002 sec. 3
// describes. These print the findings for the report; they assert only what the numerics
// must guarantee (converged equilibria), never the paper's numbers (no tuning to prose).

#include <gtest/gtest.h>

#include <iostream>

#include "spinscape/core/models/ModelRegistry.h"
#include "spinscape/core/trim/TrimConditions.h"

namespace spinscape::core {
namespace {

constexpr double kDeg = 1.0 / kDegPerRad;

double maxRealPart(const TrimResult& r) {
    double m = -1e300;
    for (const auto& e : r.eigenvalues) m = std::max(m, e.real());
    return m;
}

Vector params(double delta_delta_e_deg, double delta_a_deg) {
    Vector p(3);
    p << (3.0 + delta_delta_e_deg) * kDeg, delta_a_deg * kDeg, 0.0;
    return p;
}

TEST(AlflexPaper, EquilibriaAtDeltaE4) {
    auto sys = loadModel("alflex");
    MultiStartOptions o;
    o.starts = 300;
    const auto found = multiStartEquilibria(*sys, params(4, 0), o);
    std::cout << "ALFLEX equilibria at (Delta delta_e, delta_a) = (4, 0) deg:\n";
    for (const auto& f : found) {
        EXPECT_LT(f.result.residual_norm, 1e-10);
        std::cout << "  p = " << f.result.x[2] / kDeg << " deg/s, q = " << f.result.x[3] / kDeg
                  << ", r = " << f.result.x[4] / kDeg << ", alpha = " << f.result.x[1] / kDeg
                  << " deg, beta = " << f.result.x[0] / kDeg << " deg, "
                  << (f.result.stable ? "stable" : "unstable") << " (max Re = " << maxRealPart(f.result)
                  << "), hits " << f.hits << (f.has_mirror ? ", +mirror" : "") << "\n";
    }
}

// Natural continuation in delta_a from the stable roll branch nearest +100 deg/s.
TEST(AlflexPaper, RollBranchVersusAileron) {
    auto sys = loadModel("alflex");
    MultiStartOptions o;
    o.starts = 300;
    const auto found = multiStartEquilibria(*sys, params(4, 0), o);
    // Each distinct equilibrium is kept once; a rolling one stands for its mirror image too.
    std::vector<TrimResult> candidates;
    for (const auto& f : found) {
        candidates.push_back(f.result);
        if (f.has_mirror) {
            candidates.push_back(f.result);
            candidates.back().x = sys->symmetries()[0].applyToState(f.result.x);
        }
    }
    const TrimResult* start = nullptr;
    for (const auto& c : candidates)
        if (c.stable && c.x[2] > 0 && (!start || std::abs(c.x[2] / kDeg - 100) < std::abs(start->x[2] / kDeg - 100)))
            start = &c;
    if (!start) {
        std::cout << "ALFLEX: no stable positive-roll equilibrium at (4, 0) deg\n";
        return;
    }
    std::cout << "ALFLEX roll branch from p = " << start->x[2] / kDeg << " deg/s at delta_a = 0:\n";
    for (double dir : {+1.0, -1.0}) {
        Vector x = start->x;
        bool was_stable = true;
        for (double da = 0.0; std::abs(da) <= 10.0; da += dir * 0.02) {
            const TrimResult r = trim(*sys, x, params(4, da), TrimSpec{});
            if (!(r.residual_norm < 1e-10) || (r.x - x).cwiseAbs().maxCoeff() > 0.2) {
                std::cout << "  branch lost (fold) near delta_a = " << da << " deg, last p = " << x[2] / kDeg
                          << " deg/s\n";
                // Where does the motion go? The stable equilibria at this aileron.
                const auto after = multiStartEquilibria(*sys, params(4, da), o);
                for (const auto& f : after)
                    if (f.result.stable)
                        std::cout << "    stable equilibrium there: p = " << f.result.x[2] / kDeg << " deg/s\n";
                break;
            }
            if (r.stable != was_stable) {
                std::cout << "  stability " << (r.stable ? "regained" : "lost") << " at delta_a = " << da
                          << " deg (p = " << r.x[2] / kDeg << " deg/s, eigenvalues:";
                for (const auto& e : r.eigenvalues) std::cout << " " << e.real() << (e.imag() >= 0 ? "+" : "") << e.imag() << "i";
                std::cout << ")\n";
                if (!r.stable) {
                    const auto there = multiStartEquilibria(*sys, params(4, da), o);
                    for (const auto& f : there)
                        if (f.result.stable)
                            std::cout << "    stable equilibrium there: p = " << f.result.x[2] / kDeg
                                      << " deg/s, alpha = " << f.result.x[1] / kDeg << " deg\n";
                }
            }
            was_stable = r.stable;
            x = r.x;
        }
    }
}

TEST(AlflexPaper, TrivialBranchStabilityVersusElevator) {
    auto sys = loadModel("alflex");
    Vector x = sys->defaultState();
    std::cout << "ALFLEX trivial branch (delta_a = 0), max Re(eigenvalue):\n";
    double previous = 0;
    bool first = true;
    for (double dde = -10.0; dde <= 10.0 + 1e-9; dde += 0.25) {
        const TrimResult r = trim(*sys, x, params(dde, 0), TrimSpec{});
        ASSERT_LT(r.residual_norm, 1e-10) << dde;
        EXPECT_NEAR(r.x[0], 0.0, 1e-9);  // symmetric: no roll on the trivial branch
        const double m = maxRealPart(r);
        if (!first && (m < 0) != (previous < 0))
            std::cout << "  stability boundary between Delta delta_e = " << dde - 0.25 << " and " << dde
                      << " deg (max Re " << previous << " -> " << m << ")\n";
        if (std::abs(std::fmod(dde, 2.0)) < 1e-9)
            std::cout << "  Delta delta_e = " << dde << ": alpha = " << r.x[1] / kDeg << " deg, q = " << r.x[3] / kDeg
                      << " deg/s, max Re = " << m << "\n";
        previous = m;
        first = false;
        x = r.x;
    }
}

}  // namespace
}  // namespace spinscape::core
