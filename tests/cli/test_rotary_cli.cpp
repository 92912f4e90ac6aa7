// spinscape simulate --rotary switch (issue 14): a model with rotary-balance data simulates
// with the hysteresis switch of BACTM app. D.1 as a located event: on when alpha crosses
// 55 deg upward, off when it crosses 30 deg downward, kept in between.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"

namespace {

namespace fs = std::filesystem;
using spinscape::testing::ProcessResult;
using spinscape::testing::runProcess;

std::string synthetic() {
    return (fs::path(SPINSCAPE_TEST_DIR) / ".." / "resources" / "models" / "f15s" / "synthetic" /
            "f15s_synthetic.json").lexically_normal().string();
}

fs::path tempFile(const std::string& name) {
    const fs::path p = spinscape::testing::scratchFile("rotary_cli_" + name);
    fs::remove(p);
    return p;
}

/// Full nose-up stabilator from 2 to 7 s (trim about -6.4 deg), held, full nose-down at 25 s:
/// alpha rises through 55 deg, then falls through the 30..55 band and below 30 deg.
fs::path pullPushScenario() {
    const fs::path p = tempFile("scenario.json");
    std::ofstream(p) << R"({"duration": 45, "output_interval": 0.05, "integrator": {"method": "rk4", "dt": 0.01},
      "controls": {"delta_e": {"base": 0, "inputs": [{"type": "table",
        "points": [[0, -6.41], [2, -6.41], [7, -30], [25, -30], [25.01, 20], [45, 20]]}]}}})";
    return p;
}

std::vector<std::string> simulate(const fs::path& scenario, const fs::path& csv, const fs::path& events,
                                  std::vector<std::string> extra = {}) {
    std::vector<std::string> a = {SPINSCAPE_EXE, "simulate", "--model", synthetic(), "--set", "h=20000",
                                  "--set", "V=500", "--scenario", scenario.string(), "--output", csv.string(),
                                  "--events", events.string()};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
}

nlohmann::json readJson(const fs::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
}

TEST(RotaryCli, SimulateSwitchesAt55UpAnd30DownByDefault) {
    const fs::path sc = pullPushScenario(), csv = tempFile("h.csv"), ev = tempFile("e.json");
    const ProcessResult r = runProcess(simulate(sc, csv, ev));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("event rotary_switch/on"), std::string::npos) << r.out;
    const nlohmann::json e = readJson(ev);
    ASSERT_TRUE(e.contains("rotary_switches")) << e.dump();
    const auto& sw = e["rotary_switches"];
    ASSERT_EQ(sw.size(), 2u) << sw.dump();
    EXPECT_TRUE(sw[0]["on"].get<bool>());
    EXPECT_FALSE(sw[1]["on"].get<bool>());
    EXPECT_NEAR(sw[0]["alpha[deg]"].get<double>(), 55.0, 1e-6);
    EXPECT_NEAR(sw[1]["alpha[deg]"].get<double>(), 30.0, 1e-6);
    const double t_on = sw[0]["t"].get<double>(), t_off = sw[1]["t"].get<double>();
    EXPECT_GT(t_on, 2.0);
    EXPECT_LT(t_on, 25.0);
    EXPECT_GT(t_off, 25.0);
    EXPECT_EQ(e["run"]["rotary"]["mode"], "switch");
    // The history's rotary_on column: off before t_on, on between (also inside the band on
    // the way down: hysteresis), off after t_off.
    std::ifstream in(csv);
    std::string header, line;
    std::getline(in, header);
    ASSERT_EQ(header.substr(header.rfind(',') + 1), "rotary_on");
    size_t ialpha = 0;
    {
        std::stringstream hs(header);
        std::string h;
        for (size_t k = 0; std::getline(hs, h, ','); ++k)
            if (h == "alpha[deg]") ialpha = k;
    }
    ASSERT_GT(ialpha, 0u);
    int band_on = 0, rows = 0;
    while (std::getline(in, line)) {
        std::stringstream ls(line);
        std::string v;
        std::vector<double> row;
        while (std::getline(ls, v, ',')) row.push_back(std::stod(v));
        const double t = row[0], alpha = row[ialpha];
        const bool on = row.back() > 0.5;
        ++rows;
        if (t < t_on - 1e-9) {
            EXPECT_FALSE(on) << t;
        } else if (t > t_on + 1e-9 && t < t_off - 1e-9) {
            EXPECT_TRUE(on) << t;
            if (t > 25.0 && alpha < 55.0) ++band_on;
        } else if (t > t_off + 1e-9) {
            EXPECT_FALSE(on) << t;
        }
    }
    EXPECT_GT(rows, 800);
    EXPECT_GT(band_on, 0) << "the switch stays on inside the 30..55 deg band coming from above";
}

