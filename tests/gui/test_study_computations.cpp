// The compute panels' computations in the study file, through the real window: a branch
// from the Continuation panel and a cycle family from its Hopf point, a point selected by
// a click, Save As, close, reopen: the same computations with the same results (bit for
// bit, compared through their JSON), the same tree, the same Branches plot and selection,
// and nothing recomputed. Then undo/redo of adding, removing, renaming and editing a
// computation.
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <QStandardPaths>
#include <QTest>
#include <QTreeWidget>
#include <QUndoStack>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <qcustomplot.h>

#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"
#include "StudyWorkstation.h"
#include "WorkstationDriver.h"
#include "gui/BranchPlotDock.h"
#include "gui/ComputationUndo.h"
#include "gui/CycleDock.h"
#include "gui/InspectorDock.h"
#include "gui/MainWindow.h"
#include "gui/SessionController.h"
#include "gui/StudyController.h"
#include "gui/StudyDocument.h"
#include "gui/StudyTreeDock.h"
#include "spinscape/core/study/ComputationArchive.h"
#include "spinscape/widgets/PlotPanel.h"

namespace spinscape {
namespace {

namespace fs = std::filesystem;
namespace cont = core::continuation;
namespace study = core::study;
using namespace testing;

struct Workstation : StudyWorkstation {
    int runs_started = 0;
    Workstation() : StudyWorkstation(1400, 900) {
        QObject::connect(&window.studyController(), &app::StudyController::runStarted, [this] { ++runs_started; });
    }
    bool waitIdle(int id) {
        auto& c = window.studyController();
        return waitUntil([&] {
            const auto st = c.study().result(id).status;
            return !c.busy() && st != study::ResultStatus::Queued && st != study::ResultStatus::Running;
        }, 120000);
    }
};

// Every computation with its result, as the study file would hold it.
std::map<int, std::string> studyJson(const app::StudyController& c) {
    std::map<int, std::string> out;
    for (int id : c.study().ids()) out[id] = study::computationJson(*c.study().find(id), c.study().result(id)).dump();
    return out;
}

std::string treeText(QTreeWidgetItem* item, int depth = 0) {
    std::string s = std::string(static_cast<std::size_t>(depth), ' ') + item->text(0).toStdString() + " | " +
                    item->text(1).toStdString() + "\n";
    for (int i = 0; i < item->childCount(); ++i) s += treeText(item->child(i), depth + 1);
    return s;
}

std::string treeText(app::MainWindow& w) {
    std::string s;
    QTreeWidget* t = w.studyTree()->tree();
    for (int i = 0; i < t->topLevelItemCount(); ++i) s += treeText(t->topLevelItem(i));
    return s;
}

// Names, sizes and end points of every named curve of the Branches plot (not the selection
// ring, which a redraw before saving may have dropped), and its axes.
std::string plotText(app::MainWindow& w) {
    QCustomPlot* p = w.branchPlot()->panel()->plot();
    std::string s = w.branchPlot()->panel()->xLabel().toStdString() + " / " + w.branchPlot()->panel()->yLabel().toStdString();
    s += " x " + std::to_string(p->xAxis->range().lower) + ".." + std::to_string(p->xAxis->range().upper);
    for (int i = 0; i < p->plottableCount(); ++i)
        if (auto* c = qobject_cast<QCPCurve*>(p->plottable(i)); c && !c->data()->isEmpty() && !c->name().isEmpty())
            s += "\n" + c->name().toStdString() + " " + std::to_string(c->data()->size()) + " " +
                 std::to_string(c->data()->constBegin()->key) + "," + std::to_string((c->data()->constEnd() - 1)->value);
    return s;
}

void screenshot(app::MainWindow& w, const std::string& name) {
    QApplication::processEvents();
    w.grab().save(QString::fromStdString((fs::path(SPINSCAPE_BINARY_DIR) / ("study-computations-" + name + ".png")).string()));
}

class StudyComputationsGui : public ::testing::Test {
protected:
    void SetUp() override { QStandardPaths::setTestModeEnabled(true); }
};

TEST_F(StudyComputationsGui, BranchAndCycleFamilyReopenAsTheyWereWithoutComputing) {
    const fs::path dir = spinscape::testing::scratchFolder("study-computations");
    fs::create_directories(dir / "elsewhere");
    const fs::path file = dir / "elsewhere" / "panels.json";
    std::map<int, std::string> saved;
    std::string tree, plot;
    app::PointRef selected;
    QString inspector_header, inspector_point;
    int cycle_id = -1;
    {
        Workstation w;
        ASSERT_TRUE(setUpContinuation(w.window, "alflex", "delta_a", "-20", "20"));
        ASSERT_TRUE(setFixed(*w.window.continuationPanel(), "delta_e", "7"));
        const int branch_id = runAndWait(w.window);
        ASSERT_GT(branch_id, 0);
        ASSERT_TRUE(w.document.isModified()) << "adding a computation is an edit";
        ASSERT_TRUE(w.window.branchPlot()->setAxes("delta_a", "p"));
        const app::PointRef hb = findSpecial(w.window.studyController().study(), branch_id, false, cont::SpecialPointType::HB);
        ASSERT_GE(hb.special, 0);
        ASSERT_TRUE(clickPoint(w.window, hb));
        ASSERT_EQ(w.window.selection().current(), hb);
        auto* dock = w.window.cycleDock();
        dock->ntst()->setValue(30);
        dock->maxSteps()->setValue(12);
        QTest::mouseClick(w.window.inspector()->cycleButton(), Qt::LeftButton);
        cycle_id = w.window.studyController().study().ids().back();
        ASSERT_NE(cycle_id, branch_id);
        ASSERT_TRUE(w.waitIdle(cycle_id));
        ASSERT_FALSE(w.window.studyController().study().result(cycle_id).cycle_families.empty());
        ASSERT_TRUE(clickPoint(w.window, hb));
        selected = w.window.selection().current();
        inspector_header = w.window.inspector()->header()->text();
        inspector_point = w.window.inspector()->pointJson();
        ASSERT_FALSE(inspector_point.isEmpty());
        screenshot(w.window, "1-computed");
        saved = studyJson(w.window.studyController());
        tree = treeText(w.window);
        plot = plotText(w.window);
        ASSERT_EQ(saved.size(), 2u);
        ASSERT_TRUE(w.document.saveAs(QString::fromStdString(file.string())));
        EXPECT_FALSE(w.document.isModified());
    }
    Workstation w;
    ASSERT_TRUE(w.openAndWait(file));
    screenshot(w.window, "2-reopened");
    EXPECT_EQ(w.runs_started, 0) << "a saved computation was computed again";
    EXPECT_EQ(studyJson(w.window.studyController()), saved);
    EXPECT_EQ(treeText(w.window), tree);
    EXPECT_EQ(plotText(w.window), plot);
    EXPECT_EQ(w.window.selection().current(), selected);
    EXPECT_EQ(w.window.inspector()->header()->text(), inspector_header);
    EXPECT_EQ(w.window.inspector()->pointJson(), inspector_point);
    EXPECT_FALSE(w.document.isModified());
    EXPECT_NE(w.window.studyController().study().find(cycle_id)->provenance.describe().find("HB"), std::string::npos);

    // Remove the cycle family, undo (back with its result, not computed), redo, undo.
    auto& c = w.window.studyController();
    ASSERT_TRUE(w.document.computationEditor().remove(cycle_id));
    EXPECT_EQ(c.study().find(cycle_id), nullptr);
    EXPECT_EQ(w.window.studyTree()->itemOf(cycle_id), nullptr);
    EXPECT_TRUE(w.document.isModified());
    w.document.undoStack().undo();
    ASSERT_NE(c.study().find(cycle_id), nullptr);
    EXPECT_EQ(studyJson(c), saved);
    EXPECT_EQ(treeText(w.window), tree);
    EXPECT_FALSE(w.document.isModified());
    w.document.undoStack().redo();
    EXPECT_EQ(c.study().find(cycle_id), nullptr);
    w.document.undoStack().undo();
    EXPECT_EQ(studyJson(c), saved);
    // Rename, undo.
    ASSERT_TRUE(w.document.computationEditor().rename(cycle_id, "my cycles"));
    EXPECT_EQ(c.study().find(cycle_id)->name, "my cycles");
    EXPECT_NE(w.window.studyTree()->itemOf(cycle_id)->text(0).indexOf(QStringLiteral("my cycles")), -1);
    w.document.undoStack().undo();
    EXPECT_EQ(studyJson(c), saved);
    QApplication::processEvents();
    EXPECT_EQ(w.runs_started, 0);

    // Add a computation from the panel; undo removes it, redo brings its result back
    // without computing it again.
    const int before_runs = w.runs_started;
    ASSERT_TRUE(setUpContinuation(w.window, "alflex", "delta_a", "-20", "20"));
    ASSERT_TRUE(setFixed(*w.window.continuationPanel(), "delta_e", "5"));
    const int added = runAndWait(w.window);
    ASSERT_GT(added, cycle_id);
    EXPECT_EQ(w.runs_started, before_runs + 1);
    const std::string added_json = study::computationJson(*c.study().find(added), c.study().result(added)).dump();
    w.document.undoStack().undo();
    EXPECT_EQ(c.study().find(added), nullptr);
    EXPECT_EQ(studyJson(c), saved);
    w.document.undoStack().redo();
    ASSERT_NE(c.study().find(added), nullptr);
    EXPECT_EQ(study::computationJson(*c.study().find(added), c.study().result(added)).dump(), added_json);
    QApplication::processEvents();
    EXPECT_EQ(w.runs_started, before_runs + 1) << "redo computed again";

    // Edit (a panel's re-submit): recomputed; undo puts the earlier inputs and result back
    // and redo the edited ones, neither computing.
    study::Computation edited = *c.study().find(added);
    edited.continuation.problem.parameter_max = 10.0 / core::kDegPerRad;
    c.resubmit(edited);
    ASSERT_TRUE(w.waitIdle(added));
    EXPECT_EQ(w.runs_started, before_runs + 2);
    const std::string edited_json = study::computationJson(*c.study().find(added), c.study().result(added)).dump();
    ASSERT_NE(edited_json, added_json);
    w.document.undoStack().undo();
    EXPECT_EQ(study::computationJson(*c.study().find(added), c.study().result(added)).dump(), added_json);
    w.document.undoStack().redo();
    EXPECT_EQ(study::computationJson(*c.study().find(added), c.study().result(added)).dump(), edited_json);
    QApplication::processEvents();
    EXPECT_EQ(w.runs_started, before_runs + 2);
    screenshot(w.window, "3-after-undo-redo");
}

// A study of one branch with many points (eigenvalues and tangents kept): tens of MB of
// JSON, which takes seconds to parse and verify. The event loop must keep turning.
TEST_F(StudyComputationsGui, OpeningALargeStudyKeepsTheEventLoopTurning) {
    const fs::path dir = spinscape::testing::scratchFolder("study-large");
    const fs::path file = dir / "large.json";
    std::size_t points = 0;
    {
        study::Study s;
        study::Computation c;
        c.id = 1;
        c.name = "large";
        c.model = {"alflex", ""};
        c.system = s.model(c.model);
        const auto n = c.system->stateCount();
        c.continuation.problem = cont::makeProblem(c.system, "delta_a", c.system->defaultParameters(),
                                                   c.system->defaultState(), -0.3, 0.3);
        study::Result r;
        r.status = study::ResultStatus::Finished;
        cont::Branch b;
        b.parameters = c.system->defaultParameters();
        b.points.resize(40000);
        for (std::size_t i = 0; i < b.points.size(); ++i) {
            auto& p = b.points[i];
            p.state = core::Vector::LinSpaced(n, 0.001 * static_cast<double>(i), 1.0 / 3.0 + static_cast<double>(i));
            p.parameter = std::sin(0.001 * static_cast<double>(i));
            p.eigenvalues = Eigen::VectorXcd::Constant(n, {std::cos(static_cast<double>(i)), 1.0 / 7.0});
            p.tangent = core::Vector::Constant(n + 1, 1.0 / (1.0 + static_cast<double>(i)));
            p.stability.label = "S";
        }
        r.branches.push_back(b);
        points = b.points.size();
        core::study::StudyFile f;
        f.computations.push_back({c, r, study::computationFingerprint(c), false});
        core::study::writeStudyFile(f, file, dir);
    }
    ASSERT_GT(fs::file_size(file), 10u * 1000 * 1000);
    Workstation w;
    int ticks = 0;
    qint64 longest_gap = 0;
    QElapsedTimer since_tick;
    QTimer timer;
    timer.setInterval(10);
    QObject::connect(&timer, &QTimer::timeout, [&] {
        if (since_tick.isValid()) longest_gap = std::max(longest_gap, since_tick.elapsed());
        since_tick.restart();
        ++ticks;
    });
    timer.start();
    QElapsedTimer opening;
    opening.start();
    ASSERT_TRUE(w.document.open(QString::fromStdString(file.string())));
    const qint64 took = opening.elapsed();
    timer.stop();
    std::cout << "[ measured ] opening a " << fs::file_size(file) / 1000000 << " MB study took " << took
              << " ms; the event loop turned " << ticks << " times, longest gap " << longest_gap << " ms\n";
    ASSERT_EQ(w.window.studyController().study().ids().size(), 1u);
    EXPECT_EQ(w.window.studyController().study().result(1).branches.at(0).points.size(), points);
    EXPECT_EQ(w.runs_started, 0);
    // At 10 ms the timer fires about took/10 times when the loop turns; on the GUI thread
    // the parse would starve it (one tick at the end).
    EXPECT_GE(ticks, std::max<qint64>(3, took / 100));
    EXPECT_LT(longest_gap, std::max<qint64>(1000, took / 3));
}

}  // namespace
}  // namespace spinscape
