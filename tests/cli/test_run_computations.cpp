// `spinscape run` executes a study's computations (issue 10 item 1): a study made through
// the workstation's own code path (core::study: the panels' Computation values, the
// window's runComputation for what a derived computation starts from) with a
// continuation, a fold curve from its LP, a trim and a simulation from that trim. The files
// `run` writes equal what `continue`, `curve`, `trim` and `simulate` write for the same
// inputs; the results it embeds equal the window's in-process results; a second run
// restores them byte for byte; --only takes computation ids; a failure is reported and the
// others still run; a curve whose parent is recomputed takes its start from it again. A
// map (counts) and a limit-cycle family are checked against `map --counts` and `cycles`.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "spinscape/core/analysis/Discovery.h"
#include "spinscape/core/analysis/EquilibriumSolver.h"
#include "spinscape/core/cycles/CycleProblem.h"
#include "spinscape/core/study/ComputationRunner.h"
#include "spinscape/core/study/Study.h"
#include "spinscape/core/study/StudyFile.h"
#include "spinscape/core/study/StudyOrder.h"

namespace fs = std::filesystem;
namespace study = spinscape::core::study;
namespace cont = spinscape::core::continuation;
using nlohmann::json;
using spinscape::core::Vector;
using spinscape::testing::runProcess;

namespace {

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

json readJson(const fs::path& p) {
    return json::parse(readAll(p));
}

std::vector<std::vector<std::string>> csvCells(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> cells;
        std::stringstream ls(line);
        for (std::string cell; std::getline(ls, cell, ',');) cells.push_back(cell);
        rows.push_back(std::move(cells));
    }
    return rows;
}

json withoutRun(json j) {
    j.erase("run");
    return j;
}

json withoutSeconds(json j) {
    j.erase("seconds");
    return j;
}

// The continuation options of a `continue` command line without options (ContinuationCli.cpp).
cont::ContinuationOptions commandLineDefaults() {
    cont::ContinuationOptions o;
    o.scaling = cont::ScalingMode::Display;
    o.ds = 0.5;
    o.ds_max = 2.0;
    return o;
}

// The four computations as the panels make them, the window's own results of them, the
// command lines' files and the first `spinscape run` over the study.
struct Shared {
    ~Shared() {  // SPINSCAPE_KEEP_TEST_FILES=1 keeps the folder to look at
        std::error_code ec;
        if (!root.empty() && !std::getenv("SPINSCAPE_KEEP_TEST_FILES")) fs::remove_all(root, ec);
    }
    fs::path root;
    study::Study study;
    std::map<int, study::Result> window;  // runComputation in this process, as the GUI worker
    int lp = -1;                          // index of the LP in the branch's special points
    std::string error;
    spinscape::testing::ProcessResult run;
};

study::StudyFile queuedStudy(const study::Study& s, const std::vector<int>& ids) {
    study::StudyFile file;
    file.session.title = "computations";
    for (int id : ids) {
        const study::Computation& c = *s.find(id);
        file.computations.push_back({c, study::Result{}, study::computationFingerprint(c), false});
    }
    return file;
}

