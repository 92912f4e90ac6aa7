// One pipeline (docs/pipeline.md) through the real binary: the ALFLEX and F-111A recipes run
// end to end and every joint is checked (the start each step records equals the point it
// names, found here independently from the earlier step's files, to 1e-10, and the step
// began there); --start trim performs the trim the options ask for or is refused; replay
// reproduces a result and notices a changed one; a file model is found from another folder.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"

namespace fs = std::filesystem;
using nlohmann::json;
using spinscape::testing::countLines;
using spinscape::testing::runProcess;

namespace {

fs::path scratchDir(const std::string& name) {
    return spinscape::testing::scratchFolder("pipeline_" + name);
}

std::vector<std::string> cmd(std::vector<std::string> a) {
    a.insert(a.begin(), SPINSCAPE_EXE);
    return a;
}

json readJson(const fs::path& p) {
    std::ifstream in(p);
    json j;
    in >> j;
    return j;
}

/// Rows of a CSV as {column header: number}, text cells under "special"/"stability" dropped.
std::vector<std::map<std::string, double>> readCsvRows(const fs::path& p,
                                                       std::vector<std::string>* labels = nullptr) {
    std::ifstream in(p);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header;
    std::stringstream hs(line);
    for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
    std::vector<std::map<std::string, double>> rows;
    while (std::getline(in, line)) {
        std::map<std::string, double> row;
        std::stringstream ls(line);
        std::string cell, label;
        for (std::size_t c = 0; c < header.size() && std::getline(ls, cell, ','); ++c) {
            if (header[c] == "special")
                label = cell;
            else if (header[c] != "stability" && !cell.empty())
                row[header[c]] = std::stod(cell);
        }
        rows.push_back(row);
        if (labels) labels->push_back(label);
    }
    return rows;
}

/// The row nearest the targets (Euclidean in display units), among rows with the label if given.
std::map<std::string, double> nearestRow(const fs::path& csv,
                                         const std::map<std::string, double>& targets,
                                         const std::string& label = "") {
    std::vector<std::string> labels;
    const auto rows = readCsvRows(csv, &labels);
    double best = 1e300;
    std::map<std::string, double> out;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (!label.empty() && labels[i] != label) continue;
        double d = 0.0;
        for (const auto& [name, v] : targets) d += std::pow(rows[i].at(name) - v, 2);
        if (d < best) best = d, out = rows[i];
    }
    return out;
}

/// Every "name[unit]" of `expected` matches `actual` to 1e-10 (relative to max(1, |value|)).
void expectSameValues(const json& expected, const json& actual, const std::string& joint) {
    ASSERT_TRUE(expected.is_object() && !expected.empty()) << joint;
    for (const auto& [name, v] : expected.items()) {
        ASSERT_TRUE(actual.contains(name)) << joint << ": " << name;
        EXPECT_NEAR(actual[name].get<double>(), v.get<double>(),
                    1e-10 * std::max(1.0, std::abs(v.get<double>())))
            << joint << ": " << name;
    }
}

/// The same for a CSV row (keys "name[unit]") against a record's display values.
void expectRow(const std::map<std::string, double>& row, const json& display,
               const std::string& joint) {
    ASSERT_FALSE(row.empty()) << joint;
    for (const auto& [name, v] : display.items()) {
        ASSERT_TRUE(row.count(name)) << joint << ": " << name;
        EXPECT_NEAR(v.get<double>(), row.at(name), 1e-10 * std::max(1.0, std::abs(row.at(name))))
            << joint << ": " << name;
    }
}

void expectVector(const json& a, const json& b, const std::string& joint) {
    ASSERT_EQ(a.size(), b.size()) << joint;
    for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_NEAR(a[i].get<double>(), b[i].get<double>(),
                    1e-10 * std::max(1.0, std::abs(b[i].get<double>())))
            << joint << " [" << i << "]";
}

/// The first special point of `type` in a continuation result.
json firstSpecial(const json& result, const std::string& type) {
    for (const auto& sp : result.at("special_points"))
        if (sp.at("type") == type) return sp;
    ADD_FAILURE() << "no " << type;
    return json::object();
}

