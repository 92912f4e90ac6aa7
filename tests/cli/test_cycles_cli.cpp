// `spinscape cycles` through the real binary: the Hopf normal form's family from the HB point
// of a saved `continue` result (radius sqrt(mu), period pi at omega = 2), its files, and bad
// input (exit 2, one line naming the option).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"

namespace fs = std::filesystem;
using spinscape::testing::countLines;
using spinscape::testing::runProcess;

namespace {

fs::path cyclesScratch(const std::string& name) {
    static const fs::path dir = spinscape::testing::scratchFolder("cycles_cli");
    return dir / name;
}

std::vector<std::string> spinscape(std::vector<std::string> a) {
    a.insert(a.begin(), SPINSCAPE_EXE);
    return a;
}

std::vector<std::vector<std::string>> csvRows(const fs::path& p) {
    std::ifstream in(p);
    std::vector<std::vector<std::string>> rows;
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::stringstream s(line);
        std::string c;
        while (std::getline(s, c, ',')) cells.push_back(c);
        if (!line.empty() && line.back() == ',') cells.emplace_back();
        rows.push_back(cells);
    }
    return rows;
}

std::size_t columnOf(const std::vector<std::string>& header, const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
}

const fs::path& hopfResult() {
    static const fs::path path = [] {
        const fs::path p = cyclesScratch("hopf-special.json");
        const auto r =
            runProcess(spinscape({"continue", "--model", "hopf", "--set", "omega=2", "--set",
                                  "s=-1", "--set", "mu=-0.37", "--free", "mu=-0.5:0.5", "--ds",
                                  "0.1", "--ds-max", "0.2", "--special", p.string()}));
        EXPECT_EQ(r.exit_code, 0) << r.err;
        return p;
    }();
    return path;
}

