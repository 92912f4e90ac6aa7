#include "gui/SurfacePanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>

#include "gui/CatastropheMapWindow.h"
#include "gui/ContinuationPanel.h"
#include "gui/ModelLists.h"
#include "gui/StudyController.h"
#include "spinscape/core/Error.h"

namespace spinscape::app {

namespace study = core::study;
using core::InputError;

SurfacePanel::SurfacePanel(StudyController& controller, ContinuationPanel& continuation, QWidget* parent)
    : QWidget(parent), controller_(controller), continuation_(continuation), second_(new QComboBox(this)),
      min_(new QLineEdit(QStringLiteral("-7"), this)), max_(new QLineEdit(QStringLiteral("13"), this)),
      rows_(new QLineEdit(QStringLiteral("21"), this)), lifted_(new QComboBox(this)),
      discover_(new QCheckBox(tr("discover disconnected sheets in every row"), this)),
      counts_(new QCheckBox(tr("count equilibria on a grid (catastrophe map)"), this)),
      grid_(new QLineEdit(QStringLiteral("31x21"), this)),
      map_(new QPushButton(tr("Show catastrophe map"), this)), error_(new QLabel(this)),
      run_(new QPushButton(tr("Run surface"), this)) {
    auto* note = new QLabel(tr("Rows of the Continuation panel's branch (model, free parameter, range, fixed "
                               "values, start) over a second parameter."), this);
    note->setWordWrap(true);
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("color: #b00000"));
    discover_->setChecked(true);
    auto* form = new QFormLayout;
    form->addRow(tr("second parameter"), second_);
    form->addRow(tr("from"), min_);
    form->addRow(tr("to"), max_);
    form->addRow(tr("rows"), rows_);
    form->addRow(tr("lifted state"), lifted_);
    form->addRow(tr("count grid"), grid_);
    grid_->setToolTip(tr("nodes along the free and the second parameter, WxH (as map --grid)"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(note);
    layout->addLayout(form);
    layout->addWidget(discover_);
    layout->addWidget(counts_);
    layout->addWidget(error_);
    layout->addWidget(run_);
    layout->addWidget(map_);
    map_->setEnabled(false);
    connect(map_, &QPushButton::clicked, this, [this] { showCatastropheMap(last_run_); });
    // The map button follows the last run: enabled once its count grid is there.
    connect(&controller_, &StudyController::runFinished, this, [this](int id) {
        if (id != last_run_) return;
        const auto* c = controller_.study().find(id);
        map_->setEnabled(c && controller_.study().result(id).counts.has_value());
    });
    layout->addStretch(1);
    connect(&continuation_, &ContinuationPanel::modelChanged, this, &SurfacePanel::fillLists);
    connect(run_, &QPushButton::clicked, this, [this] {
        try {
            const study::Computation c = computation();
            map_->setEnabled(false);
            last_run_ = controller_.submit(c);
            error_->clear();
            emit submitted(last_run_);
        } catch (const std::exception& e) {
            error_->setText(QString::fromUtf8(e.what()));
        }
    });
    fillLists();
}

void SurfacePanel::fillLists() {
    fillSecondParameterAndLiftedState(controller_.study(), continuation_.model(), *second_, *lifted_);
}

study::Computation SurfacePanel::computation() const {
    const study::Computation branch = continuation_.computation();
    const auto& sys = *branch.system;
    const auto& problem = branch.continuation.problem;
    const SecondParameter second = checkSecondParameter(sys, problem.free_parameter, second_->currentText(),
                                                        min_->text(), max_->text());
    const auto k2 = second.index;
    bool ok_rows = false;
    const int rows = rows_->text().toInt(&ok_rows);
    if (!ok_rows || rows < 2 || rows > 401) throw InputError("rows: an integer from 2 to 401");
    const auto& var = sys.parameters()[static_cast<std::size_t>(k2)];
    // The rows spaced in display units, then internal (as before).
    const double lo = second.min_display, hi = second.max_display;
    study::Computation c;
    c.kind = study::ComputationKind::Surface;
    c.model = branch.model;
    c.system = branch.system;
    c.name = "surface over (" + sys.parameters()[static_cast<std::size_t>(problem.free_parameter)].name + ", " + var.name + ")";
    auto& o = c.surface;
    o.parameter1 = problem.free_parameter;
    o.parameter2 = k2;
    o.parameter1_min = problem.parameter_min;
    o.parameter1_max = problem.parameter_max;
    for (int r = 0; r < rows; ++r) o.parameter2_values.push_back(var.fromDisplay(lo + (hi - lo) * r / (rows - 1)));
    o.lifted_state = sys.requireStateIndex(lifted_->currentText().toStdString());
    o.parameters = problem.parameters;
    o.parameters[k2] = o.parameter2_values.front();
    o.parameter1_start = problem.parameters[problem.free_parameter];
    o.seeds = {problem.start_state};
    o.continuation = branch.options;
    o.discover = discover_->isChecked();
    if (counts_->isChecked()) {
        // As MapCommand's count grid: the same ranges, 16 random starts plus the previous
        // node's roots, deflation from 4 starts (so the GUI's counts equal the CLI's).
        const QStringList wh = grid_->text().trimmed().split(QLatin1Char('x'));
        bool ok_w = false, ok_h = false;
        const int gw = wh.size() == 2 ? wh[0].toInt(&ok_w) : 0, gh = wh.size() == 2 ? wh[1].toInt(&ok_h) : 0;
        if (!ok_w || !ok_h || gw < 2 || gh < 2 || gw > 401 || gh > 401)
            throw InputError("count grid: WxH with each side from 2 to 401, e.g. 31x21");
        core::analysis::CountGridOptions g;
        g.parameter1 = o.parameter1;
        g.parameter2 = o.parameter2;
        g.parameter1_min = o.parameter1_min;
        g.parameter1_max = o.parameter1_max;
        g.parameter2_min = o.parameter2_values.front();
        g.parameter2_max = o.parameter2_values.back();
        g.steps1 = gw;
        g.steps2 = gh;
        g.parameters = problem.parameters;
        g.discovery.random_starts = 16;
        g.discovery.deflation_start_limit = 4;
        c.surface_counts = g;
    }
    return c;
}

bool SurfacePanel::showCatastropheMap(int id) {
    const auto* c = id >= 0 ? controller_.study().find(id) : nullptr;
    const core::study::Result* r = c ? &controller_.study().result(id) : nullptr;
    if (!r || !r->surface || !r->counts) {
        error_->setText(tr("catastrophe map: run the surface with \"count equilibria on a grid\" first"));
        return false;
    }
    if (!map_window_) map_window_ = new CatastropheMapWindow(this);
    try {
        map_window_->showMap(catastropheMapDocument(*c->system, *r->surface, *r->counts),
                             QString::fromStdString("catastrophe map of " + c->name));
        error_->clear();
    } catch (const std::exception& e) {
        error_->setText(QString::fromUtf8(e.what()));
        return false;
    }
    return true;
}

}  // namespace spinscape::app
