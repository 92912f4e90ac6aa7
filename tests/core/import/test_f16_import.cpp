// The built-in NASA F-16 re-expressed in JSBSim (resources/models/f16_jsbsim) and DAVE-ML
// (resources/models/f16_daveml) form: both imports reproduce NASA's 17 static check cases
// (tolerance 1e-6), equal the built-in coefficients and gradients everywhere, give the
// same published trims (Stevens, Lewis & Johnson Table 3.6-2) to the same digits, and the
// same equilibrium branch with the same special points.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "../f16/F16TestSupport.h"
#include "ImportTestSupport.h"
#include "spinscape/core/Variable.h"
#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/core/import/DavemlAerodynamics.h"
#include "spinscape/core/import/ImportReport.h"
#include "spinscape/core/import/JsbsimImporter.h"
#include "spinscape/core/io/ResourceDir.h"
#include "spinscape/core/models/AircraftFormulations.h"
#include "spinscape/core/trim/TrimConditions.h"

namespace spinscape::core {
namespace {

namespace fs = std::filesystem;
constexpr double kFt = 0.3048;
constexpr double kLbf = 4.4482216152605;

fs::path models() { return resourceDir() / "models"; }

std::string readText(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// The JSBSim F-16 with its c.g. at xcg (fraction of cbar): a copy with the CG location moved.
AircraftData jsbsimF16(double xcg) {
    const fs::path src = models() / "f16_jsbsim";
    if (xcg == 0.35) return importJsbsim(src / "f16_jsbsim.xml");
    const auto dir = testing::freshDir("f16_jsb_" + std::to_string(static_cast<int>(std::lround(xcg * 1000))));
    std::string text = readText(src / "f16_jsbsim.xml");
    const std::string cg = "<location name=\"CG\" unit=\"IN\"><x>";
    const auto at = text.find(cg) + cg.size();
    text.replace(at, text.find('<', at) - at, std::to_string(xcg * 11.32 * 12.0));
    testing::writeFile(dir / "f16_jsbsim.xml", text);
    fs::copy_file(src / "f16_aerodynamics.xml", dir / "f16_aerodynamics.xml");
    return importJsbsim(dir / "f16_jsbsim.xml");
}

/// The DAVE-ML F-16 with XCG = xcg.
AircraftData davemlF16(double xcg) {
    registerDavemlAerodynamics();
    const fs::path file = models() / "f16_daveml" / "f16.json";
    nlohmann::json root = readJsonFile(file);
    root["aerodynamics"]["constants"]["XCG"] = xcg;
    return parseAircraftData(root, file.parent_path(), "f16.json");
}

AircraftData builtinF16(double xcg) {
    registerF16Aerodynamics();
    nlohmann::json root = readJsonFile(builtinModelFile("f16"));
    root["aerodynamics"]["xcg"] = xcg;
    return parseAircraftData(root, builtinModelFile("f16").parent_path(), "f16.json");
}

struct Format {
    const char* name;
    AircraftData (*load)(double);
};
const Format kFormats[] = {{"JSBSim", jsbsimF16}, {"DAVE-ML", davemlF16}};

TEST(F16Import, BothFormatsReproduceNasasSeventeenCheckCases) {
    const auto rows = testing::readCsvRows(testing::f16Dir() + "/checkcases_daveml_static.csv");
    ASSERT_EQ(rows.size(), 17u);
    const char* names[6] = {"CX", "CY", "CZ", "Cl", "Cm", "Cn"};
    for (const Format& f : kFormats) {
        double worst = 0.0, worst_vs_builtin = 0.0;
        for (const auto& row : rows) {
            auto num = [&](const char* k) { return std::stod(row.at(k)); };
            const AircraftData a = f.load(num("xcg_frac")), b = builtinF16(num("xcg_frac"));
            AeroState s;
            s.V_mps = num("vt_fps") * kFt;
            s.alpha_rad = num("alpha_deg") / kDegPerRad, s.beta_rad = num("beta_deg") / kDegPerRad;
            s.p_radps = num("p_rps"), s.q_radps = num("q_rps"), s.r_radps = num("r_rps");
            Controls u;
            u.delta_e_rad = num("el_deg") / kDegPerRad, u.delta_a_rad = num("ail_deg") / kDegPerRad;
            u.delta_r_rad = num("rdr_deg") / kDegPerRad;
            const AeroCoefficients c = a.aerodynamics->coefficients(s, u, a.geometry);
            const AeroCoefficients r = b.aerodynamics->coefficients(s, u, b.geometry);
            const double got[6] = {c.Cx, c.Cy, c.Cz, c.Cl, c.Cm, c.Cn}, ref[6] = {r.Cx, r.Cy, r.Cz, r.Cl, r.Cm, r.Cn};
            for (int i = 0; i < 6; ++i) {
                worst = std::max(worst, std::abs(got[i] - num(names[i])));
                worst_vs_builtin = std::max(worst_vs_builtin, std::abs(got[i] - ref[i]));
                EXPECT_LE(std::abs(got[i] - num(names[i])), num("tol")) << f.name << " " << row.at("name") << " " << names[i];
                EXPECT_NEAR(got[i], ref[i], 1e-13) << f.name << " " << row.at("name") << " " << names[i];
            }
            EXPECT_FALSE(a.aerodynamics->flags(s, u).outside_table);
        }
        std::printf("[f16 import] %-7s 17 check cases: max |error| %.3g vs NASA, %.3g vs built-in\n", f.name, worst,
                    worst_vs_builtin);
    }
    // The DAVE-ML file also ran them itself at load (its checkData).
    const AircraftData d = davemlF16(0.35);
    const auto sys = makeAircraftSystem(std::make_shared<AircraftData>(d), "wind8");
    EXPECT_EQ(importReportOf(*sys)->check_cases, 17);
}

TEST(F16Import, CoefficientsAndGradientsEqualTheBuiltInEverywhere) {
    const AircraftData b = builtinF16(0.3);
    unsigned seed = 99u;
    auto U = [&](double lo, double hi) {
        seed = seed * 1664525u + 1013904223u;
        return lo + (hi - lo) * ((seed >> 8) & 0xffffff) / 16777215.0;
    };
    for (const Format& f : kFormats) {
        const AircraftData a = f.load(0.3);
        double worst = 0.0, worst_g = 0.0;
        for (int k = 0; k < 2000; ++k) {
            AeroState s;
            Controls u;
            // Beyond the tables too (clamped alike), and beta through 0.
            s.alpha_rad = U(-15, 50) / kDegPerRad, s.beta_rad = U(-35, 35) / kDegPerRad;
            s.p_radps = U(-2, 2), s.q_radps = U(-1, 1), s.r_radps = U(-1, 1), s.V_mps = U(40, 300);
            u.delta_e_rad = U(-26, 26) / kDegPerRad, u.delta_a_rad = U(-21, 21) / kDegPerRad;
            u.delta_r_rad = U(-30, 30) / kDegPerRad;
            if (k % 10 == 0) s.beta_rad = 0.0;  // the sgn(beta) |beta| corner
            AeroCoefficientGradient ga, gb;
            const AeroCoefficients c = a.aerodynamics->coefficientsWithGradient(s, u, a.geometry, ga);
            const AeroCoefficients r = b.aerodynamics->coefficientsWithGradient(s, u, b.geometry, gb);
            const double d[6] = {c.Cx - r.Cx, c.Cy - r.Cy, c.Cz - r.Cz, c.Cl - r.Cl, c.Cm - r.Cm, c.Cn - r.Cn};
            for (double x : d) worst = std::max(worst, std::abs(x));
            if (s.beta_rad == 0.0) {
                // On the beta = 0 breakpoint of DLDA..DNDR the slope is one-sided. The imports'
                // degree axes land exactly on the node and take the right-hand cell; the
                // built-in's radian axes may round into the left one. So at beta = 0 the
                // imports' d/dbeta is checked against the built-in's right-hand difference.
                AeroState sr = s;
                sr.beta_rad = 1e-7;
                const AeroCoefficients rr = b.aerodynamics->coefficients(sr, u, b.geometry);
                const double right[6] = {rr.Cx - r.Cx, rr.Cy - r.Cy, rr.Cz - r.Cz, rr.Cl - r.Cl, rr.Cm - r.Cm, rr.Cn - r.Cn};
                for (int i = 0; i < 6; ++i) EXPECT_NEAR(ga.d(i, kAeroBeta), right[i] / 1e-7, 1e-6) << f.name << " " << i;
                ga.d.col(kAeroBeta).setZero();
                gb.d.col(kAeroBeta).setZero();
            }
            const double eg = (ga.d - gb.d).cwiseAbs().maxCoeff() / (1.0 + gb.d.cwiseAbs().maxCoeff());
            if (eg > 1e-12) {
                Eigen::Index ii, jj;
                (ga.d - gb.d).cwiseAbs().maxCoeff(&ii, &jj);
                ADD_FAILURE() << f.name << " gradient (" << ii << ", " << jj << "): " << ga.d(ii, jj) << " vs " << gb.d(ii, jj)
                              << " at alpha " << s.alpha_rad * kDegPerRad << " beta " << s.beta_rad * kDegPerRad << " de "
                              << u.delta_e_rad * kDegPerRad << " da " << u.delta_a_rad * kDegPerRad << " dr "
                              << u.delta_r_rad * kDegPerRad;
            }
            worst_g = std::max(worst_g, eg);
            EXPECT_EQ(a.aerodynamics->flags(s, u).outside_table, b.aerodynamics->flags(s, u).outside_table);
        }
        std::printf("[f16 import] %-7s 2000 points: max |dC| %.3g, max relative |d grad| %.3g\n", f.name, worst, worst_g);
        EXPECT_LT(worst, 1e-13) << f.name;
        EXPECT_LT(worst_g, 1e-12) << f.name;
    }
}

// Level trims of Table 3.6-2 as test_f16_trim does them (book atmosphere and g).
struct Trim {
    TrimResult r;
    double alpha_deg = 0, el_deg = 0, thrust_lbf = 0;
};

Trim trimLevel(AircraftData a, double V_fps, double bank_rad = std::nan("")) {
    a.atmosphere = std::make_shared<StevensLewisAtmosphere>();
    a.g_mps2 = 32.17 * kFt;
    auto sys = makeAircraftSystem(std::make_shared<AircraftData>(std::move(a)), "wind8");
    Vector x = sys->defaultState(), p = sys->defaultParameters();
    x[sys->requireStateIndex("V")] = V_fps * kFt;
    x[sys->requireStateIndex("alpha")] = 0.1;
    x[sys->requireStateIndex("theta")] = 0.1;
    p[sys->requireParameterIndex("h")] = 0.0;
    p[sys->requireParameterIndex("g")] = 32.17 * kFt;
    p[sys->requireParameterIndex("thrust")] = 3000.0 * kLbf;
    TrimSpec spec;
    spec.condition = std::isnan(bank_rad) ? TrimCondition::Level : TrimCondition::Turn;
    spec.V_mps = V_fps * kFt;
    if (!std::isnan(bank_rad)) spec.bank_rad = bank_rad;
    Trim t;
    t.r = solveTrim(makeTrimProblem(*sys, x, p, spec));
    t.alpha_deg = t.r.x[sys->requireStateIndex("alpha")] * kDegPerRad;
    t.el_deg = t.r.p[sys->requireParameterIndex("delta_e")] * kDegPerRad;
    t.thrust_lbf = t.r.p[sys->requireParameterIndex("thrust")] / kLbf;
    return t;
}

TEST(F16Import, PublishedLevelTrimsToTheSameDigits) {
    const auto rows = testing::readCsvRows(testing::f16Dir() + "/trim_targets.csv");
    const F16Engine engine(testing::f16Dir());
    int checked = 0;
    for (const auto& row : rows) {
        if (std::stod(row.at("turn_rate_rps")) != 0.0 || row.at("case") == "T362-130") continue;
        const double V = std::stod(row.at("V_fps")), xcg = std::stod(row.at("xcg"));
        const Trim ref = trimLevel(builtinF16(xcg), V);
        ASSERT_TRUE(ref.r.converged()) << row.at("case");
        for (const Format& f : kFormats) {
            const Trim t = trimLevel(f.load(xcg), V);
            ASSERT_TRUE(t.r.converged()) << f.name << " " << row.at("case") << ": " << t.r.reason;
            EXPECT_NEAR(t.alpha_deg, ref.alpha_deg, 1e-9) << f.name << " " << row.at("case");
            EXPECT_NEAR(t.el_deg, ref.el_deg, 1e-9) << f.name << " " << row.at("case");
            EXPECT_NEAR(t.thrust_lbf, ref.thrust_lbf, 1e-6) << f.name << " " << row.at("case");
            // and so to the oracle's printed digits, as the built-in (test_f16_trim)
            const std::string oa = row.at("oracle_alpha");
            const bool rad = oa.find("rad") != std::string::npos;
            const double got_alpha = rad ? t.alpha_deg / kDegPerRad : t.alpha_deg;
            const std::string num = oa.substr(0, oa.find(' '));
            const double unit = std::pow(10.0, -static_cast<double>(num.size() - num.find('.') - 1));
            EXPECT_NEAR(got_alpha, std::stod(num), unit) << f.name << " " << row.at("case");
            const double thr = engine.throttleForThrust(t.thrust_lbf, 0.0, V / StevensLewisAtmosphere::speedOfSound_fps(0.0));
            EXPECT_NEAR(thr, std::stod(row.at("oracle_thtl")), row.at("oracle_thtl").size() > 5 ? 1e-4 : 1e-3)
                << f.name << " " << row.at("case");
        }
        ++checked;
    }
    EXPECT_EQ(checked, 18);
}

// Table 3.6-3 col. 4 (xcg 0.30, 502 ft/s) at the book's bank of 1.367 rad: a level turn
// exercises every coefficient and the gyroscopic terms. (The book's turn itself, with its
// bank found for psi_dot = 0.3 rad/s and its beta, is test_f16_trim's; equal trims here
// carry that validation over.) JSBSim's file cannot state the
// engine rotor, so its import gets the built-in's 160 slug ft^2/s here to compare.
TEST(F16Import, CoordinatedTurnOfTable363EqualsTheBuiltIn) {
    const Trim ref = trimLevel(builtinF16(0.30), 502.0, 1.367);
    ASSERT_TRUE(ref.r.converged()) << ref.r.reason;
    for (const Format& f : kFormats) {
        AircraftData a = f.load(0.30);
        a.mass.engine_momentum_kgm2ps = builtinF16(0.30).mass.engine_momentum_kgm2ps;
        const Trim t = trimLevel(a, 502.0, 1.367);
        ASSERT_TRUE(t.r.converged()) << f.name << ": " << t.r.reason;
        EXPECT_NEAR(t.alpha_deg, ref.alpha_deg, 1e-9) << f.name;
        EXPECT_NEAR(t.el_deg, ref.el_deg, 1e-9) << f.name;
        EXPECT_NEAR(t.thrust_lbf, ref.thrust_lbf, 1e-6) << f.name;
        EXPECT_LT((t.r.x - ref.r.x).cwiseAbs().maxCoeff(), 1e-10) << f.name;
        EXPECT_LT((t.r.p - ref.r.p).cwiseAbs().maxCoeff(), 1e-7) << f.name;
        std::printf("[f16 import] %-7s turn at bank 1.367: alpha %.6f rad, el %.4f deg, thrust %.1f lbf\n", f.name,
                    t.alpha_deg / kDegPerRad, t.el_deg, t.thrust_lbf);
    }
}

TEST(F16Import, TheSameBranchAndSpecialPoints) {
    // delta_e continuation from the 502 ft/s trim (wind8, thrust fixed), as the workstation
    // would run it; JSBSim's direct thruster has no rotor, so the reference drops it too.
    for (const Format& f : kFormats) {
        AircraftData ref_data = builtinF16(0.35);
        AircraftData imp = f.load(0.35);
        if (std::string(f.name) == "JSBSim") ref_data.mass.engine_momentum_kgm2ps = 0.0;
        EXPECT_EQ(imp.mass.engine_momentum_kgm2ps, ref_data.mass.engine_momentum_kgm2ps) << f.name;
        std::vector<continuation::Branch> branches;
        for (AircraftData* a : {&ref_data, &imp}) {
            const Trim t = trimLevel(*a, 502.0);
            ASSERT_TRUE(t.r.converged());
            a->atmosphere = std::make_shared<StevensLewisAtmosphere>();
            const std::shared_ptr<const DynamicalSystem> sys = makeAircraftSystem(std::make_shared<AircraftData>(*a), "wind8");
            continuation::ContinuationOptions o;
            o.scaling = continuation::ScalingMode::Display;
            o.ds = 0.2, o.ds_max = 1.0, o.max_steps = 400;
            const auto problem = continuation::makeProblem(sys, "delta_e", t.r.p, t.r.x, -20 / kDegPerRad, 10 / kDegPerRad);
            branches.push_back(continuation::continueBothDirections(problem, o));
        }
        const auto& b0 = branches[0];
        const auto& b1 = branches[1];
        ASSERT_EQ(b0.points.size(), b1.points.size()) << f.name;
        double worst = 0.0;
        for (size_t k = 0; k < b0.points.size(); ++k) {
            worst = std::max(worst, std::abs(b0.points[k].parameter - b1.points[k].parameter));
            worst = std::max(worst, (b0.points[k].state - b1.points[k].state).cwiseAbs().maxCoeff());
            EXPECT_EQ(b0.points[k].stability.label, b1.points[k].stability.label) << f.name << " point " << k;
        }
        ASSERT_EQ(b0.special_points.size(), b1.special_points.size()) << f.name;
        for (size_t k = 0; k < b0.special_points.size(); ++k) {
            EXPECT_EQ(b0.special_points[k].type, b1.special_points[k].type);
            EXPECT_NEAR(b0.special_points[k].parameters[b0.free_parameter], b1.special_points[k].parameters[b1.free_parameter], 1e-8);
        }
        std::printf("[f16 import] %-7s branch: %zu points, %zu special points, max |difference| %.3g\n", f.name,
                    b0.points.size(), b0.special_points.size(), worst);
        EXPECT_LT(worst, 1e-8) << f.name;
    }
}

}  // namespace
}  // namespace spinscape::core
