// `spinscape run` with study files: --save-study embeds the results, a second run restores
// them instead of recomputing (same bytes), an edited scenario makes its run stale, and
// --format / a figure's "format" write PNG, SVG and PDF; a bad format is refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"

namespace fs = std::filesystem;
using spinscape::testing::runProcess;

namespace {

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

fs::path setUpStudy(const std::string& name) {
    const fs::path root = spinscape::testing::scratchFolder("study-cli-" + name);
    fs::create_directories(root / "scenarios");
    fs::create_directories(root / "studies");
    fs::copy_file(fs::path(SPINSCAPE_RESOURCE_DIR) / "scenarios" / "alflex_roll_jump.json",
                  root / "scenarios" / "jump.json");
    std::ofstream(root / "studies" / "s.json") << R"({
  "format": "spinscape-session", "version": 1,
  "runs": [
    {"id": "roll", "type": "continue", "model": "alflex", "free": "delta_a=-20:20",
     "set": {"delta_e": 7}, "start": "trivial", "both": true,
     "outputs": {"output": "roll.csv", "special": "roll-special.json"}},
    {"id": "jump", "type": "simulate", "files": {"scenario": "../scenarios/jump.json"},
     "outputs": {"output": "jump.csv"}}
  ],
  "figures": [
    {"id": "roll-p", "type": "branch-plot", "run": "roll", "x": "delta_a", "y": "p", "file": "roll-p.png"},
    {"id": "jump-p", "type": "time-plot", "run": "jump", "y": ["p"], "file": "jump.png", "format": ["pdf"]}
  ]
})";
    return root;
}

}  // namespace

TEST(StudyCli, SavedStudyRestoresItsResultsAndMarksAStaleRun) {
    const fs::path root = setUpStudy("restore");
    const fs::path study = root / "studies" / "s.json", saved = root / "studies" / "saved.json";
    auto r = runProcess({SPINSCAPE_EXE, "run", study.string(), "--output-dir", (root / "out1").string(), "--no-figures",
                         "--save-study", saved.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(readAll(saved));
    EXPECT_EQ(j["version"], 2);
    EXPECT_EQ(j["results"]["roll"]["files"]["roll.csv"].get<std::string>(), readAll(root / "out1" / "roll.csv"));

    r = runProcess({SPINSCAPE_EXE, "run", saved.string(), "--output-dir", (root / "out2").string(), "--no-figures"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("[roll] restored from the study"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("[jump] restored from the study"), std::string::npos) << r.out;
    EXPECT_EQ(readAll(root / "out2" / "roll.csv"), readAll(root / "out1" / "roll.csv"));

    // The scenario changes: only the simulation is computed again.
    {
        auto scenario = nlohmann::json::parse(readAll(root / "scenarios" / "jump.json"));
        scenario["description"] = "edited";
        std::ofstream(root / "scenarios" / "jump.json") << scenario.dump(2);
    }
    r = runProcess({SPINSCAPE_EXE, "run", saved.string(), "--output-dir", (root / "out3").string(), "--no-figures"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("[roll] restored from the study"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("[jump] restored from the study"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("[jump] spinscape simulate"), std::string::npos) << r.out;
}

TEST(StudyCli, FormatsForPlotFigures) {
    const fs::path root = setUpStudy("formats");
    const fs::path out = root / "out";
    auto r = runProcess({SPINSCAPE_EXE, "run", (root / "studies" / "s.json").string(), "--output-dir", out.string(),
                         "--format", "png,svg,pdf"});
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    EXPECT_EQ(readAll(out / "roll-p.png").substr(1, 3), "PNG");
    const std::string svg = readAll(out / "roll-p.svg");
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("delta_a"), std::string::npos);
    EXPECT_EQ(readAll(out / "roll-p.pdf").substr(0, 5), "%PDF-");
    // The figure's own "format" wins over --format.
    EXPECT_EQ(readAll(out / "jump.pdf").substr(0, 5), "%PDF-");
    EXPECT_FALSE(fs::exists(out / "jump.svg"));

    r = runProcess({SPINSCAPE_EXE, "run", (root / "studies" / "s.json").string(), "--output-dir", out.string(),
                    "--format", "png,jpg"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--format: 'jpg' is not an image format"), std::string::npos) << r.err;
}