TEST(RotaryCli, RotaryOffIsTheOrdinaryRunOnTheStaticSet) {
    const fs::path sc = pullPushScenario(), csv = tempFile("off.csv"), ev = tempFile("off.json");
    const ProcessResult r = runProcess(simulate(sc, csv, ev, {"--rotary", "off"}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json e = readJson(ev);
    EXPECT_FALSE(e.contains("rotary_switches"));
    EXPECT_EQ(r.out.find("rotary_switch"), std::string::npos);
}

// The continuation CSV on one set says where that set is valid: the rotary set above 30 deg
// alpha, the static set below 55 deg (the hysteresis band of app. D.1 is valid for both).
TEST(RotaryCli, ContinuationMarksWhereEachSetIsValid) {
    for (const std::string set : {"on", "off"}) {
        const fs::path csv = tempFile("branch_" + set + ".csv");
        const ProcessResult r = runProcess({SPINSCAPE_EXE, "continue", "--model", synthetic(), "--rotary", set,
                                            "--set", "h=20000", "--set", "V=500", "--start", "trim", "--condition",
                                            "level", "--free", "delta_e=-30:20", "--both", "--output", csv.string()});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        std::ifstream in(csv);
        std::string header, line;
        std::getline(in, header);
        ASSERT_EQ(header.substr(header.rfind(',') + 1), "rotary_valid") << header;
        size_t ialpha = 0;
        {
            std::stringstream hs(header);
            std::string h;
            for (size_t k = 0; std::getline(hs, h, ','); ++k)
                if (h == "alpha[deg]") ialpha = k;
        }
        ASSERT_GT(ialpha, 0u);
        int valid = 0, invalid = 0;
        while (std::getline(in, line)) {
            std::vector<std::string> cells;
            std::stringstream ls(line);
            std::string v;
            while (std::getline(ls, v, ',')) cells.push_back(v);
            const double alpha = std::stod(cells[ialpha]);
            const bool expected = set == "on" ? alpha >= 30.0 : alpha <= 55.0;
            EXPECT_EQ(cells.back(), expected ? "1" : "0") << set << " alpha " << alpha;
            (cells.back() == "1" ? valid : invalid)++;
        }
        // The branch runs from alpha ~1 to ~62 deg: each set is valid on part of it only.
        EXPECT_GT(valid, 0) << set;
        EXPECT_GT(invalid, 0) << set;
    }
}

TEST(RotaryCli, SwitchIsOnlyForSimulate) {
    const ProcessResult r = runProcess({SPINSCAPE_EXE, "trim", "--model", synthetic(), "--rotary", "switch"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("only spinscape simulate"), std::string::npos) << r.err;
}

}  // namespace

namespace {

/// Rows of a CSV as name -> text.
std::vector<std::map<std::string, std::string>> csvRows(const fs::path& csv) {
    std::ifstream in(csv);
    std::string header, line;
    std::getline(in, header);
    std::vector<std::string> names;
    std::stringstream hs(header);
    for (std::string h; std::getline(hs, h, ',');) names.push_back(h);
    std::vector<std::map<std::string, std::string>> out;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::map<std::string, std::string> row;
        std::stringstream ls(line);
        std::string v;
        for (size_t k = 0; k < names.size() && std::getline(ls, v, ','); ++k) row[names[k]] = v;
        out.push_back(row);
    }
    return out;
}

/// Every row carries rotary_valid, equal to the set's rule at its alpha (rotary: alpha >= 30
/// deg, static: alpha <= 55 deg); returns how many rows are valid.
size_t expectValidColumn(const fs::path& csv, bool rotary) {
    const auto rows = csvRows(csv);
    EXPECT_FALSE(rows.empty()) << csv;
    size_t valid = 0;
    for (const auto& r : rows) {
        EXPECT_TRUE(r.count("rotary_valid")) << csv;
        if (!r.count("rotary_valid")) break;
        const double alpha = std::stod(r.at("alpha[deg]"));
        const bool expected = rotary ? alpha >= 30.0 : alpha <= 55.0;
        EXPECT_EQ(r.at("rotary_valid"), expected ? "1" : "0") << csv << ": alpha " << alpha;
        valid += r.at("rotary_valid") == "1";
    }
    return valid;
}

}  // namespace

// rotary_valid for `map` (surface CSV and JSON) and `curve` (issue 14): the rule of `continue`.
TEST(RotaryCli, MapAndCurveOutputsCarryTheValidityColumn) {
    const fs::path json = tempFile("surface.json"), csv = tempFile("surface.csv");
    // The static set's surface of rudder (spin) branches, wind5 at alpha ~44 deg: it climbs past
    // alpha = 55 deg, where the static set stops being the one flown.
    const std::vector<std::string> start = {"--formulation", "wind5", "--set", "h=20000", "--set", "V=500", "--set",
                                            "delta_e=-22.89", "--set", "alpha=44.2", "--set", "q=14.2", "--start",
                                            "trim", "--condition", "equilibrium"};
    std::vector<std::string> map = {SPINSCAPE_EXE, "map", "--model", synthetic(), "--rotary", "off", "--free",
                                    "delta_r=-30:30", "--over", "delta_e=-24:-21", "--steps", "3", "--lift", "r",
                                    "--no-hopf", "--fold-curves", "off", "--output", json.string(), "--csv", csv.string()};
    map.insert(map.end(), start.begin(), start.end());
    ProcessResult r = runProcess(map);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const size_t valid = expectValidColumn(csv, false);
    const auto rows = csvRows(csv);
    EXPECT_GT(valid, 0u);
    EXPECT_LT(valid, rows.size());  // the surface reaches across alpha = 55 deg
    const auto surface = readJson(json);
    ASSERT_TRUE(surface.contains("rotary_valid"));
    EXPECT_EQ(surface["rotary_valid"].size(), rows.size());

    // A fold curve from the rotary set's spin branch (wind5, where the rotary data fold it):
    // the curve runs on the set its branch used (recorded in the result) and says so per point.
    const fs::path branch = tempFile("spin.csv"), special = tempFile("spin.json"), curve = tempFile("curve.csv");
    r = runProcess({SPINSCAPE_EXE, "continue", "--model", synthetic(), "--formulation", "wind5", "--rotary", "on",
                    "--set", "h=20000", "--set", "V=500", "--set", "delta_e=-22.89", "--set", "alpha=44.2", "--set",
                    "q=14.2", "--start", "trim", "--condition", "equilibrium", "--free", "delta_r=-30:30", "--both",
                    "--output", branch.string(), "--special", special.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    expectValidColumn(branch, true);
    r = runProcess({SPINSCAPE_EXE, "curve", "--from", special.string() + "#LP1", "--free", "delta_e=-26:-20",
                    "--max-steps", "60", "--output", curve.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_GT(expectValidColumn(curve, true), 0u);
}
