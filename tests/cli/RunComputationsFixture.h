#pragma once
// The shared set-up of the `spinscape run` computation tests (test_run_computations.cpp,
// test_run_computation_kinds.cpp): a study made through the workstation's own code path
// (core::study: the panels' Computation values, the window's runComputation for what a
// derived computation starts from) with a continuation, a fold curve from its LP, a trim
// and a simulation from that trim; the window's in-process results; the files of the
// matching command lines; and the first `spinscape run` over the study. Built once per
// test program, in a folder removed at exit (SPINSCAPE_KEEP_TEST_FILES=1 keeps it).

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
#include "ScratchFolder.h"

namespace run_computations {

namespace fs = std::filesystem;
namespace study = spinscape::core::study;
namespace cont = spinscape::core::continuation;
using nlohmann::json;
using spinscape::core::Vector;
using spinscape::testing::runProcess;

inline std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

inline json readJson(const fs::path& p) {
    return json::parse(readAll(p));
}

inline std::vector<std::vector<std::string>> csvCells(const std::string& text) {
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

inline json withoutRun(json j) {
    j.erase("run");
    return j;
}

// Wall times ("seconds" at any depth: the result's, a basin's) differ between two runs.
inline json withoutSeconds(json j) {
    if (j.is_object()) {
        j.erase("seconds");
        for (auto& [key, value] : j.items()) value = withoutSeconds(value);
    }
    return j;
}

// The continuation options of a `continue` command line without options (ContinuationCli.cpp).
inline cont::ContinuationOptions commandLineDefaults() {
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

inline study::StudyFile queuedStudy(const study::Study& s, const std::vector<int>& ids) {
    study::StudyFile file;
    file.session.title = "computations";
    for (int id : ids) {
        const study::Computation& c = *s.find(id);
        file.computations.push_back({c, study::Result{}, study::computationFingerprint(c), false});
    }
    return file;
}

// Fills `s` (in place: its destructor removes the folder, so it is never copied).
inline void buildShared(Shared& s) {
    s.root = spinscape::testing::scratchFolder("run-computations");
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

inline const Shared& shared() {
    static Shared s;
    static const bool built = (buildShared(s), true);
    (void)built;
    return s;
}

}  // namespace run_computations