/// The branch of a continue result that starts at its start point, and that point.
json branchStart(const json& result) {
    const auto& origins = result.at("run").at("branch_origins");
    for (std::size_t b = 0; b < origins.size(); ++b)
        if (origins[b] == "start") {
            const auto& br = result.at("branches")[b];
            return br.at("points")[br.at("start_index").get<std::size_t>()];
        }
    ADD_FAILURE() << "no start branch";
    return json::object();
}

/// trim -> continue: the trim's state and every parameter come along, and the branch began there.
void expectBranchFromTrim(const json& trim, const json& branch) {
    const json& start = branch.at("run").at("start");
    expectSameValues(trim.at("result").at("state"), start.at("state_display"),
                     "trim -> branch state");
    expectSameValues(trim.at("result").at("parameters"), start.at("parameters_display"),
                     "trim -> branch parameters");
    for (const auto& [name, source] : start.at("values").items())
        EXPECT_EQ(source, "start") << name;
    expectVector(start.at("state"), branchStart(branch).at("state"), "branch began at the trim");
}

spinscape::testing::ProcessResult runRecipe(const std::string& name, const fs::path& dir) {
    spinscape::testing::ProcessOptions o;
    o.timeout_s = 600;
    return runProcess(
        {"env", std::string("SPINSCAPE=") + SPINSCAPE_EXE, "bash",
         (fs::path(SPINSCAPE_RESOURCE_DIR) / "recipes" / name).string(), dir.string()},
        o);
}

TEST(PipelineCli, F111aChainRunsEndToEndAndEveryJointHolds) {
    const fs::path d = scratchDir("f111a");
    const auto r = runRecipe("f111a-chain.sh", d);
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    const json trim = readJson(d / "trim.json"), branch = readJson(d / "branch.json");
    // trim -> branch: the level trim's state and every parameter (thrust, delta_e) come along.
    expectBranchFromTrim(trim, branch);
    // branch#HB,delta_e=-13.4 -> Hopf curve: the HB nearest -13.4 deg, where stability is lost.
    const json hopf = readJson(d / "hopf.json");
    const auto hb = nearestRow(d / "branch.csv", {{"delta_e[deg]", -13.4}}, "HB");
    EXPECT_NEAR(hb.at("delta_e[deg]"), -13.43, 0.01);  // docs/continuation.md, F-111A table
    expectRow(hb, hopf.at("run").at("start").at("state_display"), "HB -> curve state");
    expectRow(hb, hopf.at("run").at("start").at("parameters_display"), "HB -> curve parameters");
    EXPECT_GT(hopf.at("curves")[0].at("points").size(), 2u);
    // branch#delta_e=-25 -> spin search: the nearest point's controls.
    const json spins = readJson(d / "spins.json");
    const auto at25 = nearestRow(d / "branch.csv", {{"delta_e[deg]", -25.0}});
    expectRow(at25, spins.at("run").at("start").at("parameters_display"),
              "delta_e=-25 -> spin search");
    EXPECT_FALSE(spins.at("equilibria").empty());
    // branch#delta_e=-14 -> departure: the nearest point, and the history starts there + beta 1
    // deg.
    const json events = readJson(d / "departure.json");
    const json& sim = events.at("run").at("start").at("start");
    const auto at14 = nearestRow(d / "branch.csv", {{"delta_e[deg]", -14.0}});
    expectRow(at14, sim.at("state_display"), "delta_e=-14 -> simulation state");
    expectRow(at14, sim.at("parameters_display"), "delta_e=-14 -> simulation parameters");
    const auto first = readCsvRows(d / "departure.csv").front();
    EXPECT_NEAR(first.at("alpha[deg]"), at14.at("alpha[deg]"), 1e-9);
    EXPECT_NEAR(first.at("beta[deg]"), at14.at("beta[deg]") + 1.0, 1e-9);
    for (const json* j : {&trim, &branch, &hopf, &spins, &events})
        EXPECT_GE(j->at("run").at("compute_seconds").get<double>(), 0.0);
    // replay: the branch is reproduced; a changed number is found.
    const auto replay = runProcess(cmd({"replay", (d / "branch.json").string()}));
    EXPECT_EQ(replay.exit_code, 0) << replay.out << replay.err;
    EXPECT_NE(replay.out.find("reproduced"), std::string::npos) << replay.out;
    json changed = branch;
    changed["branches"][0]["points"][3]["state"][1] =
        changed["branches"][0]["points"][3]["state"][1].get<double>() + 1e-6;
    std::ofstream(d / "branch.json") << changed.dump(1);
    const auto differs = runProcess(cmd({"replay", (d / "branch.json").string()}));
    EXPECT_EQ(differs.exit_code, 1) << differs.out << differs.err;
    EXPECT_NE(differs.err.find("/branches/0/points/3/state/1"), std::string::npos) << differs.err;
}