// Fills `s` (in place: its destructor removes the folder, so it is never copied).
void buildShared(Shared& s) {
    s.root = fs::temp_directory_path() / ("spinscape-run-computations-" + std::to_string(getpid()));
    fs::remove_all(s.root);
    fs::create_directories(s.root / "cli");
    const study::ModelRef alflex{"alflex", ""};
    const auto sys = s.study.model(alflex);
    const auto& P = sys->parameters();
    const auto ke = *sys->parameterIndex("delta_e"), ka = *sys->parameterIndex("delta_a");
    const auto kp = *sys->stateIndex("p");
    // The branch at delta_e = 3 deg has two folds and two Hopf points; the trim is at 7 deg.
    Vector p = sys->defaultParameters(), p7 = p;
    p[ke] = P[static_cast<std::size_t>(ke)].fromDisplay(3.0);
    p7[ke] = P[static_cast<std::size_t>(ke)].fromDisplay(7.0);

    // 1: continuation in delta_a over [-20, 20] deg at delta_e = 3 deg from the trivial start (the
    // panel's "trivial": the default state, Newton-corrected when it is not an equilibrium).
    Vector x = sys->defaultState();
    Vector f(sys->stateCount());
    sys->evaluate(x, p, f);
    if (f.cwiseQuotient(spinscape::core::analysis::displayScale(*sys)).norm() > 1e-8) {
        const auto r = spinscape::core::analysis::equilibriumFrom(*sys, x, p);
        if (!r.converged) {
            s.error = "no trivial equilibrium";
            return;
        }
        x = r.state;
    }
    study::Computation c1;
    c1.kind = study::ComputationKind::Continuation;
    c1.name = "continuation in delta_a";
    c1.model = alflex;
    c1.system = sys;
    c1.options = commandLineDefaults();
    const auto& va = P[static_cast<std::size_t>(ka)];
    c1.continuation.problem =
        cont::makeProblem(sys, "delta_a", p, x, va.fromDisplay(-20), va.fromDisplay(20));
    const int id1 = s.study.add(c1);
    s.window[id1] = study::runComputation(*s.study.find(id1));
    s.study.setResult(id1, s.window[id1]);
    const cont::Branch& branch = s.window[id1].branches.at(0);
    for (std::size_t k = 0; k < branch.special_points.size() && s.lp < 0; ++k)
        if (branch.special_points[k].type == cont::SpecialPointType::LP) s.lp = static_cast<int>(k);
    if (s.lp < 0) {
        s.error = "the branch has no LP";
        return;
    }

    // 2: the fold curve from that LP in (delta_a, delta_e), delta_e over [-10, 13] deg (the
    // inspector's "Follow in two parameters", MainWindow::followCurve).
    const cont::SpecialPoint& sp = branch.special_points[static_cast<std::size_t>(s.lp)];
    study::Computation c2;
    c2.kind = study::ComputationKind::Curve;
    c2.name = "fold curve in (delta_a, delta_e)";
    c2.model = alflex;
    c2.system = sys;
    c2.options = c1.options;
    c2.curve.problem = cont::curveProblemFrom(branch, sys, sp, ke);
    const auto& ve = P[static_cast<std::size_t>(ke)];
    c2.curve.problem.parameter_min = {branch.parameter_min, ve.fromDisplay(-10)};
    c2.curve.problem.parameter_max = {branch.parameter_max, ve.fromDisplay(13)};
    c2.provenance = {id1, 0, static_cast<int>(sp.bracket_indices[0]), s.lp, "LP"};
    const int id2 = s.study.add(c2);

    // 3: the equilibrium trim at delta_e = 7 deg, delta_a = 0: the steady roll of the example.
    study::Computation c3;
    c3.kind = study::ComputationKind::Trim;
    c3.name = "trim equilibrium";
    c3.model = alflex;
    c3.system = sys;
    c3.trim.spec.condition = spinscape::core::TrimCondition::Equilibrium;
    c3.trim.state =
        sys->defaultState();  // guessed at the steady roll (p = 100 deg/s, alpha = 8 deg)
    for (const auto& [name, value] : {std::pair{"p", 100.0}, std::pair{"alpha", 8.0}}) {
        const auto i = *sys->stateIndex(name);
        c3.trim.state[i] = sys->states()[static_cast<std::size_t>(i)].fromDisplay(value);
    }
    c3.trim.parameters = p7;
    c3.trim.parameters[ka] = va.fromDisplay(0.0);
    const int id3 = s.study.add(c3);
    s.window[id3] = study::runComputation(*s.study.find(id3));
    s.study.setResult(id3, s.window[id3]);
    if (!s.window[id3].trim || !s.window[id3].trim->converged()) {
        s.error = "the trim did not converge";
        return;
    }

    // 4: a simulation from that trim ("Simulate from here" on its one-point branch) with
    // p perturbed by 10 deg/s, 5 s of RK4 at the default step.
    study::Computation c4;
    c4.kind = study::ComputationKind::Simulation;
    c4.name = "simulation from the trim";
    c4.model = alflex;
    c4.system = sys;
    c4.provenance = {id3, 0, 0, -1, ""};
    const auto& trim_branch = s.window[id3].branches.at(0);
    c4.simulation.parameters = trim_branch.parameters;
    c4.simulation.initial_state = trim_branch.points.at(0).state;
    c4.simulation.initial_state[kp] +=
        sys->states()[static_cast<std::size_t>(kp)].fromDisplay(10.0);
    c4.simulation.duration_s = 5.0;
    c4.simulation.output_interval_s = 0.0;  // every step, as `simulate` without --output-interval
    const int id4 = s.study.add(c4);

    for (int id : {id2, id4}) s.window[id] = study::runComputation(*s.study.find(id));
    study::writeStudyFile(queuedStudy(s.study, {id1, id2, id3, id4}), s.root / "study.json",
                          s.root);

    const std::string exe = SPINSCAPE_EXE, cli = (s.root / "cli").string();
    const std::vector<std::vector<std::string>> commands = {
        {exe, "continue", "--model", "alflex", "--free", "delta_a=-20:20", "--set", "delta_e=3",
         "--start", "trivial", "--both", "--output", cli + "/branches.csv", "--special",
         cli + "/special.json"},
        {exe, "curve", "--from", cli + "/special.json#LP1", "--free", "delta_e=-10:13", "--output",
         cli + "/curve.csv", "--special", cli + "/curve.json"},
        {exe, "trim", "--model", "alflex", "--condition", "equilibrium", "--set", "delta_e=7",
         "--set", "delta_a=0", "--set", "p=100", "--set", "alpha=8", "--output",
         cli + "/trim.json"},
        {exe,          "simulate",
         "--model",    "alflex",
         "--set",      "delta_e=7",
         "--set",      "delta_a=0",
         "--set",      "p=100",
         "--set",      "alpha=8",
         "--init",     "equilibrium",
         "--perturb",  "p=10",
         "--duration", "5",
         "--output",   cli + "/history.csv",
         "--events",   cli + "/events.json"}};
    for (const auto& command : commands) {
        const auto r = runProcess(command);
        if (r.exit_code != 0) {
            s.error = command[1] + ": " + r.err;
            return;
        }
    }
    s.run =
        runProcess({exe, "run", (s.root / "study.json").string(), "--output-dir",
                    (s.root / "out1").string(), "--save-study", (s.root / "saved.json").string()});
}

