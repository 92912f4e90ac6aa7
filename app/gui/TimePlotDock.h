#pragma once
// Time histories of the study's simulations: the chosen run and column against t; a click
// selects a time and moves the aircraft to that time of that run (its real angles).

#include <QWidget>

#include "spinscape/render/Attitude.h"
#include "spinscape/widgets/PlotPanel.h"

class QComboBox;

namespace spinscape::app {

class StudyController;

class TimePlotDock : public QWidget {
    Q_OBJECT
public:
    TimePlotDock(StudyController& controller, QWidget* parent = nullptr);
    widgets::PlotPanel* panel() { return panel_; }
    /// Shows this simulation (the newest by default).
    void showRun(int id);
    int shownRun() const { return run_; }

signals:
    void attitudeAt(const spinscape::render::Attitude& attitude, double t);

private:
    void redraw();
    StudyController& controller_;
    widgets::PlotPanel* panel_;
    QComboBox* columns_;
    int run_ = -1;
};

}  // namespace spinscape::app
