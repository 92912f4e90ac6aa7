// `spinscape curve --from CURVE.json#BT1 --kind hopf` (issue 10 item 7) through the real
// binary on the Bogdanov-Takens model file (x' = y, y' = beta1 + beta2 x + x^2 + s x y,
// s = -1): the beta1-branch at beta2 = -1 has its fold at beta1 = 1/4; the fold curve from
// it, beta1 = beta2^2/4, has the BT at the origin; the Hopf curve started there is beta1 = 0
// with kappa = omega^2 = -beta2 > 0 (beta2 < 0), and on its other side neutral saddles
// (kappa = -beta2 < 0, no frequency). The ranges come from the fold curve's recorded run.
// On ALFLEX (seed 002) the fold curve in (delta_a, delta_e) has two BTs; the Hopf curve from
// one must be the Hopf curve of the delta_e = 7 deg branch's Hopf point.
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
    static const fs::path dir = spinscape::testing::scratchFolder("hopfbt");
    return dir / name;
}

std::vector<std::string> cmd(std::vector<std::string> a) {
    a.insert(a.begin(), SPINSCAPE_EXE);
    return a;
}

// The branch and the fold curve through the BT, once for the whole suite.
class HopfFromBtCli : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        branch_ = scratch("branch.json");
        fold_ = scratch("fold.json");
        auto r = runProcess(cmd({"continue", "--model", "bogdanov_takens", "--free", "beta1=-1:1", "--set", "beta2=-1",
                                 "--start", "default", "--both", "--special", branch_.string()}));
        ASSERT_EQ(r.exit_code, 0) << r.err;
        r = runProcess(cmd({"curve", "--from", branch_.string() + "#LP1", "--free", "beta2=-1.5:1", "--special",
                            fold_.string()}));
        ASSERT_EQ(r.exit_code, 0) << r.err;
        ASSERT_NE(r.out.find("BT"), std::string::npos) << r.out;
    }
    static fs::path branch_, fold_;
};
fs::path HopfFromBtCli::branch_, HopfFromBtCli::fold_;

