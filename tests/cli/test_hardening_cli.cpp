// Regression tests of issue 9 (hardening, input/output side), one per class of bug, run
// through the real binary: basin merges, exit codes that said success for failure, outputs
// to devices and links, help and behaviour of simulate's trim, model-file warnings and
// descriptions, the model's parameter range as the default --free range, --ds-max.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"

namespace {

namespace fs = std::filesystem;
using spinscape::testing::countLines;
using spinscape::testing::ProcessResult;
using spinscape::testing::runProcess;

ProcessResult spinscape(std::vector<std::string> args) {
    args.insert(args.begin(), SPINSCAPE_EXE);
    return runProcess(args);
}

fs::path freshFolder(const std::string& name) {
    return spinscape::testing::scratchFolder("hardening_" + name);
}

nlohmann::json readJson(const fs::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
}

std::string all(const std::vector<std::string>& args) {
    std::string s;
    for (const auto& a : args) s += a + " ";
    return s;
}

TEST(HardeningCli, BasinChunksMergeOnceEachAndBadChunksAreRefused) {
    const fs::path d = freshFolder("merge");
    const std::string job = (d / "job.json").string();
    auto r = spinscape({"basin", "--model", "alflex", "--set", "delta_e=7", "--x", "p=-30:30:2", "--y",
                        "r=-10:10:2", "--duration", "0.5", "--write-job", job, "--chunks", "2x1"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (int k = 0; k < 2; ++k) {
        const std::string n = std::to_string(k);
        r = spinscape({"basin", "--job", job + "." + n + ".json", "--json", (d / std::string("r").append(n).append(".json")).string(),
                       "--threads", "1"});
        ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    const std::string r0 = (d / "r0.json").string(), r1 = (d / "r1.json").string();
    r = spinscape({"basin", "--merge", r0 + "," + r1, "--output", (d / "all.csv").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("cells: 4 of 4"), std::string::npos) << r.out;
    // The same chunk twice was accepted before ("12 of 24"); an empty list crashed.
    for (const auto& list : {r0 + "," + r0, std::string(",")}) {
        r = spinscape({"basin", "--merge", list, "--output", (d / "bad.csv").string()});
        EXPECT_EQ(r.exit_code, 2) << list << ": " << r.err;
        EXPECT_EQ(countLines(r.err), 1) << r.err;
        EXPECT_FALSE(fs::exists(d / "bad.csv"));
    }
    EXPECT_NE(spinscape({"basin", "--merge", r0 + "," + r0, "--json", (d / "bad.json").string()}).err.find("two chunks"),
              std::string::npos);
    // A chunk whose labels were emptied crashed writeBasinCsv (SIGSEGV).
    nlohmann::json j = readJson(r0);
    j["labels"] = nlohmann::json::array();
    std::ofstream(d / "empty-labels.json") << j.dump();
    r = spinscape({"basin", "--merge", (d / "empty-labels.json").string(), "--output", (d / "bad.csv").string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("empty-labels.json: /labels"), std::string::npos) << r.err;
    for (const auto& e : fs::directory_iterator(d))
        EXPECT_EQ(e.path().filename().string().find(".spinscape-tmp."), std::string::npos) << e.path();
    fs::remove_all(d);
}

TEST(HardeningCli, FailedRunsDoNotExitZero) {
    const fs::path d = freshFolder("exit");
    // DP54 that cannot meet its tolerance above min_step: step underflow is a failure.
    std::ofstream(d / "stiff.json") << R"({"model": "alflex", "duration": 5, "initial": {"kind": "default",
        "state": {"p": 200}}, "integrator": {"method": "dp54", "rtol": 1e-14, "atol": 1e-14,
        "min_step": 0.2, "max_step": 0.5}})";
    auto r = spinscape({"simulate", "--scenario", (d / "stiff.json").string()});
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("step size underflow"), std::string::npos) << r.err;
    // max_step below min_step is bad input, refused before the run.
    std::ofstream(d / "nosteps.json") << R"({"model": "alflex", "integrator": {"method": "dp54",
        "min_step": 0.1, "max_step": 0.01}})";
    r = spinscape({"simulate", "--scenario", (d / "nosteps.json").string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("max_step is below min_step"), std::string::npos) << r.err;
    // A continuation with no converged point is a failure with its reason, not exit 0.
    r = spinscape({"continue", "--model", "fold", "--free", "mu=-1:1", "--set", "mu=0.5", "--tolerance", "1e-300",
                   "--output", (d / "b.csv").string()});
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("no point converged"), std::string::npos) << r.err;
    fs::remove_all(d);
}

