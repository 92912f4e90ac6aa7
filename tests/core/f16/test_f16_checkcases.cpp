// NASA's 17 static check cases of the DAVE-ML F-16 model (checkcases_daveml_static.csv,
// tolerance 1e-6) through our F16Aerodynamics, and the loader's error handling.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "F16TestSupport.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/Variable.h"
#include "spinscape/core/models/ModelRegistry.h"
#include "ScratchFolder.h"

namespace spinscape::core {
namespace {

constexpr double kFt = 0.3048;

TEST(F16CheckCases, AllSeventeenReproduceNasaToTolerance) {
    const AircraftData a = testing::loadF16();
    const auto* base = dynamic_cast<const F16Aerodynamics*>(a.aerodynamics.get());
    ASSERT_NE(base, nullptr);
    const auto rows = testing::readCsvRows(testing::f16Dir() + "/checkcases_daveml_static.csv");
    ASSERT_EQ(rows.size(), 17u);
    const char* names[6] = {"CX", "CY", "CZ", "Cl", "Cm", "Cn"};
    for (const auto& row : rows) {
        auto num = [&](const char* k) { return std::stod(row.at(k)); };
        const F16Aerodynamics model(base->tables(), num("xcg_frac"));
        AeroState s;
        s.V_mps = num("vt_fps") * kFt;
        s.alpha_rad = num("alpha_deg") / kDegPerRad;
        s.beta_rad = num("beta_deg") / kDegPerRad;
        s.p_radps = num("p_rps"), s.q_radps = num("q_rps"), s.r_radps = num("r_rps");
        Controls u;
        u.delta_e_rad = num("el_deg") / kDegPerRad;
        u.delta_a_rad = num("ail_deg") / kDegPerRad;
        u.delta_r_rad = num("rdr_deg") / kDegPerRad;
        const AeroCoefficients c = model.coefficients(s, u, a.geometry);
        const double got[6] = {c.Cx, c.Cy, c.Cz, c.Cl, c.Cm, c.Cn};
        double worst = 0.0;
        for (int i = 0; i < 6; ++i) {
            const double err = std::abs(got[i] - num(names[i]));
            worst = std::max(worst, err);
            EXPECT_LE(err, num("tol")) << row.at("name") << " " << names[i] << " got " << got[i];
        }
        std::printf("[check case] %-22s max |error| = %.3g\n", row.at("name").c_str(), worst);
        EXPECT_FALSE(model.flags(s, u).outside_table) << row.at("name");
    }
}

TEST(F16CheckCases, BuiltinLoadsThroughTheRegistry) {
    const auto sys = loadModel("f16");
    ASSERT_NE(sys, nullptr);
    EXPECT_EQ(sys->stateCount(), 8);  // wind8 default
    const auto b12 = loadModel("f16", "body12");
    EXPECT_EQ(b12->stateCount(), 12);
    bool listed = false;
    for (const auto& m : listModels()) listed = listed || m.name == "f16";
    EXPECT_TRUE(listed);
}

TEST(F16CheckCases, FlagsLeavingTheTables) {
    const AircraftData a = testing::loadF16();
    AeroState s;
    s.V_mps = 150.0;
    Controls u;
    s.alpha_rad = 50.0 / kDegPerRad;
    const EvaluationFlags f = a.aerodynamics->flags(s, u);
    EXPECT_TRUE(f.outside_table);
    EXPECT_NE(f.detail.find("alpha"), std::string::npos) << f.detail;
    s.alpha_rad = 0.1;
    s.beta_rad = -31.0 / kDegPerRad;
    EXPECT_NE(a.aerodynamics->flags(s, u).detail.find("beta"), std::string::npos);
    s.beta_rad = 0.0;
    u.delta_e_rad = 25.0 / kDegPerRad;
    EXPECT_NE(a.aerodynamics->flags(s, u).detail.find("delta_e"), std::string::npos);
    // Clamped like DAVE-ML: beyond 45 deg the alpha tables hold their edge values.
    s.alpha_rad = 45.0 / kDegPerRad;
    u.delta_e_rad = 0.0;
    const AeroCoefficients at45 = a.aerodynamics->coefficients(s, u, a.geometry);
    s.alpha_rad = 47.0 / kDegPerRad;
    const AeroCoefficients at47 = a.aerodynamics->coefficients(s, u, a.geometry);
    EXPECT_DOUBLE_EQ(at45.Cz, at47.Cz);
    EXPECT_DOUBLE_EQ(at45.Cm, at47.Cm);
}

TEST(F16CheckCases, BadFilesNameTheProblem) {
    registerF16Aerodynamics();
    nlohmann::json root = readJsonFile(builtinModelFile("f16"));
    const auto dir = builtinModelFile("f16").parent_path();
    root["aerodynamics"]["xcg"] = 1.5;
    try {
        (void)parseAircraftData(root, dir, "f16.json");
        FAIL() << "xcg 1.5 accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/aerodynamics/xcg"), std::string::npos) << e.what();
    }
    root["aerodynamics"]["xcg"] = 0.35;
    root["aerodynamics"]["tables"]["CZ0"] = "no_such_file.csv";
    try {
        (void)parseAircraftData(root, dir, "f16.json");
        FAIL() << "missing table accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no_such_file.csv"), std::string::npos) << e.what();
    }
    root["aerodynamics"]["tables"]["CZ0"] = "cz_alpha.csv";
    root["aerodynamics"]["interpolation"] = "cubic";
    EXPECT_THROW((void)parseAircraftData(root, dir, "f16.json"), InputError);
}

TEST(F16CheckCases, MalformedCsvNamesFileAndLine) {
    const std::string dir = spinscape::testing::scratchFolder("f16_bad").string();
    std::filesystem::create_directories(dir);
    for (const auto& e : std::filesystem::directory_iterator(testing::f16Dir()))
        if (e.path().extension() == ".csv")
            std::filesystem::copy_file(e.path(), dir + "/" + e.path().filename().string(),
                                       std::filesystem::copy_options::overwrite_existing);
    {
        std::ofstream out(dir + "/cz_alpha.csv");
        out << "alpha_deg,cz0\n-10,0.77\n-5,abc\n0,-0.1\n";
    }
    try {
        (void)readF16Tables(dir, F16TableFiles{}, Interpolation::Linear);
        FAIL() << "bad cell accepted";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("cz_alpha.csv: line 3"), std::string::npos) << m;
    }
}

}  // namespace
}  // namespace spinscape::core
