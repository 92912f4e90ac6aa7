// The study file (version 2): results embedded bit for bit, fingerprints that mark stale
// results, relative paths rewritten on Save As, migration from version 1, clear errors.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <random>

#include "spinscape/core/Error.h"
#include "spinscape/core/study/StudyFile.h"
#include "ScratchFolder.h"

namespace spinscape::core::study {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path freshDir(const std::string& name) {
    return spinscape::testing::scratchFolder("studyfile-" + name);
}

void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
}

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// A v1 session: a simulation reading a scenario beside the study, and a run that reads the
// simulation's output (so upstream changes must propagate).
const char* kSession = R"({
  "format": "spinscape-session", "version": 1, "title": "t",
  "runs": [
    {"id": "sim", "type": "simulate", "files": {"scenario": "scenarios/s.json"},
     "outputs": {"output": "sim.csv"}},
    {"id": "roll", "type": "continue", "model": "alflex", "free": "delta_a=-20:20",
     "inputs": {"from": "sim.csv"}, "outputs": {"output": "roll.csv", "special": "roll.json"}}
  ],
  "figures": [{"id": "p", "type": "branch-plot", "run": "roll", "x": "delta_a", "y": "p"}],
  "view": {"plot": "p"}
})";

// Numbers as a CLI writes them, with every bit significant: a random double in %.17g.
std::string csvWithFullPrecision() {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1e3, 1e3);
    std::string text = "delta_a [deg],p [deg/s]\n";
    char buf[64];
    for (int i = 0; i < 50; ++i) {
        std::snprintf(buf, sizeof buf, "%.17g,%.17g\n", u(rng), u(rng) * 1e-300);
        text += buf;
    }
    return text;
}

TEST(StudyFile, MigratesVersion1WithNothingComputed) {
    const fs::path dir = freshDir("migrate");
    write(dir / "s.json", kSession);
    const StudyFile study = readStudyFile(dir / "s.json");
    EXPECT_EQ(study.read_version, 1);
    EXPECT_EQ(study.session.runs.size(), 2u);
    EXPECT_TRUE(study.results.empty());
    EXPECT_FALSE(isFresh(study, "roll", dir));
    const json j = toJson(study);
    EXPECT_EQ(j["version"], 2);
    EXPECT_TRUE(j["results"].is_object());
}

TEST(StudyFile, EmbedsResultsBitForBitAndRestoresOnlyFreshOnes) {
    const fs::path dir = freshDir("embed");
    write(dir / "study.json", kSession);
    write(dir / "scenarios" / "s.json", R"({"duration": 10})");
    StudyFile study = readStudyFile(dir / "study.json");
    const fs::path out = dir / "out";
    const std::string csv = csvWithFullPrecision();
    write(out / "sim.csv", "t [s],p [deg/s]\n0,0.1\n");
    write(out / "roll.csv", csv);
    write(out / "roll.json", R"({"special_points": [{"type": "HB", "parameter": 0.30000000000000004}]})");
    ASSERT_TRUE(captureResult(study, "sim", out, dir));
    ASSERT_TRUE(captureResult(study, "roll", out, dir));
    writeStudyFile(study, dir / "study.json", dir);

    const StudyFile back = readStudyFile(dir / "study.json");
    EXPECT_EQ(back.read_version, 2);
    ASSERT_EQ(back.results.count("roll"), 1u);
    EXPECT_EQ(back.results.at("roll").files.at("roll.csv"), csv);  // byte for byte
    EXPECT_TRUE(isFresh(back, "roll", dir));
    const fs::path restored_dir = dir / "restored";
    const auto restored = restoreResults(back, restored_dir, dir);
    EXPECT_EQ(restored.size(), 2u);
    EXPECT_EQ(read(restored_dir / "roll.csv"), csv);
    EXPECT_EQ(read(restored_dir / "roll.json"), read(out / "roll.json"));

    // Editing the scenario makes the simulation stale and, through "inputs", the branch.
    write(dir / "scenarios" / "s.json", R"({"duration": 11})");
    EXPECT_FALSE(isFresh(back, "sim", dir));
    EXPECT_FALSE(isFresh(back, "roll", dir));
    EXPECT_TRUE(restoreResults(back, dir / "restored2", dir).empty());
}