TEST(HardeningCli, OutputsToDevicesAndLinksAreWrittenThrough) {
    const fs::path d = freshFolder("outputs");
    auto r = spinscape({"trim", "--model", "alflex", "--output", "/dev/null"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
    fs::create_directories(d / "real");
    { std::ofstream(d / "real" / "t.json") << "old"; }
    fs::create_symlink(fs::path("real") / "t.json", d / "t.json");
    r = spinscape({"trim", "--model", "alflex", "--output", (d / "t.json").string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(d / "t.json")));
    EXPECT_TRUE(readJson(d / "real" / "t.json").contains("result"));
    r = spinscape({"trim", "--model", "alflex", "--output", ""});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--output"), std::string::npos) << r.err;
    fs::remove_all(d);
}

TEST(HardeningCli, SimulateTrimsAircraftAsTheHelpSays) {
    const fs::path d = freshFolder("climb");
    const std::vector<std::string> args{"simulate", "--model", "f111a", "--condition", "climb", "--gamma", "10",
                                        "--set", "h=20000", "--set", "V=500", "--duration", "0.1",
                                        "--output", (d / "h.csv").string(), "--events", (d / "e.json").string()};
    auto r = spinscape(args);
    ASSERT_EQ(r.exit_code, 0) << all(args) << r.err;
    const auto events = readJson(d / "e.json");
    EXPECT_EQ(events.at("run").at("start").at("init"), "trim") << events.dump();
    EXPECT_EQ(events.at("run").at("start").at("condition"), "climb");
    // The history starts on the 10 deg climb (it was level before: --gamma ignored).
    std::ifstream in(d / "h.csv");
    std::string header, row;
    std::getline(in, header);
    std::getline(in, row);
    std::stringstream hs(header), rs(row);
    std::string h, v;
    double gamma = -999;
    while (std::getline(hs, h, ',') && std::getline(rs, v, ','))
        if (h == "gamma[deg]") gamma = std::stod(v);
    EXPECT_NEAR(gamma, 10.0, 0.01) << header;
    // Not a trim: the trim options are refused, not ignored.
    r = spinscape({"simulate", "--model", "f111a", "--init", "default", "--gamma", "10"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--gamma: only used with --init trim"), std::string::npos) << r.err;
    fs::remove_all(d);
}

TEST(HardeningCli, ModelWarningsArePrintedOnceAndDescriptionsShown) {
    const fs::path d = freshFolder("warnings");
    std::ifstream in(fs::path(SPINSCAPE_RESOURCE_DIR) / "models" / "normal_forms" / "fold.json");
    nlohmann::json j = nlohmann::json::parse(in);
    j["states"][0]["unti"] = "deg";  // misspelt "unit": the state stays in unit 1
    std::ofstream(d / "fold.json") << j.dump(2);
    auto r = spinscape({"describe", "--model", (d / "fold.json").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(countLines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("unti"), std::string::npos) << r.err;
    // simulate loads the model twice for a trim; a session many times: still one line.
    r = spinscape({"simulate", "--model", (d / "fold.json").string(), "--init", "equilibrium", "--duration", "0.1"});
    EXPECT_EQ(countLines(r.err), 1) << r.err;
    r = spinscape({"describe", "--model", "alflex"});
    EXPECT_NE(r.out.find("ALFLEX reentry-vehicle model plane"), std::string::npos) << r.out;
    r = spinscape({"describe", "--model", "alflex", "--json"});
    EXPECT_NE(nlohmann::json::parse(r.out).at("description").get<std::string>().find("ALFLEX"), std::string::npos);
    fs::remove_all(d);
}

TEST(HardeningCli, ContinueUsesTheModelsParameterRange) {
    const fs::path d = freshFolder("free");
    const std::string special = (d / "s.json").string();
    auto r = spinscape({"continue", "--model", "alflex", "--free", "delta_a", "--set", "delta_e=7", "--special", special});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto free = readJson(special).at("run").at("free");
    EXPECT_DOUBLE_EQ(free.at("min").get<double>(), -20.0);  // alflex.json /parameter_ranges/delta_a
    EXPECT_DOUBLE_EQ(free.at("max").get<double>(), 20.0);
    r = spinscape({"continue", "--model", "alflex", "--free", "delta_a=-30:20", "--special", special});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("must stay in the model's range [-20, 20] deg"), std::string::npos) << r.err;
    // --ds-max below the default --ds lowers ds instead of failing.
    r = spinscape({"continue", "--model", "fold", "--free", "mu=-1:1", "--ds-max", "0.1", "--special", special});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    fs::remove_all(d);
}

// Issue 9 item 6: the F-111A elevator branch's BP lies beyond the elevator stop (Warley 1973
// App. A: delta_e in [-25, 10] deg), so continue refuses the range unless asked explicitly;
// asked, the BP is located and the run says the model is extrapolated. The forward end at the
// pitch bound (theta = -90 deg, item 2 of the brief) is no failure.
TEST(HardeningCli, ContinueBeyondTheModelsRangeOnlyWhenAskedAndLocatesTheF111aBranchPoint) {
    const fs::path d = freshFolder("beyond");
    const std::string special = (d / "s.json").string();
    std::vector<std::string> args{"continue", "--model", "f111a", "--free", "delta_e=-40:10", "--start", "trim",
                                  "--condition", "level", "--set", "V=500", "--both", "--show", "alpha",
                                  "--special", special};
    auto r = spinscape(args);
    EXPECT_EQ(r.exit_code, 2) << all(args);
    EXPECT_NE(r.err.find("must stay in the model's range [-25, 10] deg"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--allow-outside-range"), std::string::npos) << r.err;
    args.push_back("--allow-outside-range");
    r = spinscape(args);
    ASSERT_EQ(r.exit_code, 0) << all(args) << r.err;
    EXPECT_NE(r.out.find("BP delta_e=-31.7"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("extrapolated"), std::string::npos) << r.out;
    EXPECT_EQ(r.err.find("did not converge"), std::string::npos) << r.err;
    const auto j = readJson(special);
    const auto& branch = j.at("branches").at(0);
    EXPECT_EQ(branch.value("stop_detail", ""), "");
    EXPECT_EQ(branch.at("stop_forward").get<std::string>(), "state-bound-reached");
    int bp = 0;
    for (const auto& sp : branch.at("special_points")) {
        if (sp.at("type") != "BP") continue;
        ++bp;
        EXPECT_TRUE(sp.at("converged").get<bool>());
    }
    EXPECT_EQ(bp, 1);
    fs::remove_all(d);
}

}  // namespace
