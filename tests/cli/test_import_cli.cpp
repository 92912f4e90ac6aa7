// JSBSim and DAVE-ML models through the real binary, as a user opens them: describe shows
// what was imported, trim, continue and simulate run on them, and a broken file is one
// line on stderr naming file, line and element, exit 2.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"

namespace {

namespace fs = std::filesystem;
using spinscape::testing::countLines;
using spinscape::testing::runProcess;

std::vector<std::string> spinscape(std::vector<std::string> args) {
    args.insert(args.begin(), SPINSCAPE_EXE);
    return args;
}

std::string resource(const std::string& relative) {
    return (fs::path(SPINSCAPE_TEST_DIR) / ".." / "resources" / relative).lexically_normal().string();
}

const std::string kJsbsim = "models/f16_jsbsim/f16_jsbsim.xml";
const std::string kDaveml = "models/f16_daveml/f16.json";

TEST(ImportCli, DescribeShowsWhatWasImported) {
    const auto j = runProcess(spinscape({"describe", "--model", resource(kJsbsim)}));
    ASSERT_EQ(j.exit_code, 0) << j.err;
    for (const char* piece : {"imported from JSBSim (f16_jsbsim.xml)", "tables:", "CX0 (f16_aerodynamics.xml:",
                              "aero/alpha-deg [-10 .. 45, 12 nodes]", "mapped properties:",
                              "fcs/elevator-pos-deg -> delta_e (deg)", "ignored:", "FCS not simulated",
                              "ROLL: aero/coefficient/Cl0"})
        EXPECT_NE(j.out.find(piece), std::string::npos) << piece << " not in:\n" << j.out;
    const auto d = runProcess(spinscape({"describe", "--model", resource(kDaveml)}));
    ASSERT_EQ(d.exit_code, 0) << d.err;
    for (const char* piece : {"imported from DAVE-ML (f16_aero.dml)", "check cases passed at load: 17", "Cm <- CM",
                              "ALPHA [deg] <- alpha", "XCG = 0.35"})
        EXPECT_NE(d.out.find(piece), std::string::npos) << piece << " not in:\n" << d.out;
}

TEST(ImportCli, TrimContinueAndSimulateBothFormats) {
    for (const std::string& model : {kJsbsim, kDaveml}) {
        const auto t = runProcess(spinscape({"trim", "--model", resource(model), "--condition", "level", "--set", "V=502",
                                             "--set", "h=0"}));
        ASSERT_EQ(t.exit_code, 0) << model << ": " << t.err;
        const auto tj = nlohmann::json::parse(t.out);
        EXPECT_EQ(tj.at("result").at("status"), "converged") << model;
        const double alpha = tj.at("result").at("state").at("alpha[deg]").get<double>();
        EXPECT_GT(alpha, 1.5) << model;  // about 2.1 deg at 502 ft/s, sea level
        EXPECT_LT(alpha, 2.8) << model;

        const fs::path csv = spinscape::testing::scratchFile("import_cli_sim.csv");
        fs::remove(csv);
        const auto s = runProcess(spinscape({"simulate", "--model", resource(model), "--init", "trim", "--set", "V=502",
                                             "--set", "h=0", "--duration", "2", "--output", csv.string()}));
        ASSERT_EQ(s.exit_code, 0) << model << ": " << s.err;
        std::ifstream in(csv);
        int lines = 0;
        for (std::string l; std::getline(in, l);) ++lines;
        EXPECT_GT(lines, 150) << model;
        fs::remove(csv);

        const fs::path branch = spinscape::testing::scratchFile("import_cli_branch.csv");
        fs::remove(branch);
        const auto c = runProcess(spinscape({"continue", "--model", resource(model), "--free", "delta_e=-6:0", "--set",
                                             "V=502", "--set", "h=0", "--start", "trim", "--condition", "level",
                                             "--both", "--output", branch.string()}));
        ASSERT_EQ(c.exit_code, 0) << model << ": " << c.err;
        std::ifstream bin(branch);
        int rows = 0;
        for (std::string l; std::getline(bin, l);) ++rows;
        EXPECT_GT(rows, 5) << model << "\n" << c.out;
        fs::remove(branch);
    }
}

TEST(ImportCli, BrokenFilesAreOneLineWithFileLineAndElement) {
    const fs::path dir = spinscape::testing::scratchFolder("import_cli_bad");
    fs::create_directories(dir);
    const fs::path bad = dir / "bad.xml";
    std::ofstream(bad) << "<?xml version=\"1.0\"?>\n<fdm_config name=\"x\">\n  <metrics>\n    <wingarea>abc</wingarea>\n"
                          "  </metrics>\n</fdm_config>\n";
    const auto r = runProcess(spinscape({"describe", "--model", bad.string()}));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(countLines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("bad.xml:4: /fdm_config[@name='x']/metrics/wingarea: 'abc' is not a finite number"), std::string::npos)
        << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    fs::remove_all(dir);
}

}  // namespace
