// The continuation panel computes the branch `spinscape continue` computes for the same
// inputs (issue 10 item 9): the F-111A wind8 elevator branch of the GUI benchmark (delta_e
// over its stops, trim start, both directions, display scaling, ds_max 0.5), set up through
// the widgets, against the CLI's --special JSON: one branch, the same number of points at
// the same parameter values, the same special points. At delta_a = 0 the branch has 4.9 k
// points, at the benchmark's other value 0.001 deg (the symmetry broken) 9.2 k: the 7.5 k
// average the GUI benchmark counted was that edit, not other defaults.
#include <gtest/gtest.h>

#include <QGroupBox>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"
#include "WorkstationDriver.h"

namespace {

namespace fs = std::filesystem;
namespace study = spinscape::core::study;
using spinscape::app::MainWindow;
using namespace spinscape::testing;

nlohmann::json cliBranch(const std::string& delta_a) {
    const fs::path out = spinscape::testing::scratchFile("gui_cli_branch.json");
    const auto r = runProcess({SPINSCAPE_EXE, "continue", "--model", "f111a", "--free", "delta_e", "--start", "trim",
                               "--both", "--ds-max", "0.5", "--set", "delta_a=" + delta_a, "--special", out.string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(out);
    nlohmann::json j = nlohmann::json::parse(in);
    fs::remove(out);
    return j;
}

void expectSameBranch(const study::Result& gui, const nlohmann::json& cli, const std::string& what) {
    ASSERT_EQ(gui.branches.size(), cli.at("branches").size()) << what;
    for (std::size_t b = 0; b < gui.branches.size(); ++b) {
        const auto& g = gui.branches[b];
        const auto& c = cli["branches"][b];
        ASSERT_EQ(g.points.size(), c.at("points").size()) << what << " branch " << b;
        for (std::size_t i = 0; i < g.points.size(); i += 97)
            EXPECT_NEAR(g.points[i].parameter, c["points"][i].at("parameter").get<double>(), 1e-12) << what << " point " << i;
        ASSERT_EQ(g.special_points.size(), c.at("special_points").size()) << what;
        for (std::size_t k = 0; k < g.special_points.size(); ++k) {
            const auto& sp = c["special_points"][k];
            EXPECT_EQ(std::string(spinscape::core::continuation::label(g.special_points[k].type)), sp.at("type").get<std::string>());
            EXPECT_NEAR(g.special_points[k].parameters[g.free_parameter],
                        sp.at("parameters").at(static_cast<std::size_t>(g.free_parameter)).get<double>(), 1e-12)
                << what << " special point " << k;
        }
    }
}

TEST(GuiCliBranch, F111AElevatorBranchEqualsTheCommandLines) {
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    auto* panel = w.continuationPanel();
    ASSERT_TRUE(chooseText(panel->modelBox(), "f111a"));
    ASSERT_TRUE(chooseText(panel->freeBox(), "delta_e"));  // range: the elevator's stops
    panel->discoverBox()->setChecked(false);
    panel->startBox()->setCurrentIndex(2);  // trim at the given values
    panel->advancedBox()->setChecked(true);
    ASSERT_TRUE(chooseText(panel->scalingBox(), "display"));
    typeInto(panel->dsMaxEdit(), "0.5");
    ASSERT_TRUE(setFixed(*panel, "delta_a", "0"));
    const int id = runAndWait(w);
    ASSERT_GE(id, 0) << panel->errorLabel()->text().toStdString();
    auto& controller = w.studyController();
    ASSERT_EQ(controller.study().result(id).status, study::ResultStatus::Finished);
    const nlohmann::json symmetric = cliBranch("0");
    expectSameBranch(controller.study().result(id), symmetric, "delta_a = 0");
    const std::size_t n0 = controller.study().result(id).pointCount();

    // The benchmark's other value, by editing the cell (Enter recomputes the run).
    ASSERT_TRUE(setFixed(*panel, "delta_a", "0.001"));
    ASSERT_TRUE(waitUntil([&] { return !controller.busy() && controller.study().result(id).status == study::ResultStatus::Finished; }, 60000));
    expectSameBranch(controller.study().result(id), cliBranch("0.001"), "delta_a = 0.001");
    EXPECT_GT(controller.study().result(id).pointCount(), n0 + n0 / 2) << "the asymmetric branch is the longer one";
}

}  // namespace
