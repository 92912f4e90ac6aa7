#pragma once
// Drives the real workstation window the way a user does, for the gui tests and the gui
// benchmarks: choose a model, set fields and table cells (committed as by Enter), press
// buttons, wait for the worker while the event loop runs, click points at their screen
// position.

#include <QApplication>
#include <QCheckBox>
#include <QGroupBox>
#include <QLabel>
#include <QComboBox>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <functional>
#include <qcustomplot.h>
#include <string>

#include "gui/BranchPlotDock.h"
#include "gui/ContinuationPanel.h"
#include "gui/MainWindow.h"
#include "gui/StudyController.h"
#include "gui/SurfacePanel.h"
#include "gui/SurfacePicker.h"

namespace spinscape::testing {

/// Runs the event loop until pred() or timeout; returns pred(). It waits for events (a 2 ms
/// timer wakes it to look again) instead of spinning: a spinning GUI thread took a core of
/// this 2-core machine from the worker it waited for, and counted as the GUI's CPU time in
/// the benchmarks.
inline bool waitUntil(const std::function<bool()>& pred, int timeout_ms) {
    QElapsedTimer timer;
    timer.start();
    QTimer wake;
    wake.start(2);
    while (!pred() && timer.elapsed() < timeout_ms)
        QApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents);
    return pred();
}

inline bool chooseText(QComboBox* box, const QString& text) {
    const int i = box->findText(text);
    if (i < 0) return false;
    box->setCurrentIndex(i);
    return true;
}

/// Types text into a line edit as a user would (select all, type).
inline void typeInto(QLineEdit* edit, const QString& text) {
    edit->selectAll();
    QTest::keyClicks(edit, text);
}

/// Sets a fixed parameter's table cell, committed as by Enter (itemChanged); false if the
/// parameter is not in the table.
inline bool setFixed(app::ContinuationPanel& panel, const QString& name, const QString& value) {
    QTableWidget* t = panel.fixedTable();
    for (int r = 0; r < t->rowCount(); ++r)
        if (t->item(r, 0)->text() == name) {
            t->item(r, 1)->setText(value);
            return true;
        }
    return false;
}

inline QString fixedValue(app::ContinuationPanel& panel, const QString& name) {
    QTableWidget* t = panel.fixedTable();
    for (int r = 0; r < t->rowCount(); ++r)
        if (t->item(r, 0)->text() == name) return t->item(r, 1)->text();
    return {};
}

/// Model, free parameter and range in the continuation panel (through its widgets).
inline bool setUpContinuation(app::MainWindow& w, const QString& model, const QString& free, const QString& lo,
                              const QString& hi) {
    auto* panel = w.continuationPanel();
    if (!chooseText(panel->modelBox(), model) || !chooseText(panel->freeBox(), free)) return false;
    typeInto(panel->minEdit(), lo);
    typeInto(panel->maxEdit(), hi);
    return true;
}

/// Presses Run and waits for the run to finish; returns its id (-1 on timeout or refusal).
inline int runAndWait(app::MainWindow& w, int timeout_ms = 60000) {
    auto* panel = w.continuationPanel();
    const int before = panel->lastRunId();
    QTest::mouseClick(panel->runButton(), Qt::LeftButton);
    const int id = panel->lastRunId();
    if (id == before) return -1;
    const bool done = waitUntil([&] { return !w.studyController().busy() &&
                                             w.studyController().study().result(id).status != core::study::ResultStatus::Queued &&
                                             w.studyController().study().result(id).status != core::study::ResultStatus::Running; },
                                timeout_ms);
    QApplication::processEvents();
    return done ? id : -1;
}

/// Clicks the branch plot at the screen position of a point; false if it is not shown.
inline bool clickPoint(app::MainWindow& w, const app::PointRef& ref) {
    auto* dock = w.branchPlot();
    const auto at = dock->plotPosition(ref);
    if (!at) return false;
    const QPointF px = dock->panel()->pixelOf(at->x(), at->y());
    QTest::mouseClick(dock->panel()->plot(), Qt::LeftButton, Qt::NoModifier, px.toPoint());
    return true;
}

/// The first converged special point of this type in a result's branches (or curves), as
/// the plot's marker refers to it; invalid if there is none.
inline app::PointRef findSpecial(const core::study::Study& s, int id, bool curve,
                                 core::continuation::SpecialPointType type) {
    const auto& r = s.result(id);
    const std::size_t n = curve ? r.curves.size() : r.branches.size();
    for (std::size_t b = 0; b < n; ++b) {
        const auto& sps = curve ? r.curves[b].special_points : r.branches[b].special_points;
        for (std::size_t k = 0; k < sps.size(); ++k)
            if (sps[k].type == type && sps[k].converged)
                return {id, static_cast<int>(b), curve, static_cast<int>(sps[k].bracket_indices[0]), static_cast<int>(k)};
    }
    return {};
}

/// The Surface panel's second parameter, its range (display units) and rows, through its widgets.
inline bool setUpSurface(app::MainWindow& w, const QString& second, const QString& lo, const QString& hi,
                         const QString& rows) {
    auto* panel = w.surfacePanel();
    if (!chooseText(panel->secondParameter(), second)) return false;
    typeInto(panel->minEdit(), lo);
    typeInto(panel->maxEdit(), hi);
    typeInto(panel->rowsEdit(), rows);
    return true;
}

/// Presses the Surface panel's Run and waits until the window shows that surface; returns
/// its id (-1 on timeout or refusal).
inline int runSurfaceAndWait(app::MainWindow& w, int timeout_ms = 60000) {
    auto* panel = w.surfacePanel();
    const int before = panel->lastRunId();
    QTest::mouseClick(panel->runButton(), Qt::LeftButton);
    const int id = panel->lastRunId();
    if (id < 0 || id == before) return -1;
    return waitUntil([&] { return w.showingSurface() && w.surfacePicker()->surfaceId() == id; }, timeout_ms) ? id : -1;
}

}  // namespace spinscape::testing
