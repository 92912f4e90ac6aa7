#include "gui/TimePlotDock.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <algorithm>
#include <qcustomplot.h>

#include "gui/AircraftPose.h"
#include "gui/StudyController.h"

namespace spinscape::app {

TimePlotDock::TimePlotDock(StudyController& controller, QWidget* parent)
    : QWidget(parent), controller_(controller), panel_(new widgets::PlotPanel(this)), columns_(new QComboBox(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* bar = new QHBoxLayout;
    bar->addWidget(new QLabel(tr("y:"), this));
    bar->addWidget(columns_, 1);
    layout->addLayout(bar);
    layout->addWidget(panel_, 1);
    connect(columns_, &QComboBox::activated, this, &TimePlotDock::redraw);
    connect(&controller_, &StudyController::resultChanged, this, [this](int id) {
        const auto* c = controller_.study().find(id);
        if (c && c->kind == core::study::ComputationKind::Simulation && controller_.study().result(id).simulation)
            showRun(id);
    });
    connect(panel_, &widgets::PlotPanel::clicked, this, [this](double t, double) {
        const auto* c = controller_.study().find(run_);
        if (!c || !controller_.study().result(run_).simulation) return;
        const auto& sim = *controller_.study().result(run_).simulation;
        if (sim.times.empty()) return;
        const auto it = std::lower_bound(sim.times.begin(), sim.times.end(), t);
        const auto i = static_cast<std::size_t>(std::min<std::ptrdiff_t>(it - sim.times.begin(), static_cast<std::ptrdiff_t>(sim.times.size()) - 1));
        emit attitudeAt(attitudeAtSample(sim, i), sim.times[i]);
    });
}

void TimePlotDock::showRun(int id) {
    const bool first = run_ != id;
    run_ = id;
    const auto& sim = *controller_.study().result(id).simulation;
    if (first || columns_->count() == 0) {
        const QString keep = columns_->currentText();
        columns_->clear();
        for (const auto& v : sim.columns) columns_->addItem(QString::fromStdString(v.name + " [" + v.display_unit + "]"));
        const int k = columns_->findText(keep);
        const int p = columns_->findText(QStringLiteral("p [deg/s]"));
        columns_->setCurrentIndex(k >= 0 ? k : (p >= 0 ? p : 0));
    }
    redraw();
}

void TimePlotDock::redraw() {
    const auto* c = controller_.study().find(run_);
    if (!c || !controller_.study().result(run_).simulation) return;
    const auto& sim = *controller_.study().result(run_).simulation;
    const int col = columns_->currentIndex();
    if (col < 0) return;
    const auto& var = sim.columns[static_cast<std::size_t>(col)];
    widgets::PlotSeries s;
    s.name = QString::fromStdString(var.name);
    s.x = sim.times;
    for (std::size_t i = 0; i < sim.sampleCount(); ++i) s.y.push_back(var.toDisplay(sim.at(i, col)));
    s.in_legend = false;
    panel_->clear();
    panel_->setTitle(QString::fromStdString(c->name + " #" + std::to_string(run_) + ": " + controller_.study().result(run_).message));
    panel_->setAxisLabels(tr("t [s]"), columns_->currentText());
    panel_->addSeries(std::vector<widgets::PlotSeries>{s});
    panel_->plot()->legend->setVisible(false);
    panel_->replot();
}

}  // namespace spinscape::app