TEST_F(HopfFromBtCli, HopfSideIsTheAnalyticHopfCurve) {
    const auto csv = scratch("hopf.csv"), json = scratch("hopf.json");
    // --ds-max 0.1: a dense curve (the default ds-max 2 gives 4 points to the bound).
    const auto r = runProcess(cmd({"curve", "--from", fold_.string() + "#BT1", "--kind", "hopf", "--ds-max", "0.1",
                                   "--output", csv.string(), "--special", json.string()}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(countLines(r.out), 1) << r.out;
    EXPECT_NE(r.out.find("hopf curve in (beta1, beta2)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Hopf side (kappa > 0) only"), std::string::npos) << r.out;
    const CsvTable t = readCsvTable(csv);
    ASSERT_GT(t.rows.size(), 10u);
    const auto i1 = t.column("beta1[1]"), i2 = t.column("beta2[1]"), ik = t.column("kappa"),
               iw = t.column("frequency[rad/s]"), ix = t.column("x[1]"), isp = t.column("special");
    EXPECT_EQ(t.rows.front()[isp], "BT");
    EXPECT_EQ(t.rows.back()[isp], "EP");  // on the recorded beta2 = -1.5 bound
    EXPECT_NEAR(std::stod(t.rows.back()[i2]), -1.5, 1e-9);
    for (std::size_t k = 0; k < t.rows.size(); ++k) {
        const auto& row = t.rows[k];
        const double b1 = std::stod(row[i1]), b2 = std::stod(row[i2]), kappa = std::stod(row[ik]);
        EXPECT_NEAR(b1, 0.0, 1e-8) << "row " << k;
        EXPECT_NEAR(std::stod(row[ix]), 0.0, 1e-8) << "row " << k;
        EXPECT_NEAR(kappa, -b2, 1e-8) << "row " << k;
        if (k == 0) continue;
        EXPECT_GT(kappa, 0.0) << "row " << k;
        EXPECT_NEAR(std::stod(row[iw]), std::sqrt(-b2), 1e-8) << "row " << k;
    }
    std::ifstream in(json);
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("curves").at(0).at("type"), "hopf");
    EXPECT_EQ(j.at("run").at("from"), fold_.string() + "#BT1");
}

TEST_F(HopfFromBtCli, NeutralSaddlesOnlyWhenAsked) {
    const auto csv = scratch("hopf-ns.csv");
    const auto r = runProcess(cmd({"curve", "--from", fold_.string() + "#BT1", "--kind", "hopf", "--neutral-saddles",
                                   "--ds-max", "0.1", "--output", csv.string()}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("neutral saddles (kappa < 0) before it"), std::string::npos) << r.out;
    const CsvTable t = readCsvTable(csv);
    const auto i1 = t.column("beta1[1]"), i2 = t.column("beta2[1]"), ik = t.column("kappa"),
               iw = t.column("frequency[rad/s]");
    int saddles = 0, hopf = 0;
    for (const auto& row : t.rows) {
        const double b2 = std::stod(row[i2]), kappa = std::stod(row[ik]);
        EXPECT_NEAR(std::stod(row[i1]), 0.0, 1e-8);
        EXPECT_NEAR(kappa, -b2, 1e-8);
        if (kappa < 0) {
            ++saddles;
            EXPECT_EQ(row[iw], "nan") << "a neutral saddle has no frequency";
        } else if (kappa > 0) {
            ++hopf;
        }
    }
    EXPECT_GT(saddles, 5);
    EXPECT_GT(hopf, 5);
    EXPECT_NEAR(std::stod(t.rows.front()[i2]), 1.0, 1e-9);   // the recorded beta2 = 1 bound
    EXPECT_NEAR(std::stod(t.rows.back()[i2]), -1.5, 1e-9);
}

TEST_F(HopfFromBtCli, WrongKindsAreOneLineErrors) {
    const auto csv = scratch("bad.csv");
    const std::vector<std::vector<std::string>> bad{
        {"curve", "--from", branch_.string() + "#LP1", "--kind", "hopf", "--free", "beta2=-1:1", "--output", csv.string()},
        {"curve", "--from", fold_.string() + "#BT1", "--kind", "cycle", "--output", csv.string()},
        {"curve", "--from", branch_.string() + "#HB1", "--neutral-saddles", "--free", "beta2=-1:1", "--output",
         csv.string()},
        {"curve", "--from", fold_.string() + "#BT1", "--free", "beta1=-1:1", "--output", csv.string()},
    };
    const std::vector<std::string> says{"an LP point starts a fold curve", "must be fold or hopf",
                                        "only for a Hopf curve started at a BT", "the curve's first parameter"};
    for (std::size_t k = 0; k < bad.size(); ++k) {
        const auto r = runProcess(cmd(bad[k]));
        EXPECT_NE(r.exit_code, 0) << k;
        EXPECT_EQ(countLines(r.err), 1) << r.err;
        EXPECT_NE(r.err.find(says[k]), std::string::npos) << r.err;
    }
}

nlohmann::json readJson(const fs::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
}

// The first special point of `type` in a results JSON (null when none).
nlohmann::json firstSpecial(const nlohmann::json& j, const std::string& type) {
    for (const auto& sp : j.at("special_points"))
        if (sp.at("type") == type) return sp;
    return nullptr;
}

double display(const nlohmann::json& sp, const std::string& key) {
    return sp.contains("parameters_display") && sp["parameters_display"].contains(key)
               ? sp["parameters_display"][key].get<double>()
               : sp.at("state_display").at(key).get<double>();
}

// ALFLEX: the fold curve from an LP of the delta_e = 3 deg aileron branch has its BTs at
// delta_a = -+5.79 deg, delta_e = 3.97 deg. The Hopf curve started at the first, ended on
// delta_e = 7 deg, must end on the Hopf point of the delta_e = 7 deg aileron branch (located
// there by the one-parameter locator, independently), and its Bautin point must be the one
// of the Hopf curve followed from that Hopf point.
TEST(HopfFromBtCliAlflex, MeetsTheHopfPointOfTheBranchAndItsCurve) {
    const auto roll3 = scratch("alflex-roll3.json"), fold = scratch("alflex-fold.json"),
               hbt = scratch("alflex-hopf-bt.json"), roll7 = scratch("alflex-roll7.json"),
               hhb = scratch("alflex-hopf-hb.json");
    const std::vector<std::string> branch{"continue", "--model", "alflex", "--free", "delta_a=-20:20", "--start",
                                          "trivial", "--both", "--discover", "--special"};
    auto with = [](std::vector<std::string> a, std::vector<std::string> more) {
        a.insert(a.end(), more.begin(), more.end());
        return a;
    };
    auto r = runProcess(cmd(with(branch, {roll3.string(), "--set", "delta_e=3"})));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = runProcess(cmd({"curve", "--from", roll3.string() + "#LP,delta_a=3.17", "--free", "delta_e=-7:13", "--special",
                        fold.string()}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto bt = firstSpecial(readJson(fold), "BT");
    ASSERT_FALSE(bt.is_null()) << r.out;
    EXPECT_TRUE(bt.at("converged").get<bool>());
    EXPECT_NEAR(std::abs(display(bt, "delta_a[deg]")), 5.7887, 1e-3);
    EXPECT_NEAR(display(bt, "delta_e[deg]"), 3.9693, 1e-3);

    r = runProcess(cmd({"curve", "--from", fold.string() + "#BT1", "--kind", "hopf", "--free", "delta_e=-7:7",
                        "--special", hbt.string()}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto h = readJson(hbt);
    const auto& points = h.at("curves").at(0).at("points");
    ASSERT_GT(points.size(), 10u);
    EXPECT_EQ(points.at(0).at("kappa").get<double>(), 0.0);
    for (std::size_t i = 1; i < points.size(); ++i) EXPECT_GT(points[i].at("kappa").get<double>(), 0.0) << i;
    const auto end = firstSpecial(h, "EP");
    ASSERT_FALSE(end.is_null());
    ASSERT_DOUBLE_EQ(display(end, "delta_e[deg]"), 7.0);
    const double da = display(end, "delta_a[deg]");

    r = runProcess(cmd(with(branch, {roll7.string(), "--set", "delta_e=7"})));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    nlohmann::json hb;
    const auto branch7 = readJson(roll7);
    for (const auto& sp : branch7.at("special_points"))
        if (sp.at("type") == "HB" && (hb.is_null() || std::abs(display(sp, "delta_a[deg]") - da) <
                                                          std::abs(display(hb, "delta_a[deg]") - da)))
            hb = sp;
    ASSERT_FALSE(hb.is_null());
    EXPECT_NEAR(display(hb, "delta_a[deg]"), da, 1e-8);
    for (const char* x : {"alpha[deg]", "beta[deg]", "p[deg/s]", "q[deg/s]", "r[deg/s]"})
        EXPECT_NEAR(display(hb, x), end.at("state_display").at(x).get<double>(), 1e-7) << x;
    EXPECT_NEAR(hb.at("frequency").get<double>(), end.at("frequency").get<double>(), 1e-8);

    std::ostringstream from;
    from.precision(17);
    from << roll7.string() << "#HB,delta_a=" << display(hb, "delta_a[deg]");
    r = runProcess(cmd({"curve", "--from", from.str(), "--free", "delta_e=-7:13", "--special", hhb.string()}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // The curve from the HB passes the BTs into neutral saddles and back to Hopf points on
    // the mirrored side: the same BT as the fold curve's, and the GH nearest the BT curve's.
    const auto gh_bt = firstSpecial(h, "GH");
    ASSERT_FALSE(gh_bt.is_null());
    nlohmann::json gh_hb, bt_hb;
    const auto curve_hb = readJson(hhb);
    for (const auto& sp : curve_hb.at("curves").at(0).at("special_points")) {
        const double d = std::abs(display(sp, "delta_a[deg]") - display(gh_bt, "delta_a[deg]"));
        if (sp.at("type") == "GH" && (gh_hb.is_null() || d < std::abs(display(gh_hb, "delta_a[deg]") -
                                                                      display(gh_bt, "delta_a[deg]"))))
            gh_hb = sp;
        if (sp.at("type") == "BT" && std::abs(display(sp, "delta_a[deg]") - display(bt, "delta_a[deg]")) < 1e-3)
            bt_hb = sp;
    }
    ASSERT_FALSE(gh_hb.is_null());
    ASSERT_FALSE(bt_hb.is_null()) << "the Hopf curve from the HB does not reach the fold curve's BT";
    EXPECT_TRUE(bt_hb.at("converged").get<bool>());
    EXPECT_NEAR(display(bt_hb, "delta_a[deg]"), display(bt, "delta_a[deg]"), 1e-6);
    EXPECT_NEAR(display(bt_hb, "delta_e[deg]"), display(bt, "delta_e[deg]"), 1e-6);
    EXPECT_NEAR(display(gh_bt, "delta_a[deg]"), display(gh_hb, "delta_a[deg]"), 1e-7);
    EXPECT_NEAR(display(gh_bt, "delta_e[deg]"), display(gh_hb, "delta_e[deg]"), 1e-7);
}

}  // namespace