const Shared& shared() {
    static Shared s;
    static const bool built = (buildShared(s), true);
    (void)built;
    return s;
}

}  // namespace

TEST(RunComputations, WritesWhatTheMatchingCommandsWrite) {
    const Shared& s = shared();
    ASSERT_TRUE(s.error.empty()) << s.error;
    ASSERT_EQ(s.run.exit_code, 0) << s.run.out << s.run.err;
    const fs::path out = s.root / "out1", cli = s.root / "cli";
    for (const char* tag : {"[c1] computing continuation", "[c2] computing curve",
                            "[c3] computing trim", "[c4] computing simulation"})
        EXPECT_NE(s.run.out.find(tag), std::string::npos) << tag << "\n" << s.run.out;

    // Continuation: the branch CSV byte for byte (one writer), the special points as values.
    EXPECT_EQ(readAll(out / "c1-branches.csv"), readAll(cli / "branches.csv"));
    const json special = readJson(out / "c1-special.json");
    EXPECT_EQ(withoutRun(special), withoutRun(readJson(cli / "special.json")));
    EXPECT_EQ(special["run"]["computation"]["id"], 1);
    EXPECT_EQ(special["run"]["free"], readJson(cli / "special.json")["run"]["free"]);

    // Curve from LP 1: the command reads the LP back from special.json (shortest round-trip
    // doubles, so the same values) and the first range from its display-unit record.
    EXPECT_EQ(readAll(out / "c2-curve.csv"), readAll(cli / "curve.csv"));
    const json curve = readJson(out / "c2-curve.json"), cli_curve = readJson(cli / "curve.json");
    ASSERT_EQ(curve["curves"].size(), 1u);
    EXPECT_EQ(withoutRun(curve), withoutRun(cli_curve));
    EXPECT_GT(curve["curves"][0]["points"].size(), 10u);
    EXPECT_EQ(curve["run"]["from"],
              "started from LP " + std::to_string(s.lp + 1) + " of branch 1 of computation 1");

    // Trim: the solution as `trim --output` writes it.
    const json trim = readJson(out / "c3-trim.json"), cli_trim = readJson(cli / "trim.json");
    EXPECT_EQ(trim["result"], cli_trim["result"]);
    EXPECT_EQ(trim["model"], cli_trim["model"]);
    EXPECT_EQ(trim["condition"], cli_trim["condition"]);
    EXPECT_EQ(trim["result"]["status"], "converged");

    // Simulation: the history byte for byte, the events report as values.
    EXPECT_EQ(readAll(out / "c4-history.csv"), readAll(cli / "history.csv"));
    EXPECT_GT(csvCells(readAll(out / "c4-history.csv")).size(), 400u);
    EXPECT_EQ(withoutRun(readJson(out / "c4-events.json")),
              withoutRun(readJson(cli / "events.json")));
}

