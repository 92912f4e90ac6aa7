#include "gui/SurfacePanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>

#include "gui/ContinuationPanel.h"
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
      error_(new QLabel(this)), run_(new QPushButton(tr("Run surface"), this)) {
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
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(note);
    layout->addLayout(form);
    layout->addWidget(discover_);
    layout->addWidget(error_);
    layout->addWidget(run_);
    layout->addStretch(1);
    connect(&continuation_, &ContinuationPanel::modelChanged, this, &SurfacePanel::fillLists);
    connect(run_, &QPushButton::clicked, this, [this] {
        try {
            last_run_ = controller_.submit(computation());
            error_->clear();
            emit submitted(last_run_);
        } catch (const std::exception& e) {
            error_->setText(QString::fromUtf8(e.what()));
        }
    });
    fillLists();
}

void SurfacePanel::fillLists() {
    std::shared_ptr<const core::DynamicalSystem> system;
    try {
        system = controller_.study().model(continuation_.model());
    } catch (const std::exception&) {
        return;
    }
    second_->clear();
    lifted_->clear();
    for (const auto& p : system->parameters()) second_->addItem(QString::fromStdString(p.name));
    for (const auto& x : system->states()) lifted_->addItem(QString::fromStdString(x.name));
    second_->setCurrentIndex(std::max(0, second_->findText(QStringLiteral("delta_e"))));
    lifted_->setCurrentIndex(std::max(0, lifted_->findText(QStringLiteral("p"))));
}

study::Computation SurfacePanel::computation() const {
    const study::Computation branch = continuation_.computation();
    const auto& sys = *branch.system;
    const auto& problem = branch.continuation.problem;
    const auto k2 = sys.requireParameterIndex(second_->currentText().toStdString());
    if (k2 == problem.free_parameter) throw InputError("second parameter: must differ from the free parameter");
    bool ok_lo = false, ok_hi = false, ok_rows = false;
    const double lo = min_->text().toDouble(&ok_lo), hi = max_->text().toDouble(&ok_hi);
    const int rows = rows_->text().toInt(&ok_rows);
    if (!ok_lo || !ok_hi || !(lo < hi)) throw InputError("second parameter range: two numbers, from < to");
    if (!ok_rows || rows < 2 || rows > 401) throw InputError("rows: an integer from 2 to 401");
    const auto& var = sys.parameters()[static_cast<std::size_t>(k2)];
    for (double v : {lo, hi})
        if (var.fromDisplay(v) < var.lower || var.fromDisplay(v) > var.upper)
            throw InputError("second parameter range: " + std::to_string(v) + " is outside " + var.name + "'s range");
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
    return c;
}

}  // namespace spinscape::app