TEST(PipelineCli, AlflexChainRunsEndToEndAndEveryJointHolds) {
    const fs::path d = scratchDir("alflex");
    const auto r = runRecipe("alflex-chain.sh", d);
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    const json trim = readJson(d / "trim.json"), branch = readJson(d / "branch.json");
    expectBranchFromTrim(trim, branch);
    const json fold = readJson(d / "fold.json");
    const json lp1 = firstSpecial(branch, "LP");
    expectVector(lp1.at("state"), fold.at("run").at("start").at("state"), "LP1 -> fold curve");
    expectVector(lp1.at("parameters"), fold.at("run").at("start").at("parameters"),
                 "LP1 -> fold curve");
    if (fs::exists(d / "cycles.json")) {  // the step the lead enables with `cycles`
        const json cycles = readJson(d / "cycles.json");
        expectVector(firstSpecial(branch, "HB").at("state"),
                     cycles.at("run").at("start").at("state"), "HB1 -> cycles");
    }
    // branch#p=300 -> simulation; the history's first row is that point + 5 deg/s of p.
    const json events = readJson(d / "roll.json");
    const auto roll = nearestRow(d / "branch.csv", {{"p[deg/s]", 300.0}});
    expectRow(roll, events.at("run").at("start").at("start").at("state_display"),
              "p=300 -> simulation");
    const auto first = readCsvRows(d / "roll.csv").front();
    EXPECT_NEAR(first.at("p[deg/s]"), roll.at("p[deg/s]") + 5.0, 1e-9);
    EXPECT_NEAR(first.at("r[deg/s]"), roll.at("r[deg/s]"), 1e-9);
    // branch#EP,delta_a=20,p=... -> basin equilibria, all at delta_a = 20.
    const json basin = readJson(d / "basin.json");
    const auto& eqs = basin.at("run").at("equilibria");
    ASSERT_EQ(eqs.size(), 2u);
    expectRow(nearestRow(d / "branch.csv", {{"delta_a[deg]", 20.0}, {"p[deg/s]", 370.0}}, "EP"),
              eqs[0].at("state_display"), "EP roll -> basin");
    expectRow(nearestRow(d / "branch.csv", {{"delta_a[deg]", 20.0}, {"p[deg/s]", -65.0}}, "EP"),
              eqs[1].at("state_display"), "EP trivial -> basin");
    EXPECT_NEAR(eqs[0].at("parameters_display").at("delta_a[deg]").get<double>(), 20.0, 1e-10);
}