TEST(StudyFile, EditingARunMarksOnlyItAndItsDependentsStale) {
    const fs::path dir = freshDir("stale");
    write(dir / "study.json", kSession);
    write(dir / "scenarios" / "s.json", "{}");
    StudyFile study = readStudyFile(dir / "study.json");
    write(dir / "out" / "sim.csv", "t [s]\n0\n");
    write(dir / "out" / "roll.csv", "x\n1\n");
    write(dir / "out" / "roll.json", "{}");
    ASSERT_TRUE(captureResult(study, "sim", dir / "out", dir));
    ASSERT_TRUE(captureResult(study, "roll", dir / "out", dir));
    for (auto& run : study.session.runs)
        if (run.id == "roll") run.spec["free"] = "delta_a=-10:10";
    EXPECT_TRUE(isFresh(study, "sim", dir));
    EXPECT_FALSE(isFresh(study, "roll", dir));
}

TEST(StudyFile, SaveAsIntoAnotherFolderRewritesPathsAndStaysFresh) {
    const fs::path root = freshDir("saveas");
    const fs::path a = root / "a", b = root / "elsewhere" / "deeper";
    write(a / "study.json", kSession);
    write(a / "scenarios" / "s.json", R"({"x": 1})");
    fs::create_directories(b);
    StudyFile study = readStudyFile(a / "study.json");
    write(a / "out" / "sim.csv", "t [s]\n0\n");
    ASSERT_TRUE(captureResult(study, "sim", a / "out", a));
    writeStudyFile(study, b / "copy.json", a);

    const StudyFile copy = readStudyFile(b / "copy.json");
    const std::string scenario = copy.session.findRun("sim")->spec["files"]["scenario"];
    EXPECT_EQ(scenario, "../../a/scenarios/s.json");
    EXPECT_TRUE(fs::exists(b / scenario));
    EXPECT_TRUE(isFresh(copy, "sim", b));  // content, not path text, is fingerprinted
    // The original in memory is untouched.
    EXPECT_EQ(study.session.findRun("sim")->spec["files"]["scenario"], "scenarios/s.json");
    EXPECT_EQ(rebasePath("/abs/x.json", a, b), "/abs/x.json");
}

TEST(StudyFile, CaptureSkipsARunWhoseOutputsAreIncomplete) {
    const fs::path dir = freshDir("incomplete");
    write(dir / "study.json", kSession);
    StudyFile study = readStudyFile(dir / "study.json");
    write(dir / "out" / "roll.csv", "x\n");  // roll.json missing
    EXPECT_FALSE(captureResult(study, "roll", dir / "out", dir));
    EXPECT_EQ(study.results.count("roll"), 0u);
}

TEST(StudyFile, ErrorsNameTheFileAndField) {
    json j = json::parse(kSession);
    j["version"] = 2;
    j["results"] = {{"nosuch", {{"fingerprint", "0"}, {"files", json::object()}}}};
    EXPECT_NE(messageOf([&] { parseStudyFile(j, "x.json"); }).find("x.json: /results/nosuch: no run"),
              std::string::npos);
    j["results"] = {{"roll", {{"fingerprint", 3}, {"files", json::object()}}}};
    EXPECT_NE(messageOf([&] { parseStudyFile(j, "x.json"); }).find("/results/roll/fingerprint"),
              std::string::npos);
    j["results"] = {{"roll", {{"fingerprint", "0"}, {"files", {{"../evil.csv", "x"}}}}}};
    EXPECT_NE(messageOf([&] { parseStudyFile(j, "x.json"); }).find("/results/roll/files/../evil.csv: must be a plain"),
              std::string::npos);
    j["version"] = 3;
    EXPECT_NE(messageOf([&] { parseStudyFile(j, "x.json"); }).find("x.json: /version: 3 is not supported"),
              std::string::npos);
}

TEST(StudyFile, ResultsFolderIsPerStudyUnderTheCacheRoot) {
    const fs::path f1 = resultsFolder("/home/u/.cache/spinscape", "/data/one/study.json");
    const fs::path f2 = resultsFolder("/home/u/.cache/spinscape", "/data/two/study.json");
    EXPECT_NE(f1, f2);
    EXPECT_EQ(f1.parent_path(), fs::path("/home/u/.cache/spinscape/studies"));
    EXPECT_EQ(f1.filename().string().rfind("study-", 0), 0u);
    EXPECT_EQ(f1, resultsFolder("/home/u/.cache/spinscape", "/data/one/study.json"));
}

}  // namespace
}  // namespace spinscape::core::study
