// The workstation driven as a user drives it (real MainWindow, QTest events, offscreen):
// ALFLEX at delta_e = 7 deg, delta_a free over [-20, 20] deg; the branch grows while it is
// computed; its Hopf point is clicked at its screen position; the inspector's eigenvalues
// equal what `spinscape continue` writes for the same run; the Hopf curve and a simulation
// start from it; a long basin is cancelled. Screenshots of each state go to the build dir.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTimer>
#include <QTreeWidget>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"
#include "WorkstationDriver.h"
#include "gui/BasinPanel.h"
#include "gui/InspectorDock.h"
#include "gui/SimulationPanel.h"
#include "gui/StudyTreeDock.h"
#include "gui/TimePlotDock.h"
#include "gui/ViewControlsPanel.h"
#include "spinscape/core/continuation/ResultIO.h"
#include "spinscape/widgets/RenderView.h"

namespace {

namespace fs = std::filesystem;
namespace cont = spinscape::core::continuation;
namespace study = spinscape::core::study;
using spinscape::app::MainWindow;
using spinscape::app::PointRef;
using namespace spinscape::testing;

void screenshot(MainWindow& w, const std::string& name) {
    QApplication::processEvents();
    const fs::path path = fs::path(SPINSCAPE_BINARY_DIR) / ("workstation-" + name + ".png");
    EXPECT_TRUE(w.grab().save(QString::fromStdString(path.string()))) << path;
}

// The converged HB special point nearest to delta_a = +2.163 deg (the rolling branch's).
PointRef hopfPoint(const study::Study& s, int id) {
    const auto& r = s.result(id);
    PointRef best;
    double best_d = 1e9;
    for (std::size_t b = 0; b < r.branches.size(); ++b)
        for (std::size_t k = 0; k < r.branches[b].special_points.size(); ++k) {
            const auto& sp = r.branches[b].special_points[k];
            if (sp.type != cont::SpecialPointType::HB || !sp.converged) continue;
            const double d = std::abs(sp.parameters[r.branches[b].free_parameter] * spinscape::core::kDegPerRad - 2.163);
            if (d < best_d) {
                best_d = d;
                best = {id, static_cast<int>(b), false, static_cast<int>(sp.bracket_indices[0]), static_cast<int>(k)};
            }
        }
    return best;
}

std::vector<std::complex<double>> sorted(std::vector<std::complex<double>> v) {
    std::sort(v.begin(), v.end(), [](auto a, auto b) { return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag(); });
    return v;
}

// The CLI's special points for the same run as the GUI's.
std::vector<cont::SpecialPoint> cliSpecialPoints() {
    const fs::path out = spinscape::testing::scratchFile("ws_cli.json");
    const auto r = runProcess({SPINSCAPE_EXE, "continue", "--model", "alflex", "--free", "delta_a=-20:20", "--set",
                               "delta_e=7", "--start", "trivial", "--both", "--discover", "--special", out.string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(out);
    const auto j = nlohmann::json::parse(in);
    fs::remove(out);
    std::vector<cont::SpecialPoint> points;
    for (const auto& sp : j.at("special_points")) {
        points.push_back(cont::specialPointFromJson(sp, "cli"));
        // The eigenvalues as written: [[re, im], ...] (specialPointFromJson skips them).
        const auto& mu = sp.at("eigenvalues");
        points.back().eigenvalues.resize(static_cast<Eigen::Index>(mu.size()));
        for (std::size_t i = 0; i < mu.size(); ++i)
            points.back().eigenvalues[static_cast<Eigen::Index>(i)] = {mu[i][0].get<double>(), mu[i][1].get<double>()};
    }
    return points;
}

TEST(Workstation, AlflexBranchFromTheWindowAlone) {
    MainWindow w;
    w.resize(1500, 950);
    w.show();
    auto& controller = w.studyController();
    auto* panel = w.continuationPanel();
    ASSERT_TRUE(setUpContinuation(w, "alflex", "delta_a", "-20", "20"));
    // A value outside the parameter's range is refused at the field, with the CLI's check.
    ASSERT_TRUE(setFixed(*panel, "delta_e", "7"));
    EXPECT_TRUE(panel->errorLabel()->text().isEmpty()) << panel->errorLabel()->text().toStdString();
    ASSERT_TRUE(setFixed(*panel, "delta_e", "1000"));
    EXPECT_TRUE(panel->errorLabel()->text().contains("delta_e")) << panel->errorLabel()->text().toStdString();
    EXPECT_EQ(fixedValue(*panel, "delta_e"), "7");
    ASSERT_TRUE(setFixed(*panel, "delta_e", "abc"));
    EXPECT_FALSE(panel->errorLabel()->text().isEmpty());
    EXPECT_EQ(fixedValue(*panel, "delta_e"), "7");

    QSignalSpy partials(&controller, &spinscape::app::StudyController::resultChanged);
    const int id = runAndWait(w);
    ASSERT_GT(id, 0) << panel->errorLabel()->text().toStdString();
    const auto& result = controller.study().result(id);
    ASSERT_EQ(result.status, study::ResultStatus::Finished) << result.message;
    ASSERT_GE(result.branches.size(), 3u);  // trivial + the disconnected rolling pair
    EXPECT_GE(partials.count(), 2);         // streamed, not only the final result
    ASSERT_TRUE(w.branchPlot()->setAxes("delta_a", "p"));
    EXPECT_GT(w.branchPlot()->panel()->seriesCount(), 6);
    screenshot(w, "1-branch");

    // Click the Hopf point where it is drawn; the selection is that special point.
    const PointRef hb = hopfPoint(controller.study(), id);
    ASSERT_GE(hb.special, 0);
    ASSERT_TRUE(clickPoint(w, hb));
    EXPECT_EQ(w.selection().current(), hb);
    auto* inspector = w.inspector();
    EXPECT_TRUE(inspector->header()->text().contains("stability"));
    auto* table = inspector->eigenvalueTable();
    ASSERT_EQ(table->rowCount(), 5);
    std::vector<std::complex<double>> shown;
    for (int r = 0; r < table->rowCount(); ++r)
        shown.emplace_back(table->item(r, 0)->data(Qt::UserRole).toDouble(), table->item(r, 1)->data(Qt::UserRole).toDouble());
    // The same special point from the command line, matched by its parameters.
    const auto& sp = result.branches[static_cast<std::size_t>(hb.branch)].special_points[static_cast<std::size_t>(hb.special)];
    const std::vector<cont::SpecialPoint> cli = cliSpecialPoints();
    const cont::SpecialPoint* match = nullptr;
    for (const auto& c : cli)
        if (c.type == cont::SpecialPointType::HB && (c.parameters - sp.parameters).norm() < 1e-9) match = &c;
    ASSERT_NE(match, nullptr) << "the CLI found no HB at the GUI's";
    std::vector<std::complex<double>> expected(match->eigenvalues.data(), match->eigenvalues.data() + match->eigenvalues.size());
    const auto a = sorted(shown), b = sorted(expected);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_LT(std::abs(a[i] - b[i]), 1e-9) << i;
    // A Hopf point has a pair on the imaginary axis: damping ratio ~0 there.
    bool critical = false;
    for (int r = 0; r < table->rowCount(); ++r)
        critical = critical || (std::abs(table->item(r, 3)->data(Qt::UserRole).toDouble()) < 1e-6 &&
                                table->item(r, 2)->data(Qt::UserRole).toDouble() > 1.0);
    EXPECT_TRUE(critical);
    // The 3-D view shows the aircraft at that equilibrium: ALFLEX has no Euler angles, so
    // theta = alpha and psi = -beta (wrapped, not clamped).
    const auto& sys = *controller.study().find(id)->system;
    const auto attitude = w.viewControls()->attitude();
    EXPECT_NEAR(attitude.theta_rad, sp.state[sys.requireStateIndex("alpha")], 1e-3);  // spin box: 0.1 deg
    EXPECT_NEAR(attitude.psi_rad, -sp.state[sys.requireStateIndex("beta")], 1e-3);
    EXPECT_DOUBLE_EQ(attitude.phi_rad, 0.0);
    QApplication::processEvents();
    screenshot(w, "2-hopf-selected");

    // Arrow keys step along the branch; Page Down goes to the next special point.
    QApplication::setActiveWindow(&w);
    w.branchPlot()->setFocus();
    QTest::keyClick(w.branchPlot(), Qt::Key_Right);
    EXPECT_EQ(w.selection().current().point, hb.point + 1);
    EXPECT_EQ(w.selection().current().special, -1);
    w.selection().set(hb);

    // Follow the Hopf point in delta_e.
    ASSERT_TRUE(chooseText(inspector->secondParameter(), "delta_e [deg]"));
    typeInto(inspector->secondMin(), "-7");
    typeInto(inspector->secondMax(), "13");
    ASSERT_TRUE(inspector->curveButton()->isEnabled());
    QTest::mouseClick(inspector->curveButton(), Qt::LeftButton);
    const auto ids = controller.study().ids();
    const int curve_id = ids.back();
    ASSERT_NE(curve_id, id);
    ASSERT_TRUE(waitUntil([&] { return !controller.busy(); }, 60000));
    QApplication::processEvents();
    const auto& cr = controller.study().result(curve_id);
    ASSERT_EQ(cr.status, study::ResultStatus::Finished) << cr.message;
    ASSERT_EQ(cr.curves.size(), 1u);
    EXPECT_GT(cr.curves[0].points.size(), 10u);
    EXPECT_EQ(controller.study().find(curve_id)->provenance.special_label, "HB");
    auto* tree_item = w.studyTree()->itemOf(curve_id);
    ASSERT_NE(tree_item, nullptr);
    EXPECT_EQ(tree_item->child(0)->text(1).toStdString().rfind("started from HB", 0), 0u);
    ASSERT_TRUE(w.branchPlot()->setAxes("delta_a", "delta_e"));
    screenshot(w, "3-hopf-curve");
    ASSERT_TRUE(w.branchPlot()->setAxes("delta_a", "p"));

    // Simulate from the selected equilibrium, with a small roll-rate perturbation.
    w.selection().set(hb);
    QTest::mouseClick(inspector->simulateButton(), Qt::LeftButton);
    auto* sim = w.simulationPanel();
    ASSERT_TRUE(sim->runButton()->isEnabled());
    typeInto(sim->durationEdit(), "10");
    QTest::mouseClick(sim->runButton(), Qt::LeftButton);
    const int sim_id = controller.study().ids().back();
    ASSERT_TRUE(waitUntil([&] { return !controller.busy(); }, 60000));
    QApplication::processEvents();
    const auto& sr = controller.study().result(sim_id);
    ASSERT_EQ(sr.status, study::ResultStatus::Finished) << sr.message;
    ASSERT_TRUE(sr.simulation);
    EXPECT_GE(sr.simulation->sampleCount(), 500u);
    // No input: at an equilibrium the run stays there (the HB point is neutrally stable).
    EXPECT_LT((sr.simulation->x_end - sp.state).norm(), 1e-3);
    EXPECT_EQ(w.timePlot()->shownRun(), sim_id);
    screenshot(w, "4-simulation");
}

TEST(Workstation, CancelALongBasinWithinOneSecond) {
    MainWindow w;
    w.resize(1300, 850);
    w.show();
    auto& controller = w.studyController();
    ASSERT_TRUE(setUpContinuation(w, "alflex", "delta_a", "-20", "20"));
    ASSERT_TRUE(setFixed(*w.continuationPanel(), "delta_e", "7"));
    const int id = runAndWait(w);
    ASSERT_GT(id, 0);
    const PointRef hb = hopfPoint(controller.study(), id);
    w.selection().set(hb);
    QTest::mouseClick(w.inspector()->simulateButton(), Qt::LeftButton);
    auto* basin = w.basinPanel();
    typeInto(basin->xAxis(), "p=-300:300:301");  // 90,601 cells of 60 s: minutes of work
    typeInto(basin->yAxis(), "r=-100:100:301");
    typeInto(basin->durationEdit(), "60");
    QTest::mouseClick(basin->runButton(), Qt::LeftButton);
    ASSERT_TRUE(basin->errorLabel()->text().isEmpty()) << basin->errorLabel()->text().toStdString();
    const int basin_id = controller.study().ids().back();
    ASSERT_TRUE(waitUntil([&] { return controller.runningId() == basin_id; }, 5000));
    QTest::qWait(500);
    // The window stays responsive during the run: a zero timer fires promptly.
    QElapsedTimer latency;
    latency.start();
    bool fired = false;
    QTimer::singleShot(0, [&] { fired = true; });
    ASSERT_TRUE(waitUntil([&] { return fired; }, 1000));
    EXPECT_LT(latency.elapsed(), 500);  // generous: the shared 2-core machine may be loaded
    screenshot(w, "5-basin-running");
    ASSERT_TRUE(w.cancelButton()->isEnabled());
    QElapsedTimer timer;
    timer.start();
    QTest::mouseClick(w.cancelButton(), Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return !controller.busy() && controller.study().result(basin_id).status == study::ResultStatus::Cancelled; }, 5000));
    EXPECT_LT(timer.elapsed(), 1000);
    const auto& r = controller.study().result(basin_id);
    ASSERT_TRUE(r.basin);
    EXPECT_GT(r.basin->computedCount(), 0u);
    EXPECT_LT(r.basin->computedCount(), r.basin->cells.size());
    EXPECT_EQ(r.summary().rfind("cancelled", 0), 0u);
}

// Picking by screen distance on a branch that folds back in x: the cusp x' = -(x^3 + a x + b)
// at a = -1 over b in [-1, 1] has three sheets over |b| < 2/(3 sqrt 3); a click on the
// middle (unstable) sheet selects a middle-sheet point, not the one nearest in x on another.
TEST(Workstation, PickingOnAFoldedBranchUsesScreenDistance) {
    MainWindow w;
    w.resize(1300, 850);
    w.show();
    auto& controller = w.studyController();
    ASSERT_TRUE(setUpContinuation(w, "cusp", "b", "-1", "1"));
    w.continuationPanel()->discoverBox()->setChecked(false);
    const int id = runAndWait(w);
    ASSERT_GT(id, 0);
    const auto& branch = controller.study().result(id).branches.at(0);
    // Without a choice of axes the plot shows the free parameter against the first state.
    EXPECT_TRUE(w.branchPlot()->panel()->xLabel().startsWith("b ["));
    EXPECT_TRUE(w.branchPlot()->panel()->yLabel().startsWith("x ["));
    std::vector<std::size_t> folds;
    for (std::size_t k = 0; k < branch.special_points.size(); ++k)
        if (branch.special_points[k].type == cont::SpecialPointType::LP) folds.push_back(k);
    ASSERT_EQ(folds.size(), 2u);  // the two folds
    // Every unstable point (middle sheet), clicked at its position, is the one selected.
    int checked = 0;
    for (std::size_t i = 0; i < branch.points.size(); ++i) {
        if (branch.points[i].stability.label != "U") continue;
        const PointRef ref{id, 0, false, static_cast<int>(i), -1};
        ASSERT_TRUE(clickPoint(w, ref));
        const auto& got = w.selection().current();
        const auto& p = branch.points[static_cast<std::size_t>(got.point)];
        EXPECT_EQ(p.stability.label, "U") << "click on point " << i << " picked point " << got.point;
        EXPECT_NEAR(p.state[0], branch.points[i].state[0], 0.05);
        ++checked;
    }
    EXPECT_GE(checked, 3);
    // Zoomed in on the fold region the folded segments still draw and pick.
    auto* plot = w.branchPlot()->panel()->plot();
    const auto& fold = branch.special_points[folds[0]];
    const double fold_b = fold.parameters[1];
    plot->xAxis->setRange(fold_b - 0.05, fold_b + 0.05);
    plot->yAxis->setRange(fold.state[0] - 0.3, fold.state[0] + 0.3);
    plot->replot();
    w.selection().clear();
    const QPointF px = w.branchPlot()->panel()->pixelOf(fold_b, fold.state[0]);
    QTest::mouseClick(plot, Qt::LeftButton, Qt::NoModifier, px.toPoint());
    ASSERT_TRUE(w.selection().current().valid());
    EXPECT_EQ(w.selection().current().special, static_cast<int>(folds[0]));  // the LP marker itself
    screenshot(w, "6-cusp-zoomed");
}

}  // namespace