TEST(CyclesCli, HopfFamilyFromASavedHopfPoint) {
    const fs::path csv = cyclesScratch("cycles.csv"), json = cyclesScratch("cycles.json");
    const auto r = runProcess(spinscape({"cycles", "--from", hopfResult().string() + "#HB",
                                         "--ntst", "40", "--ds", "0.02", "--ds-max", "0.1",
                                         "--output", csv.string(), "--special", json.string()}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    EXPECT_NE(r.out.find("cycles: "), std::string::npos);
    const auto rows = csvRows(csv);
    ASSERT_GT(rows.size(), 10u);
    const auto& h = rows[0];
    const std::size_t mu = columnOf(h, "mu[1]"), period = columnOf(h, "period[s]"),
                      xmax = columnOf(h, "x_max[1]"), stab = columnOf(h, "stability"),
                      special = columnOf(h, "special");
    columnOf(h, "mu0_re");
    columnOf(h, "y_amplitude[1]");
    for (std::size_t i = 2; i < rows.size(); ++i) {
        const double m = std::stod(rows[i][mu]);
        EXPECT_NEAR(std::stod(rows[i][period]), M_PI, 1e-8) << i;
        // Nodes sample the circle every 2 pi / 160: the largest x is within 2e-4 r of r.
        EXPECT_NEAR(std::stod(rows[i][xmax]), std::sqrt(m), 2e-4 * std::sqrt(m)) << i;
        EXPECT_EQ(rows[i][stab], "S");
    }
    EXPECT_EQ(rows[1][special], "HB");
    EXPECT_EQ(rows.back()[special], "EP");
    EXPECT_NEAR(std::stod(rows.back()[mu]), 0.5, 1e-12);
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_EQ(j.at("families").size(), 1u);
    const auto& f = j["families"][0];
    EXPECT_EQ(f.at("stop"), "bound-reached");
    EXPECT_EQ(f.at("free_parameter"), "mu");
    const auto& last = f.at("orbits").back();
    EXPECT_EQ(last.at("orbit").at("x[1]").size(), 161u);
    EXPECT_EQ(last.at("multipliers").size(), 2u);
    EXPECT_EQ(j.at("run").at("command"), "cycles");
}

TEST(CyclesCli, BadInputIsOneLineAndExitTwo) {
    const fs::path csv = cyclesScratch("bad.csv");
    const std::vector<std::vector<std::string>> cases = {
        {"cycles", "--from", cyclesScratch("missing.json").string() + "#HB", "--output",
         csv.string()},
        {"cycles", "--from", hopfResult().string() + "#LP", "--output", csv.string()},
        {"cycles", "--from", hopfResult().string() + "#HB", "--ntst", "0", "--output",
         csv.string()},
        {"cycles", "--from", hopfResult().string() + "#HB", "--free", "nope=0:1", "--output",
         csv.string()},
        {"cycles", "--history", cyclesScratch("none.csv").string(), "--model", "hopf", "--free",
         "mu=0:1", "--output", csv.string()},
        {"cycles", "--from", hopfResult().string()},
    };
    for (const auto& c : cases) {
        const auto r = runProcess(spinscape(c));
        EXPECT_EQ(r.exit_code, 2) << c[2] << ": " << r.err;
        EXPECT_EQ(countLines(r.err), 1) << r.err;
    }
    EXPECT_FALSE(fs::exists(csv));
}

// The ALFLEX rolling branch at delta_e = 7 deg and its Hopf point near delta_a = 2.163 deg.
const fs::path& alflexResult() {
    static const fs::path path = [] {
        const fs::path p = cyclesScratch("alflex-special.json");
        const auto r = runProcess(spinscape({"continue", "--model", "alflex", "--set", "delta_e=7", "--start",
                                             "{\"state\": {\"p\": 100, \"alpha\": 8}}", "--free",
                                             "delta_a=0:5", "--special", p.string()}));
        EXPECT_EQ(r.exit_code, 0) << r.err;
        return p;
    }();
    return path;
}

// --chord-max-iterations 0 is Newton alone (docs/cycles.md, "Chord steps"): at a fixed step
// (ds = ds_min = ds_max = 3, so step control cannot make the two runs diverge) every orbit of
// the family through the fold is the same orbit to 1e-9, and the fold is the same LPC.
TEST(CyclesCli, ChordStepsOffGiveTheSameFamilyAsNewton) {
    std::vector<std::vector<std::vector<std::string>>> runs;
    for (const std::string chord : {"0", "20"}) {
        const fs::path csv = cyclesScratch("chord" + chord + ".csv");
        const auto r = runProcess(spinscape(
            {"cycles", "--from", alflexResult().string() + "#HB", "--free", "delta_a=0:10", "--ntst", "60",
             "--ncol", "4", "--ds", "3", "--ds-min", "3", "--ds-max", "3", "--max-steps", "40",
             "--chord-max-iterations", chord, "--chord-contraction", "0.5", "--newton-max-iterations", "8",
             "--output", csv.string()}));
        ASSERT_EQ(r.exit_code, 0) << r.err;
        runs.push_back(csvRows(csv));
    }
    const auto& newton = runs[0];
    const auto& chord = runs[1];
    ASSERT_EQ(newton.size(), chord.size());
    ASSERT_GT(newton.size(), 20u);
    const auto& h = newton[0];
    const std::size_t da = columnOf(h, "delta_a[deg]"), period = columnOf(h, "period[s]"),
                      pmax = columnOf(h, "p_max[deg/s]"), special = columnOf(h, "special");
    int lpc = 0;
    for (std::size_t i = 1; i < newton.size(); ++i) {
        EXPECT_NEAR(std::stod(newton[i][da]), std::stod(chord[i][da]), 1e-9) << i;
        EXPECT_NEAR(std::stod(newton[i][period]), std::stod(chord[i][period]), 1e-9) << i;
        EXPECT_NEAR(std::stod(newton[i][pmax]), std::stod(chord[i][pmax]), 1e-7) << i;
        EXPECT_EQ(newton[i][special], chord[i][special]) << i;
        lpc += newton[i][special] == "LPC";
    }
    EXPECT_EQ(lpc, 1) << "the family passes its fold";
}

// The F-111A elevator branch from a level trim (`--set V=500` is a state of wind8): cycles
// from its first Hopf point start at the Hopf point's own equilibrium (V = 282 ft/s), not at
// the run record's V = 500 (a regression: the family used to start off the equilibrium).
TEST(CyclesCli, F111aHopfPointOfALevelTrimBranch) {
    const fs::path special = cyclesScratch("f111a-special.json"), csv = cyclesScratch("f111a-cycles.csv");
    auto r = runProcess(spinscape({"continue", "--model", "f111a", "--free", "delta_e=-25:10", "--start", "trim",
                                   "--condition", "level", "--set", "h=20000", "--set", "V=500", "--both",
                                   "--special", special.string()}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(special);
    const nlohmann::json j = nlohmann::json::parse(in);
    double v_hb = 0, omega = 0;
    for (const auto& sp : j.at("special_points"))
        if (sp.at("type") == "HB" && std::abs(sp.at("parameters_display").at("delta_e[deg]").get<double>() + 13.43) < 0.05) {
            v_hb = sp.at("state_display").at("V[ft/s]").get<double>();
            omega = sp.at("frequency").get<double>();
        }
    ASSERT_GT(omega, 0.0) << "no HB near delta_e = -13.43 deg";
    r = runProcess(spinscape({"cycles", "--from", special.string() + "#HB,delta_e=-13.43", "--ntst", "60", "--ds",
                              "0.5", "--ds-max", "5", "--max-steps", "12", "--output", csv.string()}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto rows = csvRows(csv);
    ASSERT_GT(rows.size(), 5u);
    const auto& h = rows[0];
    const std::size_t vmin = columnOf(h, "V_min[ft/s]"), period = columnOf(h, "period[s]"),
                      de = columnOf(h, "delta_e[deg]"), stab = columnOf(h, "stability");
    EXPECT_NEAR(std::stod(rows[1][vmin]), v_hb, 1e-6);
    EXPECT_LT(v_hb, 300.0);
    EXPECT_NEAR(std::stod(rows[1][period]), 2.0 * M_PI / omega, 1e-9);
    // Subcritical: unstable cycles on the trim's stable side (delta_e above the HB).
    for (std::size_t i = 3; i < rows.size(); ++i) {
        EXPECT_GT(std::stod(rows[i][de]), std::stod(rows[1][de])) << i;
        EXPECT_EQ(rows[i][stab], "U") << i;
    }
}

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// A cycles run in a session (its options as JSON, the chord flag included, its --from an
// earlier run's output with a selector): `run --save-study` embeds the cycle files, and a
// second run restores them byte for byte instead of recomputing.
TEST(CyclesCli, CycleRunInAStudyIsSavedAndRestored) {
    const fs::path dir = cyclesScratch("study");
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "s.json") << R"({
  "format": "spinscape-session", "version": 1,
  "runs": [
    {"id": "roll", "type": "continue", "model": "alflex", "free": "delta_a=0:5", "set": {"delta_e": 7},
     "start": "{\"state\": {\"p\": 100, \"alpha\": 8}}", "outputs": {"special": "roll-special.json"}},
    {"id": "cycles", "type": "cycles", "inputs": {"from": "roll-special.json#HB"}, "free": "delta_a=0:10",
     "ntst": 60, "ncol": 4, "ds": 0.5, "ds-max": 5, "max-steps": 40, "chord-max-iterations": 0,
     "outputs": {"output": "cycles.csv", "special": "cycles.json"}}
  ]
})";
    auto r = runProcess(spinscape({"run", (dir / "s.json").string(), "--output-dir", (dir / "out1").string(),
                                   "--no-figures", "--save-study", (dir / "saved.json").string()}));
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("--chord-max-iterations 0"), std::string::npos) << r.out;
    const auto saved = nlohmann::json::parse(readText(dir / "saved.json"));
    const auto& files = saved.at("results").at("cycles").at("files");
    EXPECT_EQ(files.at("cycles.csv").get<std::string>(), readText(dir / "out1" / "cycles.csv"));
    const auto cycles = nlohmann::json::parse(files.at("cycles.json").get<std::string>());
    EXPECT_EQ(cycles.at("kind"), "cycle-families");
    EXPECT_EQ(cycles.at("families").at(0).at("orbits").size(), 40u);
    r = runProcess(spinscape({"run", (dir / "saved.json").string(), "--output-dir", (dir / "out2").string(),
                              "--no-figures"}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("[cycles] restored from the study"), std::string::npos) << r.out;
    EXPECT_EQ(readText(dir / "out2" / "cycles.json"), readText(dir / "out1" / "cycles.json"));
}

TEST(CyclesCli, ChordAndNewtonFlagsAreValidated) {
    const fs::path csv = cyclesScratch("bad-chord.csv");
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--chord-max-iterations", "-1"}, "--chord-max-iterations"},
        {{"--chord-max-iterations", "101"}, "--chord-max-iterations"},
        {{"--chord-max-iterations", "2.5"}, "--chord-max-iterations"},
        {{"--chord-contraction", "1"}, "--chord-contraction"},
        {{"--chord-contraction", "0"}, "--chord-contraction"},
        {{"--chord-contraction", "x"}, "--chord-contraction"},
        {{"--newton-max-iterations", "0"}, "--newton-max-iterations"},
    };
    for (const auto& [flag, name] : cases) {
        std::vector<std::string> a = {"cycles", "--from", hopfResult().string() + "#HB", "--output", csv.string()};
        a.insert(a.end(), flag.begin(), flag.end());
        const auto r = runProcess(spinscape(a));
        EXPECT_EQ(r.exit_code, 2) << flag[0] << " " << flag[1] << ": " << r.err;
        EXPECT_EQ(countLines(r.err), 1) << r.err;
        EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
    }
    EXPECT_FALSE(fs::exists(csv));
    const auto help = runProcess(spinscape({"cycles", "--help"}));
    for (const char* f : {"--chord-max-iterations", "--chord-contraction", "--newton-max-iterations"})
        EXPECT_NE(help.out.find(f), std::string::npos) << f;
}

}  // namespace
