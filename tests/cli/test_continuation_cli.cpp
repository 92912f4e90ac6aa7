// `spinscape continue`, `curve` and `map` through the real binary on normal forms with known
// answers: the fold's LP at mu = 0, the cusp's fold curve 4a^3 + 27b^2 = 0, the cusp's
// equilibrium counts; bad options give a non-zero exit and one line naming the option.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "CsvTable.h"
#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"

namespace fs = std::filesystem;
using spinscape::testing::countLines;
using spinscape::testing::runProcess;
using spinscape::testing::CsvTable;
using spinscape::testing::readCsvTable;
using spinscape::testing::splitCsvLine;

namespace {

fs::path scratch(const std::string& name) {
    static const fs::path dir = spinscape::testing::scratchFolder("contcli");
    return dir / name;
}

std::vector<std::string> cmd(std::vector<std::string> a) {
    a.insert(a.begin(), SPINSCAPE_EXE);
    return a;
}

nlohmann::json readJson(const fs::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
}

TEST(ContinuationCli, FoldLimitPointInCsvAndJson) {
    const auto csv = scratch("fold.csv"), json = scratch("fold.json");
    const auto r = runProcess(cmd({"continue", "--model", "fold", "--free", "mu=-1:1", "--start", "default", "--both",
                                   "--output", csv.string(), "--special", json.string()}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(countLines(r.out), 1) << r.out;
    EXPECT_NE(r.out.find("LP mu="), std::string::npos) << r.out;
    const CsvTable c = readCsvTable(csv);
    ASSERT_GT(c.rows.size(), 15u);  // one row per point (special points no longer repeat rows)
    const auto imu = c.column("mu[1]"), ix = c.column("x[1]"), ist = c.column("stability");
    c.column("n_unstable_real");
    c.column("n_unstable_complex");
    for (const auto& row : c.rows) {
        const double mu = std::stod(row[imu]), x = std::stod(row[ix]);
        EXPECT_NEAR(mu - x * x, 0.0, 1e-8);
        if (std::abs(x) > 1e-6) {
            EXPECT_EQ(row[ist], x > 0 ? "S" : "U");  // x' = mu - x^2: x > 0 stable
        }
    }
    const auto j = readJson(json);
    bool lp = false;
    for (const auto& sp : j.at("special_points"))
        if (sp.at("type") == "LP") {
            lp = true;
            EXPECT_NEAR(sp.at("parameters")[0].get<double>(), 0.0, 1e-8);
            EXPECT_NEAR(sp.at("state")[0].get<double>(), 0.0, 1e-4);
            EXPECT_TRUE(sp.at("converged").get<bool>());
        }
    EXPECT_TRUE(lp);
    EXPECT_EQ(j.at("run").at("model"), "fold");
    EXPECT_TRUE(j.contains("branches"));
}

// Issue 9 items 5 and 9: the steps land exactly on mu = 0; the HB is reported there, the
// point is not labelled S, and the CSV has one row per point with unique, ordered indices.
TEST(ContinuationCli, HopfLandedOnExactlyIsReportedAndEachPointIsOneRow) {
    const auto csv = scratch("hopf.csv"), json = scratch("hopf.json");
    const auto r = runProcess(cmd({"continue", "--model", "hopf", "--free", "mu=-1:1", "--output", csv.string(),
                                   "--special", json.string()}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("HB mu=0"), std::string::npos) << r.out;
    const CsvTable c = readCsvTable(csv);
    const auto j = readJson(json);
    const auto& points = j.at("branches").at(0).at("points");
    ASSERT_EQ(c.rows.size(), points.size());
    const auto iidx = c.column("index"), isp = c.column("special"), ist = c.column("stability"),
               imu = c.column("mu[1]");
    int hb_rows = 0;
    for (std::size_t i = 0; i < c.rows.size(); ++i) {
        EXPECT_EQ(c.rows[i][iidx], std::to_string(i));
        if (c.rows[i][isp] == "HB") {
            ++hb_rows;
            EXPECT_NEAR(std::stod(c.rows[i][imu]), 0.0, 1e-12);
            EXPECT_EQ(c.rows[i][ist], "C");
        }
    }
    EXPECT_EQ(hb_rows, 1);
    EXPECT_EQ(c.rows.back()[isp], "EP");
    for (const auto& sp : j.at("special_points")) {
        const std::size_t k = sp.at("point_index").get<std::size_t>();
        ASSERT_LT(k, c.rows.size());
        EXPECT_EQ(c.rows[k][isp], sp.at("type").get<std::string>());
    }
}

TEST(ContinuationCli, StartOnThePitchforkReportsTheBranchPoint) {
    const auto csv = scratch("pitchfork.csv");
    const auto r = runProcess(cmd({"continue", "--model", "pitchfork", "--free", "mu=-1:1", "--set", "mu=0",
                                   "--both", "--output", csv.string()}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("BP mu=0"), std::string::npos) << r.out;
    const auto r2 = runProcess(cmd({"continue", "--model", "pitchfork", "--free", "mu=-1:1", "--set", "mu=-0.5",
                                    "--output", csv.string()}));
    ASSERT_EQ(r2.exit_code, 0) << r2.err;
    EXPECT_NE(r2.out.find("BP mu="), std::string::npos) << r2.out;
}

TEST(ContinuationCli, CurveFromSavedFoldFollowsTheCuspDiscriminant) {
    const auto json = scratch("cusp.json"), curve_csv = scratch("cusp-curve.csv");
    auto r = runProcess(cmd({"continue", "--model", "cusp", "--free", "b=-1:1", "--set", "a=-1", "--start", "default",
                             "--both", "--special", json.string()}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = runProcess(cmd({"curve", "--from", json.string(), "--label", "LP", "--free", "a=-2:0.5", "--output",
                        curve_csv.string()}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(countLines(r.out), 1) << r.out;
    const CsvTable c = readCsvTable(curve_csv);
    ASSERT_GT(c.rows.size(), 10u);
    const auto ia = c.column("a[1]"), ib = c.column("b[1]");
    for (const auto& row : c.rows) {
        const double a = std::stod(row[ia]), b = std::stod(row[ib]);
        EXPECT_NEAR(4 * a * a * a + 27 * b * b, 0.0, 1e-6);
    }
}

TEST(ContinuationCli, MapWritesSurfaceAndCuspCounts) {
    const auto out = scratch("surface.json"), counts = scratch("counts.csv");
    const auto r = runProcess(cmd({"map", "--model", "cusp", "--free", "b=-1:1", "--over", "a=-2:1.1", "--steps", "7",
                                   "--lift", "x", "--start", "default", "--output", out.string(), "--counts",
                                   counts.string(), "--grid", "21x21"}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = readJson(out);
    EXPECT_GT(j.at("vertices").size(), 50u);
    EXPECT_GT(j.at("triangles").size(), 50u);
    const CsvTable c = readCsvTable(counts);
    ASSERT_EQ(c.rows.size(), 21u * 21u);
    const auto ib = c.column("b[1]"), ia = c.column("a[1]"), in = c.column("count");
    for (const auto& row : c.rows) {
        const double a = std::stod(row[ia]), b = std::stod(row[ib]);
        const double disc = 4 * a * a * a + 27 * b * b;
        if (std::abs(disc) <= 1e-3) continue;  // on the fold curve: a double root
        EXPECT_EQ(std::stoi(row[in]), disc < 0 ? 3 : 1) << a << " " << b;
    }
}

TEST(ContinuationCli, BadOptionsGiveOneLineAndNonZeroExit) {
    const auto csv = scratch("bad.csv");
    const std::vector<std::vector<std::string>> bad{
        {"continue", "--model", "fold", "--free", "nu=-1:1", "--output", csv.string()},
        {"continue", "--model", "fold", "--free", "mu=1:-1", "--output", csv.string()},
        {"continue", "--model", "fold", "--free", "mu", "--output", csv.string()},
        {"continue", "--model", "fold", "--free", "mu=-1:1", "--detection", "sometimes", "--output", csv.string()},
        {"continue", "--model", "fold", "--free", "mu=-1:1", "--output", "/nonexistent-dir/x.csv"},
        {"continue", "--model", "nosuchmodel", "--free", "mu=-1:1", "--output", csv.string()},
        {"curve", "--from", "/nonexistent.json", "--point", "0", "--free", "a=0:1", "--output", csv.string()},
        {"map", "--model", "cusp", "--free", "b=-1:1", "--over", "b=-1:1", "--lift", "x", "--output", csv.string()},
        {"map", "--model", "cusp", "--free", "b=-1:1", "--over", "a=-1:1", "--lift", "y", "--output", csv.string()},
    };
    for (const auto& a : bad) {
        const auto r = runProcess(cmd(a));
        EXPECT_NE(r.exit_code, 0) << a[0] << " " << a[4];
        EXPECT_EQ(countLines(r.err), 1) << r.err;
    }
    EXPECT_FALSE(fs::exists(csv));
}

TEST(ContinuationCli, HelpDocumentsEveryOptionWithAnExample) {
    for (const std::string c : {"continue", "curve", "map"}) {
        const auto r = runProcess(cmd({c, "--help"}));
        EXPECT_EQ(r.exit_code, 0);
        EXPECT_NE(r.out.find("Example"), std::string::npos) << c;
        EXPECT_NE(r.out.find("--free"), std::string::npos) << c;
        EXPECT_NE(r.out.find("--method"), std::string::npos) << c;
    }
}

}  // namespace
