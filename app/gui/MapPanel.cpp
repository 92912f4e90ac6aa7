#include "gui/MapPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>

#include "cli/Arguments.h"
#include "figures/SurfaceFigures.h"
#include "gui/ContinuationPanel.h"
#include "gui/ModelLists.h"
#include "gui/StudyController.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/analysis/SurfaceIO.h"
#include "spinscape/widgets/PlotPanel.h"

namespace spinscape::app {

namespace study = core::study;
using core::InputError;

MapPanel::MapPanel(StudyController& controller, ContinuationPanel& continuation, QWidget* parent)
    : QWidget(parent), controller_(controller), continuation_(continuation), second_(new QComboBox(this)),
      min_(new QLineEdit(QStringLiteral("-7"), this)), max_(new QLineEdit(QStringLiteral("13"), this)),
      grid_(new QLineEdit(QStringLiteral("41x41"), this)), starts_(new QLineEdit(QStringLiteral("16"), this)),
      rows_(new QLineEdit(QStringLiteral("21"), this)), lifted_(new QComboBox(this)),
      curves_(new QCheckBox(tr("fold and Hopf curves over the map (surface rows)"), this)),
      error_(new QLabel(this)), progress_(new QLabel(this)), run_(new QPushButton(tr("Run map"), this)),
      plot_(new widgets::PlotPanel(nullptr)), redraw_(new QTimer(this)) {
    auto* note = new QLabel(tr("Equilibria counted by multi-start Newton and deflation at every node of a grid "
                               "over the Continuation panel's free parameter and range (x) and a second "
                               "parameter (y); the fixed values and start are the Continuation panel's."), this);
    note->setWordWrap(true);
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("color: #b00000"));
    curves_->setChecked(true);
    auto* form = new QFormLayout;
    form->addRow(tr("second parameter (y)"), second_);
    form->addRow(tr("from"), min_);
    form->addRow(tr("to"), max_);
    form->addRow(tr("count grid (W x H nodes)"), grid_);
    form->addRow(tr("Newton starts per node"), starts_);
    form->addRow(tr("curve rows"), rows_);
    form->addRow(tr("lifted state (surface)"), lifted_);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(note);
    layout->addLayout(form);
    layout->addWidget(curves_);
    layout->addWidget(error_);
    layout->addWidget(progress_);
    layout->addWidget(run_);
    layout->addStretch(1);
    connect(&continuation_, &ContinuationPanel::modelChanged, this, &MapPanel::fillLists);
    connect(run_, &QPushButton::clicked, this, [this] {
        try {
            last_run_ = controller_.submit(computation());
            error_->clear();
            emit submitted(last_run_);
        } catch (const std::exception& e) {
            error_->setText(QString::fromUtf8(e.what()));
        }
    });
    // Partial maps are drawn at most every 200 ms (a 301 x 301 map takes a while to shade);
    // the finished one at once.
    redraw_->setSingleShot(true);
    redraw_->setInterval(200);
    connect(redraw_, &QTimer::timeout, this, [this] { showResult(last_run_); });
    connect(&controller_, &StudyController::resultChanged, this, [this](int id) {
        if (id != last_run_) return;
        if (controller_.study().result(id).status != study::ResultStatus::Running) {
            redraw_->stop();
            showResult(id);
        } else if (!redraw_->isActive()) {
            redraw_->start();
        }
    });
    fillLists();
}

void MapPanel::fillLists() {
    fillSecondParameterAndLiftedState(controller_.study(), continuation_.model(), *second_, *lifted_);
}

// The CLI's map: --free P1=LO:HI from the Continuation panel, --over P2=LO:HI, --grid WxH,
// --starts N (deflation from 4 starts, as countGrid sets it), --steps rows, --lift.
study::Computation MapPanel::computation() const {
    const study::Computation branch = continuation_.computation();
    const auto& sys = *branch.system;
    const auto& problem = branch.continuation.problem;
    const SecondParameter second = checkSecondParameter(sys, problem.free_parameter, second_->currentText(),
                                                        min_->text(), max_->text());
    const auto k2 = second.index;
    const auto& var = sys.parameters()[static_cast<std::size_t>(k2)];
    const double lo = second.min, hi = second.max;
    const auto [w, h] = parseSize(grid_->text().trimmed().toStdString(), "count grid");
    if (w < 2 || h < 2 || w > 2001 || h > 2001) throw InputError("count grid: each side must be in [2, 2001]");
    const auto starts = static_cast<int>(parseWhole(starts_->text().trimmed().toStdString(), "Newton starts", 0, 100000));
    const auto rows = static_cast<int>(parseWhole(rows_->text().trimmed().toStdString(), "curve rows", 1, 1001));

    study::Computation c;
    c.kind = study::ComputationKind::Map;
    c.model = branch.model;
    c.system = branch.system;
    c.name = "map over (" + sys.parameters()[static_cast<std::size_t>(problem.free_parameter)].name + ", " + var.name + ")";
    auto& g = c.map.counts;
    g.parameter1 = problem.free_parameter;
    g.parameter2 = k2;
    g.parameter1_min = problem.parameter_min;
    g.parameter1_max = problem.parameter_max;
    g.parameter2_min = lo;
    g.parameter2_max = hi;
    g.steps1 = w;
    g.steps2 = h;
    g.parameters = problem.parameters;
    g.discovery.random_starts = starts;
    g.discovery.deflation_start_limit = 4;
    c.map.curves = curves_->isChecked();
    auto& o = c.map.surface;
    o.parameter1 = problem.free_parameter;
    o.parameter2 = k2;
    o.parameter1_min = problem.parameter_min;
    o.parameter1_max = problem.parameter_max;
    for (int r = 0; r < rows; ++r) o.parameter2_values.push_back(rows == 1 ? lo : lo + (hi - lo) * r / (rows - 1));
    o.lifted_state = sys.requireStateIndex(lifted_->currentText().toStdString());
    o.parameters = problem.parameters;
    o.parameters[k2] = o.parameter2_values.front();
    o.parameter1_start = problem.parameters[problem.free_parameter];
    o.seeds = {problem.start_state};
    o.continuation = branch.options;
    c.validate();
    return c;
}

// Partial maps too: the rows counted so far are shaded, the rest show as count 0 until
// their row comes.
void MapPanel::showResult(int id) {
    const auto* c = controller_.study().find(id);
    const auto& r = controller_.study().result(id);
    progress_->setText(tr("%1: %2 % (%3)").arg(id).arg(static_cast<int>(100 * r.progress))
                           .arg(QString::fromStdString(std::string(study::toString(r.status)))));
    if (!c || !r.map) return;
    try {
        const nlohmann::json doc{{"catastrophe_map", core::analysis::catastropheMapJson(*c->system, *r.map)}};
        figures::plotCatastropheMap(*plot_, doc, c->name);
    } catch (const std::exception& e) {
        error_->setText(QString::fromUtf8(e.what()));
    }
}

}  // namespace spinscape::app