TEST(RunComputations, EmbeddedResultsAreTheWindowsResults) {
    const Shared& s = shared();
    ASSERT_TRUE(s.error.empty()) << s.error;
    ASSERT_EQ(s.run.exit_code, 0) << s.run.err;
    const study::StudyFile saved = study::readStudyFile(s.root / "saved.json");
    ASSERT_EQ(saved.computations.size(), 4u);
    for (const auto& c : saved.computations) {
        SCOPED_TRACE(c.computation.name);
        EXPECT_TRUE(study::isRestorable(c));
        EXPECT_EQ(c.result.status, study::ResultStatus::Finished);
        // Bit for bit: the archive writes every double in shortest round-trip form.
        EXPECT_EQ(withoutSeconds(study::resultJson(c.result)),
                  withoutSeconds(study::resultJson(s.window.at(c.computation.id))));
    }
}

TEST(RunComputations, SecondRunRestoresByteForByte) {
    const Shared& s = shared();
    ASSERT_TRUE(s.error.empty()) << s.error;
    ASSERT_EQ(s.run.exit_code, 0) << s.run.err;
    const auto r = runProcess({SPINSCAPE_EXE, "run", (s.root / "saved.json").string(),
                               "--output-dir", (s.root / "out2").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out.find("computing"), std::string::npos) << r.out;
    int files = 0;
    for (const auto& entry : fs::directory_iterator(s.root / "out1")) {
        ++files;
        const fs::path name = entry.path().filename();
        EXPECT_EQ(readAll(s.root / "out2" / name), readAll(entry.path())) << name;
    }
    EXPECT_EQ(files, 7);
    for (int id = 1; id <= 4; ++id)
        EXPECT_NE(
            r.out.find("[c" + std::to_string(id) + "] restored from the study (inputs unchanged)"),
            std::string::npos)
            << r.out;
}

TEST(RunComputations, OnlyTakesComputationIds) {
    const Shared& s = shared();
    ASSERT_TRUE(s.error.empty()) << s.error;
    const fs::path out = s.root / "only";
    auto r = runProcess({SPINSCAPE_EXE, "run", (s.root / "saved.json").string(), "--only", "c2",
                         "--recompute", "--output-dir", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("[c2] computing curve"), std::string::npos) << r.out;
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(out))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"c2-curve.csv", "c2-curve.json"}));
    EXPECT_EQ(readAll(out / "c2-curve.csv"), readAll(s.root / "out1" / "c2-curve.csv"));

    r = runProcess({SPINSCAPE_EXE, "run", (s.root / "saved.json").string(), "--only", "3",
                    "--output-dir", (s.root / "only3").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(s.root / "only3" / "c3-trim.json"));
    EXPECT_FALSE(fs::exists(s.root / "only3" / "c1-branches.csv"));

    r = runProcess({SPINSCAPE_EXE, "run", (s.root / "saved.json").string(), "--only", "c9",
                    "--output-dir", (s.root / "only9").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("computations: c1, c2, c3, c4"), std::string::npos) << r.err;
}

TEST(RunComputations, AFailureIsReportedAndTheOthersStillRun) {
    const Shared& s = shared();
    ASSERT_TRUE(s.error.empty()) << s.error;
    study::Study st;
    const auto sys = st.model({"alflex", ""});
    // A level-flight trim on ALFLEX (a wind5 model without V or thrust) fails its checks...
    study::Computation bad = *s.study.find(3);
    bad.id = -1;
    bad.name = "level trim";
    bad.trim.spec.condition = spinscape::core::TrimCondition::Level;
    const int id1 = st.add(bad);
    // ...a simulation derived from it is not run; an independent trim still is.
    study::Computation derived = *s.study.find(4);
    derived.id = -1;
    derived.provenance = {id1, 0, 0, -1, ""};
    const int id2 = st.add(derived);
    study::Computation good = *s.study.find(3);
    good.id = -1;
    const int id3 = st.add(good);
    study::writeStudyFile(queuedStudy(st, {id1, id2, id3}), s.root / "failing.json", s.root);
    const auto r = runProcess({SPINSCAPE_EXE, "run", (s.root / "failing.json").string(),
                               "--output-dir", (s.root / "failing").string()});
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("[c1] level trim: failed: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("[c2] simulation from the trim: failed: not run: computation 1"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(s.root / "failing" / "c2-history.csv"));
    EXPECT_EQ(readJson(s.root / "failing" / "c3-trim.json")["result"],
              readJson(s.root / "cli" / "trim.json")["result"]);
    EXPECT_NE(r.out.find("Finished with 2 failure(s)"), std::string::npos) << r.out;
}

TEST(RunComputations, ACurveFollowsItsRecomputedParent) {
    const Shared& s = shared();
    ASSERT_TRUE(s.error.empty()) << s.error;
    ASSERT_EQ(s.run.exit_code, 0) << s.run.err;
    // The curve first in the file, with a start that is no longer its LP (as after the
    // branch's model changed): `run` computes the branch first and starts the curve at the
    // branch's LP again, which gives the curve of the first run.
    study::StudyFile file = queuedStudy(s.study, {2, 1});
    file.computations[0].computation.curve.problem.start_state[0] += 1e-3;
    file.computations[0].fingerprint =
        study::computationFingerprint(file.computations[0].computation);
    file.computations[0].result = s.window.at(2);  // a finished result that must not be restored
    study::writeStudyFile(file, s.root / "moved.json", s.root);
    const auto r = runProcess({SPINSCAPE_EXE, "run", (s.root / "moved.json").string(),
                               "--output-dir", (s.root / "moved").string(), "--save-study",
                               (s.root / "moved-saved.json").string()});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    const auto branch_at = r.out.find("[c1] computing"),
               moved_at = r.out.find("[c2] start taken again"),
               curve_at = r.out.find("[c2] computing");
    ASSERT_NE(branch_at, std::string::npos) << r.out;
    ASSERT_NE(moved_at, std::string::npos) << r.out;
    ASSERT_NE(curve_at, std::string::npos) << r.out;
    EXPECT_LT(branch_at, moved_at);
    EXPECT_LT(moved_at, curve_at);
    EXPECT_EQ(readAll(s.root / "moved" / "c2-curve.csv"),
              readAll(s.root / "out1" / "c2-curve.csv"));
    const study::StudyFile saved = study::readStudyFile(s.root / "moved-saved.json");
    const auto& sp = s.window.at(1).branches[0].special_points[static_cast<std::size_t>(s.lp)];
    EXPECT_EQ(saved.computations[0].computation.curve.problem.start_state, sp.state);
    EXPECT_TRUE(study::isRestorable(saved.computations[0]));
}

TEST(RunComputations, AMapWritesTheCountsOfMapCounts) {
    const Shared& s = shared();
    ASSERT_TRUE(s.error.empty()) << s.error;
    // The Map panel's computation (counts only) over (delta_a, delta_e), 9 x 7 nodes.
    study::Study st;
    const auto sys = st.model({"alflex", ""});
    const auto& P = sys->parameters();
    const auto ka = *sys->parameterIndex("delta_a"), ke = *sys->parameterIndex("delta_e");
    study::Computation c;
    c.kind = study::ComputationKind::Map;
    c.name = "map over (delta_a, delta_e)";
    c.model = {"alflex", ""};
    c.system = sys;
    auto& g = c.map.counts;
    g.parameter1 = ka;
    g.parameter2 = ke;
    g.parameter1_min = P[static_cast<std::size_t>(ka)].fromDisplay(-20);
    g.parameter1_max = P[static_cast<std::size_t>(ka)].fromDisplay(20);
    g.parameter2_min = P[static_cast<std::size_t>(ke)].fromDisplay(-7);
    g.parameter2_max = P[static_cast<std::size_t>(ke)].fromDisplay(13);
    g.steps1 = 9;
    g.steps2 = 7;
    g.parameters = sys->defaultParameters();
    g.parameters[ke] = P[static_cast<std::size_t>(ke)].fromDisplay(7);
    g.discovery.random_starts = 16;  // the Map panel's and `map`'s default
    g.discovery.deflation_start_limit = 4;
    c.map.curves = false;
    const int id = st.add(c);
    study::writeStudyFile(queuedStudy(st, {id}), s.root / "map.json", s.root);
    auto r = runProcess({SPINSCAPE_EXE, "run", (s.root / "map.json").string(), "--output-dir",
                         (s.root / "map").string()});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    r = runProcess({SPINSCAPE_EXE, "map",
                    "--model",     "alflex",
                    "--set",       "delta_e=7",
                    "--free",      "delta_a=-20:20",
                    "--over",      "delta_e=-7:13",
                    "--steps",     "1",
                    "--lift",      "p",
                    "--grid",      "9x7",
                    "--output",    (s.root / "cli" / "map.json").string(),
                    "--counts",    (s.root / "cli" / "counts.csv").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string counts = readAll(s.root / "map" / "c1-counts.csv");
    EXPECT_EQ(counts, readAll(s.root / "cli" / "counts.csv"));
    EXPECT_EQ(csvCells(counts).size(), 1u + 9u * 7u);
    // Regions of the same grid, as `map --counts` labels them.
    EXPECT_EQ(readJson(s.root / "map" / "c1-map.json")["catastrophe_map"]["regions"],
              readJson(s.root / "cli" / "map.json")["catastrophe_map"]["regions"]);
}

TEST(RunComputations, LimitCyclesFromAHopfPointAsTheCyclesCommand) {
    const Shared& s = shared();
    ASSERT_TRUE(s.error.empty()) << s.error;
    // The Cycles dock's "Continue limit cycle" from HB 1 of the branch (CycleDock.cpp), with
    // the default options, which are also those of `cycles` without options.
    study::Study st;
    study::Computation branch = *s.study.find(1);
    branch.id = -1;
    const int id1 = st.add(branch);
    const study::Result& r1 = s.window.at(1);
    const cont::Branch& b = r1.branches.at(0);
    int hb = -1;
    for (std::size_t k = 0; k < b.special_points.size() && hb < 0; ++k)
        if (b.special_points[k].type == cont::SpecialPointType::HB) hb = static_cast<int>(k);
    ASSERT_GE(hb, 0);
    const cont::SpecialPoint& sp = b.special_points[static_cast<std::size_t>(hb)];
    study::Computation c;
    c.kind = study::ComputationKind::Cycles;
    c.name = "limit cycles in delta_a";
    c.model = branch.model;
    c.system = branch.system;
    c.options = branch.options;
    c.cycles.problem = {branch.system, b.free_parameter, sp.parameters, b.parameter_min,
                        b.parameter_max};
    c.cycles.start = spinscape::core::cycles::startAtHopf(
        c.cycles.problem, c.cycles.options, sp.state, sp.parameters[b.free_parameter]);
    c.provenance = {id1, 0, static_cast<int>(sp.bracket_indices[0]), hb, "HB"};
    const int id2 = st.add(c);
    study::writeStudyFile(queuedStudy(st, {id1, id2}), s.root / "cycles.json", s.root);
    auto r = runProcess({SPINSCAPE_EXE, "run", (s.root / "cycles.json").string(), "--output-dir",
                         (s.root / "cycles").string()});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    const fs::path cli = s.root / "cli";
    r = runProcess({SPINSCAPE_EXE, "cycles", "--from", (cli / "special.json#HB1").string(),
                    "--output", (cli / "cycles.csv").string(), "--special",
                    (cli / "cycles.json").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(readAll(s.root / "cycles" / "c2-cycles.csv"), readAll(cli / "cycles.csv"));
    EXPECT_GT(csvCells(readAll(cli / "cycles.csv")).size(), 10u);
    EXPECT_EQ(withoutRun(readJson(s.root / "cycles" / "c2-cycles.json")),
              withoutRun(readJson(cli / "cycles.json")));
}

TEST(RunComputations, AnUnreadableComputationIsAFailureAndTheOthersRun) {
    const Shared& s = shared();
    ASSERT_TRUE(s.error.empty()) << s.error;
    json j = readJson(s.root / "study.json");
    j["computations"][1]["model"]["name"] = "no-such-model";  // the curve
    std::ofstream(s.root / "unreadable.json") << j.dump(1);
    const auto r = runProcess({SPINSCAPE_EXE, "run", (s.root / "unreadable.json").string(),
                               "--output-dir", (s.root / "unreadable").string()});
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("/computations/1/model"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("[computations] 1 could not be read"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(s.root / "unreadable" / "c2-curve.csv"));
    EXPECT_EQ(readAll(s.root / "unreadable" / "c1-branches.csv"),
              readAll(s.root / "cli" / "branches.csv"));
    EXPECT_TRUE(fs::exists(s.root / "unreadable" / "c4-history.csv"));
}