TEST(PipelineCli, StartTrimPerformsTheTrimTheOptionsAskForOrIsRefused) {
    const fs::path d = scratchDir("trim");
    ASSERT_EQ(runProcess(cmd({"trim", "--model", "f111a", "--condition", "level", "--set",
                              "h=20000", "--set", "V=500", "--output", (d / "t.json").string()}))
                  .exit_code,
              0);
    const auto r =
        runProcess(cmd({"continue", "--model", "f111a", "--free", "delta_e=-25:10", "--start",
                        "trim", "--condition", "level", "--set", "h=20000", "--set", "V=500",
                        "--max-steps", "3", "--special", (d / "b.json").string()}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json t = readJson(d / "t.json"), b = readJson(d / "b.json");
    expectSameValues(t.at("result").at("state"), b.at("run").at("start").at("state_display"),
                     "--start trim level");
    expectSameValues(t.at("result").at("parameters"),
                     b.at("run").at("start").at("parameters_display"), "--start trim level");
    const auto refused =
        runProcess(cmd({"continue", "--model", "f111a", "--free", "delta_e=-25:10", "--start",
                        "trim", "--set", "V=500", "--special", (d / "c.json").string()}));
    EXPECT_EQ(refused.exit_code, 2);
    EXPECT_EQ(countLines(refused.err), 1) << refused.err;
    EXPECT_NE(refused.err.find("--condition level"), std::string::npos) << refused.err;
    EXPECT_FALSE(fs::exists(d / "c.json"));
}

TEST(PipelineCli, SelectorsAndInlineJsonOnTheCommandLine) {
    const fs::path d = scratchDir("selectors");
    const std::string special = (d / "fold.json").string();
    ASSERT_EQ(runProcess(cmd({"continue", "--model", "fold", "--free", "mu=-1:1", "--start",
                              "default", "--both", "--special", special}))
                  .exit_code,
              0);
    // #-1 is the last special point; an index past the end names the count, not 2^64 - 1.
    const auto last = runProcess(cmd({"continue", "--model", "fold", "--free", "mu=-1:1", "--start",
                                      special + "#-1", "--special", (d / "a.json").string()}));
    EXPECT_EQ(last.exit_code, 0) << last.err;
    const auto bad = runProcess(cmd({"continue", "--model", "fold", "--free", "mu=-1:1", "--start",
                                     special + "#9", "--special", (d / "b.json").string()}));
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_EQ(countLines(bad.err), 1) << bad.err;
    EXPECT_NE(bad.err.find("out of range"), std::string::npos) << bad.err;
    EXPECT_EQ(bad.err.find("18446744073709551615"), std::string::npos) << bad.err;
    // Inline JSON, as the help shows: the start state x = 0.5 (mu = 0.25 is then an equilibrium).
    const auto inl = runProcess(
        cmd({"continue", "--model", "fold", "--free", "mu=-1:1", "--set", "mu=0.25", "--start",
             R"({"state": {"x": 0.5}})", "--special", (d / "c.json").string()}));
    ASSERT_EQ(inl.exit_code, 0) << inl.err;
    EXPECT_NEAR(readJson(d / "c.json").at("run").at("start").at("state")[0].get<double>(), 0.5,
                1e-15);
    // A history is a start at a time: simulate from t = 0.5 of another simulation.
    ASSERT_EQ(runProcess(cmd({"simulate", "--model", "alflex", "--set", "delta_e=7", "--state",
                              "p=50", "--duration", "1", "--output", (d / "h.csv").string()}))
                  .exit_code,
              0);
    // (A history has no parameter columns: delta_e is set again.)
    const auto again = runProcess(cmd({"simulate", "--model", "alflex", "--set", "delta_e=7",
                                       "--init", (d / "h.csv").string() + "#t=0.5", "--duration",
                                       "0.5", "--output", (d / "h2.csv").string()}));
    ASSERT_EQ(again.exit_code, 0) << again.err;
    const auto h = readCsvRows(d / "h.csv"), h2 = readCsvRows(d / "h2.csv");
    std::map<std::string, double> at05;
    for (const auto& row : h)
        if (std::abs(row.at("t[s]") - 0.5) < 1e-9) at05 = row;
    ASSERT_FALSE(at05.empty());
    for (const char* c : {"alpha[deg]", "beta[deg]", "p[deg/s]", "q[deg/s]", "r[deg/s]"})
        EXPECT_NEAR(h2.front().at(c), at05.at(c), 1e-10 * std::max(1.0, std::abs(at05.at(c)))) << c;
    // The end of the second run equals the first run's end (same model, same controls).
    for (const char* c : {"alpha[deg]", "p[deg/s]"})
        EXPECT_NEAR(h2.back().at(c), h.back().at(c), 1e-6 * std::max(1.0, std::abs(h.back().at(c))))
            << c;
}

TEST(PipelineCli, CurveFindsARelativeFileModelFromAnotherFolder) {
    const fs::path d = scratchDir("folders");
    const fs::path model = fs::path(SPINSCAPE_RESOURCE_DIR) / "models/normal_forms/cusp.json";
    fs::create_directories(d / "a" / "models");
    fs::create_directories(d / "b");
    fs::copy_file(model, d / "a" / "models" / "cusp.json", fs::copy_options::overwrite_existing);
    const auto c = runProcess({"env", "-C", (d / "a").string(), SPINSCAPE_EXE, "continue",
                               "--model", "models/cusp.json", "--free", "b=-1:1", "--set", "a=-1",
                               "--start", "default", "--both", "--special", "special.json"});
    ASSERT_EQ(c.exit_code, 0) << c.err;
    const auto r =
        runProcess({"env", "-C", (d / "b").string(), SPINSCAPE_EXE, "curve", "--from",
                    "../a/special.json#LP1", "--free", "a=-2:-0.5", "--special", "curve.json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(d / "b" / "curve.json"));
}

}  // namespace
