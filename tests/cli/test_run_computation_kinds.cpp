// `spinscape run` on the other computation kinds (issue 10 item 1): a map's counts equal
// `map --counts`, a limit-cycle family equals `cycles`, a surface and a basin write their
// files from the embedded result; an unreadable entry is a failure and the others run.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "RunComputationsFixture.h"

using namespace run_computations;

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

TEST(RunComputations, SurfaceAndBasinWriteTheirFilesFromTheSameResult) {
    const Shared& s = shared();
    ASSERT_TRUE(s.error.empty()) << s.error;
    study::Study st;
    const study::Computation& branch = *s.study.find(1);
    const auto& sys = *branch.system;
    const auto& problem = branch.continuation.problem;
    const auto ke = *sys.parameterIndex("delta_e");
    const auto& ve = sys.parameters()[static_cast<std::size_t>(ke)];
    // The Surface panel's computation from the branch: 3 rows over delta_e in [-7, 13] deg,
    // with a 5 x 3 count grid.
    study::Computation surface;
    surface.kind = study::ComputationKind::Surface;
    surface.name = "surface over (delta_a, delta_e)";
    surface.model = branch.model;
    surface.system = branch.system;
    auto& o = surface.surface;
    o.parameter1 = problem.free_parameter;
    o.parameter2 = ke;
    o.parameter1_min = problem.parameter_min;
    o.parameter1_max = problem.parameter_max;
    for (double e : {-7.0, 3.0, 13.0}) o.parameter2_values.push_back(ve.fromDisplay(e));
    o.lifted_state = *sys.stateIndex("p");
    o.parameters = problem.parameters;
    o.parameters[ke] = o.parameter2_values.front();
    o.parameter1_start = problem.parameters[problem.free_parameter];
    o.seeds = {problem.start_state};
    o.continuation = branch.options;
    spinscape::core::analysis::CountGridOptions g;
    g.parameter1 = o.parameter1;
    g.parameter2 = ke;
    g.parameter1_min = o.parameter1_min;
    g.parameter1_max = o.parameter1_max;
    g.parameter2_min = ve.fromDisplay(-7);
    g.parameter2_max = ve.fromDisplay(13);
    g.steps1 = 5;
    g.steps2 = 3;
    g.parameters = problem.parameters;
    g.discovery.random_starts = 16;
    g.discovery.deflation_start_limit = 4;
    surface.surface_counts = g;
    const int id1 = st.add(surface);
    // The Basin panel's computation around the trim's steady roll: 5 x 3 cells of 3 s.
    const study::Result& trim = s.window.at(3);
    study::Computation basin;
    basin.kind = study::ComputationKind::Basin;
    basin.name = "basins around the trim";
    basin.model = branch.model;
    basin.system = branch.system;
    basin.basin.model = "alflex";
    basin.basin.x0 = trim.trim->x;
    basin.basin.parameters = trim.trim->p;
    basin.basin.classifier.equilibria.push_back({"roll", trim.trim->x});
    basin.basin.x_axis = {"p", -300, 300, 5};
    basin.basin.y_axis = {"r", -100, 100, 3};
    basin.basin.duration = 3.0;
    const int id2 = st.add(basin);
    std::map<int, study::Result> window;
    for (int id : {id1, id2}) window[id] = study::runComputation(*st.find(id));
    study::writeStudyFile(queuedStudy(st, {id1, id2}), s.root / "surface.json", s.root);
    const auto r = runProcess({SPINSCAPE_EXE, "run", (s.root / "surface.json").string(),
                               "--output-dir", (s.root / "surface").string(), "--save-study",
                               (s.root / "surface-saved.json").string()});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    const fs::path out = s.root / "surface";
    const json sj = readJson(out / "c1-surface.json");
    ASSERT_TRUE(window[id1].surface && window[id1].counts);
    EXPECT_EQ(sj["vertices"].size(), window[id1].surface->vertices.size());
    EXPECT_GT(sj["vertices"].size(), 100u);
    EXPECT_EQ(csvCells(readAll(out / "c1-counts.csv")).size(), 1u + 5u * 3u);
    EXPECT_TRUE(sj.contains("catastrophe_map"));
    EXPECT_EQ(csvCells(readAll(out / "c1-surface.csv")).size(),
              1u + window[id1].surface->vertices.size());
    ASSERT_TRUE(window[id2].basin);
    EXPECT_EQ(csvCells(readAll(out / "c2-basins.csv")).size(), 1u + 15u);
    EXPECT_EQ(readJson(out / "c2-basins.json")["run"]["computation"]["kind"], "basin");
    // And the embedded results are the in-process ones, as for the other kinds.
    const study::StudyFile saved = study::readStudyFile(s.root / "surface-saved.json");
    for (const auto& c : saved.computations)
        EXPECT_EQ(withoutSeconds(study::resultJson(c.result)),
                  withoutSeconds(study::resultJson(window.at(c.computation.id))))
            << c.computation.name;
}
