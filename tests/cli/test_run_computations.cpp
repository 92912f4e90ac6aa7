// `spinscape run` executes a study's computations (issue 10 item 1), on the study of
// RunComputationsFixture.h: the files `run` writes equal what `continue`, `curve`, `trim`
// and `simulate` write for the same inputs; the results it embeds equal the window's
// in-process results; a second run restores them byte for byte; --only takes computation
// ids; a failure is reported and the others still run; a curve whose parent is recomputed
// takes its start from it again.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "RunComputationsFixture.h"

using namespace run_computations;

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
