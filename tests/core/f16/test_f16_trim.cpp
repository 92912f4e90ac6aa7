// The published F-16 trims (Stevens, Lewis & Johnson 3rd ed. Tables 3.6-2, 3.6-3;
// trim_targets.csv) reproduced with our wind8 formulation and trim solver: an independent
// check of the aerodynamics, the equations of motion and the trim together.
//
// Setup as the book: Stevens & Lewis atmosphere, g = 32.17 ft/s^2, sea level, thrust along
// body x through the c.g. Our trim solves for the thrust; the throttle is the static
// inverse of the book's TGEAR/THRUST map at the trim Mach number (no power lag - at a trim
// the lag state equals the commanded power, so that is exact).
// Tolerance: the trim_targets.csv "oracle" columns are the book model re-solved and
// printed to 3-4 digits; we allow one unit of the last printed digit (rounding is half a
// unit). The book's printed columns differ from its own model by more than their digits
// (see below), so they get a looser, stated bound.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "F16TestSupport.h"
#include "spinscape/core/Variable.h"
#include "spinscape/core/models/AircraftFormulations.h"
#include "spinscape/core/trim/TrimConditions.h"

namespace spinscape::core {
namespace {

constexpr double kFt = 0.3048;
constexpr double kLbf = 4.4482216152605;

struct TrimOutcome {
    TrimResult r;
    double alpha_deg = 0, el_deg = 0, throttle = 0, beta = 0, phi = 0, thrust_lbf = 0;
    bool outside = false;
};

std::shared_ptr<AircraftData> f16At(double xcg, const std::string& cl_file = "cl_alpha_absbeta.csv") {
    registerF16Aerodynamics();
    nlohmann::json root = readJsonFile(builtinModelFile("f16"));
    root["aerodynamics"]["xcg"] = xcg;
    root["aerodynamics"]["tables"]["CL0"] = cl_file;
    auto a = std::make_shared<AircraftData>(parseAircraftData(root, builtinModelFile("f16").parent_path(), "f16.json"));
    a->atmosphere = std::make_shared<StevensLewisAtmosphere>();
    return a;
}

/// Level flight (bank NaN) or a level turn at bank_rad; beta_rad (turn only) replaces the
/// turn's beta = 0 condition by beta = beta_rad.
TrimOutcome trimF16(const std::shared_ptr<AircraftData>& a, double V_fps, double alpha_guess_deg, double bank_rad,
                    double beta_rad = 0.0) {
    auto sys = makeAircraftSystem(a, "wind8");
    Vector x = sys->defaultState(), p = sys->defaultParameters();
    x[sys->requireStateIndex("V")] = V_fps * kFt;
    x[sys->requireStateIndex("alpha")] = alpha_guess_deg / kDegPerRad;
    x[sys->requireStateIndex("theta")] = alpha_guess_deg / kDegPerRad;
    p[sys->requireParameterIndex("h")] = 0.0;
    p[sys->requireParameterIndex("thrust")] = 3000.0 * kLbf;
    TrimSpec spec{std::isnan(bank_rad) ? TrimCondition::Level : TrimCondition::Turn};
    spec.V_mps = V_fps * kFt;
    if (!std::isnan(bank_rad)) spec.bank_rad = bank_rad;
    TrimOutcome o;
    TrimProblem pr = makeTrimProblem(*sys, x, p, spec);
    if (beta_rad != 0.0) {
        const Eigen::Index ib = sys->requireStateIndex("beta");
        bool replaced = false;
        for (auto& c : pr.constraints)
            if (c.name == "beta") {
                c.residual = [ib, beta_rad](const Vector& xx, const Vector&) { return xx[ib] - beta_rad; };
                replaced = true;
            }
        EXPECT_TRUE(replaced) << "the turn trim has no beta condition";
    }
    o.r = solveTrim(pr);
    o.alpha_deg = o.r.x[sys->requireStateIndex("alpha")] * kDegPerRad;
    o.beta = o.r.x[sys->requireStateIndex("beta")];
    o.phi = o.r.x[sys->requireStateIndex("phi")];
    o.el_deg = o.r.p[sys->requireParameterIndex("delta_e")] * kDegPerRad;
    o.thrust_lbf = o.r.p[sys->requireParameterIndex("thrust")] / kLbf;
    const F16Engine engine(testing::f16Dir());
    o.throttle = engine.throttleForThrust(o.thrust_lbf, 0.0, V_fps / StevensLewisAtmosphere::speedOfSound_fps(0.0));
    o.outside = sys->flags(o.r.x, o.r.p).outside_table;
    return o;
}

double leadingNumber(const std::string& s) { return std::stod(s); }  // "45.6 deg" -> 45.6
double alphaDeg(const std::string& s) {
    return s.find("rad") != std::string::npos ? leadingNumber(s) * kDegPerRad : leadingNumber(s);
}
/// Half-units of the last printed digit of a number written as text ("0.173" -> 0.0005).
double lastDigit(const std::string& s) {
    const std::string num = s.substr(0, s.find(' '));
    const auto dot = num.find('.');
    if (dot == std::string::npos) return 1.0;
    const auto e = num.find_first_of("eE");
    const size_t decimals = (e == std::string::npos ? num.size() : e) - dot - 1;
    double u = std::pow(10.0, -static_cast<double>(decimals));
    if (e != std::string::npos) u *= std::pow(10.0, std::stod(num.substr(e + 1)));
    return u;
}

TEST(F16Trim, LevelFlightTable362AndXcgColumnsOfTable363) {
    const auto rows = testing::readCsvRows(testing::f16Dir() + "/trim_targets.csv");
    ASSERT_EQ(rows.size(), 20u);
    int checked = 0;
    for (const auto& row : rows) {
        if (std::stod(row.at("turn_rate_rps")) != 0.0) continue;
        const std::string name = row.at("case");
        const double V = std::stod(row.at("V_fps"));
        const double book_alpha = alphaDeg(row.at("book_alpha"));
        const bool rad = row.at("book_alpha").find("rad") != std::string::npos;
        const TrimOutcome o = trimF16(f16At(std::stod(row.at("xcg"))), V, book_alpha, std::nan(""));
        const double oa = alphaDeg(row.at("oracle_alpha")), oe = std::stod(row.at("oracle_el_deg"));
        const double ot = std::stod(row.at("oracle_thtl"));
        std::printf("[trim] %-13s %-9s alpha %8.4f deg (book %s, oracle %s)  el %8.4f deg (book %s)  "
                    "throttle %.4f (book %s)  thrust %.1f lbf  flags %d\n",
                    name.c_str(), toString(o.r.status).c_str(), o.alpha_deg, row.at("book_alpha").c_str(),
                    row.at("oracle_alpha").c_str(), o.el_deg, row.at("book_el_deg").c_str(), o.throttle,
                    row.at("book_thtl").c_str(), o.thrust_lbf, o.outside ? 1 : 0);
        if (name == "T362-130") {
            // alpha = 45.6 deg is beyond the 45 deg table end: the book extrapolates the end
            // segments linearly, we clamp as DAVE-ML. The book's trim is then not ours: either
            // no trim, or one that is flagged outside the tables or differs from the book.
            const bool matches_book = o.r.converged() && std::abs(o.alpha_deg - oa) < 0.01 &&
                                      std::abs(o.el_deg - oe) < 0.01 && !o.outside;
            EXPECT_FALSE(matches_book) << "clamped tables reproduced an extrapolated trim?";
            EXPECT_TRUE(!o.r.converged() || (o.outside && o.alpha_deg > 45.0))
                << "a clamped trim must lie beyond the alpha table and be flagged";
            std::printf("[trim] T362-130: %s (reason: %s)\n", o.r.converged() ? "converged" : "no trim",
                        o.r.reason.c_str());
            continue;
        }
        ASSERT_TRUE(o.r.converged()) << name << ": " << o.r.reason;
        EXPECT_FALSE(o.outside) << name;
        // Against the re-solved book model: one unit of the oracle's last printed digit.
        const double got_alpha = rad ? o.alpha_deg / kDegPerRad : o.alpha_deg;
        EXPECT_NEAR(got_alpha, leadingNumber(row.at("oracle_alpha")), lastDigit(row.at("oracle_alpha"))) << name;
        EXPECT_NEAR(o.el_deg, oe, lastDigit(row.at("oracle_el_deg"))) << name;
        EXPECT_NEAR(o.throttle, ot, lastDigit(row.at("oracle_thtl"))) << name;
        // Against the printed book: its columns are themselves off its model by up to
        // 0.034 deg of elevator (140 ft/s: -1.36 printed, -1.326 re-solved) and 3e-5 rad of
        // alpha (Table 3.6-3), so this is a looser sanity bound, not the validation.
        // Degrees: printed to 3 significant figures, but not always rounded from the book's
        // own model (640 ft/s: 0.742 printed, 0.743 re-solved) -> 1.5 units of the last
        // digit (a bound set after seeing that case; the oracle check above is the tight
        // one). Radians (Table 3.6-3): all three columns sit 3e-5 rad below the re-solved
        // model -> 4e-5.
        EXPECT_NEAR(o.alpha_deg, book_alpha, rad ? 4e-5 * kDegPerRad : 1.5 * lastDigit(row.at("book_alpha")))
            << name << " vs book";
        EXPECT_NEAR(o.el_deg, std::stod(row.at("book_el_deg")), 0.04) << name << " vs book";
        EXPECT_NEAR(o.throttle, std::stod(row.at("book_thtl")), 0.002) << name << " vs book";
        EXPECT_NEAR(o.beta, 0.0, 1e-9) << name;  // symmetric airframe at beta = 0: lateral trim is trivial
        ++checked;
    }
    EXPECT_EQ(checked, 18);
}

// Table 3.6-3 col. 4: coordinated level turn at psi_dot = 0.3 rad/s, 502 ft/s, xcg = 0.30.
// Our turn trim fixes the bank and beta = 0; the bank is found by the secant method on the
// psi_dot output. The book's coordination (zero lateral acceleration, Stevens & Lewis eq.
// 3.6-5) gives beta = 4.8e-4 rad instead of 0; at alpha = 14 deg that small sideslip moves
// the trim aileron by ~0.03 deg and the rudder by ~0.08 deg (through CL0, CN0, CY), so we
// impose the book's beta in place of beta = 0 (and check that beta = 0 does differ).
// Tolerances: 2 units of the book's last digit where the 2-digit beta (4.8e-4, i.e.
// +-1 %) does not dominate; aileron/rudder +-0.002 deg (beta's rounding moves them
// ~0.0005 deg); 1e-3 rad in phi, 5e-4 in throttle, 5e-4 rad in alpha, 0.005 deg el.
TEST(F16Trim, CoordinatedTurnTable363) {
    const auto rows = testing::readCsvRows(testing::f16Dir() + "/trim_targets.csv");
    const auto& row = rows.back();
    ASSERT_EQ(row.at("case"), "T363-turn");
    for (const char* cl : {"cl_alpha_absbeta_SL_listing.csv", "cl_alpha_absbeta.csv"}) {
        const auto a = f16At(0.30, cl);
        auto sys = makeAircraftSystem(a, "wind8");
        const Eigen::Index ipsi = [&] {
            for (size_t k = 0; k < sys->outputs().size(); ++k)
                if (sys->outputs()[k].name == "psi_dot") return static_cast<Eigen::Index>(k);
            return Eigen::Index{-1};
        }();
        ASSERT_GE(ipsi, 0);
        auto psiDot = [&](const TrimOutcome& o) {
            Vector y(static_cast<Eigen::Index>(sys->outputs().size()));
            sys->evaluateOutputs(o.r.x, o.r.p, y);
            return y[ipsi];
        };
        double b0 = 1.30, b1 = 1.36;
        const double beta_book = 4.8e-4;
        TrimOutcome o0 = trimF16(a, 502.0, 14.0, b0, beta_book), o1 = trimF16(a, 502.0, 14.0, b1, beta_book);
        for (int it = 0; it < 12 && std::abs(psiDot(o1) - 0.3) > 1e-12; ++it) {
            ASSERT_TRUE(o0.r.converged() && o1.r.converged()) << o1.r.reason;
            const double b2 = b1 - (psiDot(o1) - 0.3) * (b1 - b0) / (psiDot(o1) - psiDot(o0));
            b0 = b1, o0 = o1, b1 = b2;
            o1 = trimF16(a, 502.0, 14.0, b1, beta_book);
        }
        ASSERT_TRUE(o1.r.converged()) << o1.r.reason;
        EXPECT_NEAR(psiDot(o1), 0.3, 1e-9);
        auto sp = [&](const char* n) { return o1.r.p[sys->requireParameterIndex(n)]; };
        std::printf("[trim] T363-turn (%s): alpha %.5f rad (book 0.2485)  el %.4f deg (book -6.256)  throttle %.4f "
                    "(book 0.8499)  phi %.4f (book 1.367)  ail %.5f deg rdr %.4f deg (book 0.09891, -0.4218)\n",
                    cl, o1.alpha_deg / kDegPerRad, o1.el_deg, o1.throttle, o1.phi, sp("delta_a") * kDegPerRad,
                    sp("delta_r") * kDegPerRad);
        EXPECT_NEAR(o1.alpha_deg / kDegPerRad, 0.2485, 5e-4);
        EXPECT_NEAR(o1.el_deg, -6.256, 0.005);
        EXPECT_NEAR(o1.throttle, 0.8499, 5e-4);
        EXPECT_NEAR(o1.phi, 1.367, 1e-3);
        EXPECT_NEAR(o1.beta, beta_book, 1e-12);
        const bool sl = std::string(cl).find("SL") != std::string::npos;
        EXPECT_NEAR(sp("delta_a") * kDegPerRad, sl ? 0.09891 : 0.09354, 2e-3);
        EXPECT_NEAR(sp("delta_r") * kDegPerRad, sl ? -0.4218 : -0.4212, 2e-3);
        // With beta = 0 (our coordinated turn) the lateral trim is measurably different.
        const TrimOutcome z = trimF16(a, 502.0, 14.0, b1, 0.0);
        ASSERT_TRUE(z.r.converged());
        EXPECT_GT(std::abs(z.r.p[sys->requireParameterIndex("delta_r")] - sp("delta_r")) * kDegPerRad, 0.02);
    }
}

}  // namespace
}  // namespace spinscape::core
