// Cn_beta,dyn and LCDP of the F-111A from the static tables (Warley sec. III, Table 1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "F111aCsv.h"
#include "spinscape/core/aircraft/AircraftLoader.h"
#include "spinscape/core/aircraft/DirectionalStability.h"

using namespace spinscape::core;
using f111a_test::value1;
using f111a_test::value2;

namespace {
constexpr double kDeg = 1.0 / kDegPerRad;

AircraftData load(Interpolation i) {
    AircraftLoadOptions o;
    o.interpolation = i;
    return loadAircraftData(builtinModelFile("f111a"), o);
}
}  // namespace

TEST(DirectionalStability, MatchesHandComputationFromTheCsvAtATableNode) {
    // Linear tables, central difference over one beta step (+-10 deg) at alpha = 30 deg (row 8).
    const AircraftData a = load(Interpolation::Linear);
    DirectionalStabilityOptions o;
    o.beta_step_rad = 10 * kDeg;
    const auto p = directionalStability(*a.aerodynamics, a.geometry, a.mass, 30 * kDeg, o);
    const double cnb = (value2("Cn", 8, 5) - value2("Cn", 8, 3)) / (20 * kDeg);
    const double clb = (value2("Cl", 8, 5) - value2("Cl", 8, 3)) / (20 * kDeg);
    EXPECT_NEAR(p.Cn_beta, cnb, 1e-12);
    EXPECT_NEAR(p.Cl_beta, clb, 1e-12);
    EXPECT_NEAR(p.Cn_beta_dyn, cnb * std::cos(30 * kDeg) - 351500.0 / 50000.0 * clb * std::sin(30 * kDeg), 1e-12);
    const double cnda = value1("Cnda", 8) * kDegPerRad, clda = value1("Clda", 8) * kDegPerRad;
    EXPECT_NEAR(p.Cn_delta_a, cnda, 1e-12);
    EXPECT_NEAR(p.LCDP, cnb - clb * cnda / clda, 1e-12);
}

TEST(DirectionalStability, CnBetaDynChangesSignBetween25And35Deg) {
    // Warley Table 1: the sign change is near 30.4 deg (from simulation). Reported, not tuned.
    struct Case {
        Interpolation interpolation;
        double beta_step_deg;
        const char* label;
    };
    const Case cases[] = {{Interpolation::Linear, 10.0, "linear, central +-10 deg"},
                          {Interpolation::Linear, 0.0, "linear, slope of the cell 0..10 deg"},
                          {Interpolation::Spline, 0.0, "spline, analytic"},
                          {Interpolation::Monotone, 0.0, "monotone, analytic"}};
    for (const Case& c : cases) {
        const AircraftData a = load(c.interpolation);
        DirectionalStabilityOptions o;
        o.beta_step_rad = c.beta_step_deg * kDeg;
        const auto dyn = findStabilitySignChanges(*a.aerodynamics, a.geometry, a.mass, StabilityQuantity::CnBetaDyn,
                                                  -10 * kDeg, 90 * kDeg, 0.25 * kDeg, o);
        const auto lcdp = findStabilitySignChanges(*a.aerodynamics, a.geometry, a.mass, StabilityQuantity::LCDP,
                                                   -10 * kDeg, 90 * kDeg, 0.25 * kDeg, o);
        const auto cnb = findStabilitySignChanges(*a.aerodynamics, a.geometry, a.mass, StabilityQuantity::CnBeta,
                                                  -10 * kDeg, 90 * kDeg, 0.25 * kDeg, o);
        std::string text = std::string(c.label) + ": Cn_beta,dyn sign changes at";
        int in_range = 0;
        for (const auto& s : dyn) {
            char b[64];
            std::snprintf(b, sizeof b, " %.2f%s", s.alpha_rad * kDegPerRad, s.direction > 0 ? "(+)" : "(-)");
            text += b;
            if (s.alpha_rad > 25 * kDeg && s.alpha_rad < 35 * kDeg && s.direction < 0) ++in_range;
        }
        auto append = [&text](const char* title, const std::vector<StabilitySignChange>& list) {
            text += title;
            for (const auto& s : list) {
                char b[32];
                std::snprintf(b, sizeof b, " %.2f", s.alpha_rad * kDegPerRad);
                text += b;
            }
        };
        append("; Cn_beta at", cnb);
        append("; LCDP at", lcdp);
        std::printf("%s\n", text.c_str());
        RecordProperty(c.label, text);
        EXPECT_EQ(in_range, 1) << text;
        // Stable (positive) below the break: at 20 deg.
        EXPECT_GT(directionalStability(*a.aerodynamics, a.geometry, a.mass, 20 * kDeg, o).Cn_beta_dyn, 0.0) << c.label;
    }
}
