#include "gui/SimulationPanel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>

#include "gui/StudyController.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/continuation/SpecialPoint.h"

namespace spinscape::app {

namespace study = core::study;
using core::InputError;

namespace {

double numberIn(const QLineEdit* edit, const char* field) {
    bool ok = false;
    const double v = edit->text().trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v)) throw InputError(std::string(field) + ": '" + edit->text().toStdString() + "' is not a number");
    return v;
}

QHBoxLayout* withUnit(QWidget* field, QLabel* unit) {
    auto* row = new QHBoxLayout;
    row->addWidget(field, 1);
    row->addWidget(unit);
    return row;
}

}  // namespace

SimulationPanel::SimulationPanel(StudyController& controller, QWidget* parent)
    : QWidget(parent), controller_(controller), from_(new QLabel(tr("Select a point and press \"Simulate from here\"."), this)),
      duration_(new QLineEdit(QStringLiteral("20"), this)), perturb_state_(new QComboBox(this)),
      perturb_amount_(new QLineEdit(QStringLiteral("0"), this)), perturb_unit_(new QLabel(this)),
      input_kind_(new QComboBox(this)), input_parameter_(new QComboBox(this)),
      input_amount_(new QLineEdit(QStringLiteral("0"), this)), input_unit_(new QLabel(this)),
      input_time_(new QLineEdit(QStringLiteral("1"), this)), input_width_(new QLineEdit(QStringLiteral("1"), this)),
      integrator_(new QComboBox(this)), dt_(new QLineEdit(QStringLiteral("0.01"), this)),
      error_(new QLabel(this)), run_(new QPushButton(tr("Run simulation"), this)) {
    from_->setWordWrap(true);
    input_kind_->addItems({tr("step"), tr("ramp (amount per s)"), tr("doublet")});
    integrator_->addItems({QStringLiteral("rk4"), QStringLiteral("dp54")});
    auto* form = new QFormLayout;
    form->addRow(tr("Duration"), withUnit(duration_, new QLabel(tr("s"), this)));
    form->addRow(tr("Perturb state"), perturb_state_);
    form->addRow(tr("by"), withUnit(perturb_amount_, perturb_unit_));
    form->addRow(tr("Control input"), input_kind_);
    form->addRow(tr("on"), input_parameter_);
    form->addRow(tr("amount"), withUnit(input_amount_, input_unit_));
    form->addRow(tr("at t"), withUnit(input_time_, new QLabel(tr("s"), this)));
    form->addRow(tr("doublet half-width"), withUnit(input_width_, new QLabel(tr("s"), this)));
    form->addRow(tr("Integrator"), integrator_);
    form->addRow(tr("step dt (rk4)"), withUnit(dt_, new QLabel(tr("s"), this)));
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("color: #b00000"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(from_);
    layout->addLayout(form);
    layout->addWidget(error_);
    layout->addWidget(run_);
    layout->addStretch(1);
    run_->setEnabled(false);
    connect(perturb_state_, &QComboBox::currentIndexChanged, this, &SimulationPanel::updateUnits);
    connect(input_parameter_, &QComboBox::currentIndexChanged, this, &SimulationPanel::updateUnits);
    connect(run_, &QPushButton::clicked, this, &SimulationPanel::run);
}

void SimulationPanel::startFrom(const PointRef& ref) {
    const auto v = resolvePoint(controller_.study(), ref);
    const auto* c = controller_.study().find(ref.computation);
    if (!v || !c) return;
    from_ref_ = ref;
    model_ = c->model;
    system_ = c->system;
    state_ = v->state;
    parameters_ = v->parameters;
    perturb_state_->clear();
    for (const auto& s : system_->states()) perturb_state_->addItem(QString::fromStdString(s.name));
    input_parameter_->clear();
    for (const auto& p : system_->parameters()) input_parameter_->addItem(QString::fromStdString(p.name));
    // Default input: the free parameter of the branch the point is on.
    if (v->branch) input_parameter_->setCurrentIndex(static_cast<int>(v->branch->free_parameter));
    QString where = tr("From %1 #%2, branch %3, point %4").arg(QString::fromStdString(c->name)).arg(ref.computation)
                        .arg(ref.branch + 1).arg(ref.point);
    if (v->special) where += tr(" (%1)").arg(QString::fromLatin1(core::continuation::label(v->special->type).data()));
    from_->setText(where + tr(", stability %1").arg(QString::fromStdString(v->stability)));
    run_->setEnabled(true);
    updateUnits();
}

void SimulationPanel::updateUnits() {
    if (!system_) return;
    if (perturb_state_->currentIndex() >= 0)
        perturb_unit_->setText(QString::fromStdString(system_->states()[static_cast<std::size_t>(perturb_state_->currentIndex())].display_unit));
    if (input_parameter_->currentIndex() >= 0)
        input_unit_->setText(QString::fromStdString(system_->parameters()[static_cast<std::size_t>(input_parameter_->currentIndex())].display_unit));
}

study::Computation SimulationPanel::computation() const {
    if (!system_ || !from_ref_) throw InputError("simulation: select a point first (Simulate from here)");
    study::Computation c;
    c.kind = study::ComputationKind::Simulation;
    c.model = model_;
    c.system = system_;
    c.provenance = {from_ref_->computation, from_ref_->branch, from_ref_->point, from_ref_->special, ""};
    auto& s = c.simulation;
    s.duration_s = numberIn(duration_, "duration");
    if (!(s.duration_s > 0)) throw InputError("duration: must be > 0 s");
    s.parameters = parameters_;
    s.initial_state = state_;
    const auto& sv = system_->states()[static_cast<std::size_t>(perturb_state_->currentIndex())];
    s.initial_state[perturb_state_->currentIndex()] += sv.fromDisplay(numberIn(perturb_amount_, "perturbation"));
    const double amount = numberIn(input_amount_, "control amount");
    if (amount != 0.0) {
        const auto& pv = system_->parameters()[static_cast<std::size_t>(input_parameter_->currentIndex())];
        core::ControlChannel channel;
        channel.parameter = pv.name;
        core::SignalTerm term;
        term.start = numberIn(input_time_, "input time");
        if (term.start < 0) throw InputError("input time: must be >= 0 s");
        switch (input_kind_->currentIndex()) {
            case 0: term.kind = core::SignalTerm::Kind::Step, term.amplitude = pv.fromDisplay(amount); break;
            case 1: term.kind = core::SignalTerm::Kind::Ramp, term.rate = pv.fromDisplay(amount); break;
            default:
                term.kind = core::SignalTerm::Kind::Doublet;
                term.amplitude = pv.fromDisplay(amount);
                term.width = numberIn(input_width_, "doublet half-width");
                if (!(term.width > 0)) throw InputError("doublet half-width: must be > 0 s");
        }
        channel.command.terms.push_back(term);
        s.schedule.channels.push_back(channel);
    }
    s.integrator.kind = core::parseIntegratorKind(integrator_->currentText().toStdString(), "integrator");
    s.integrator.dt = numberIn(dt_, "step dt");
    if (!(s.integrator.dt > 0)) throw InputError("step dt: must be > 0 s");
    c.name = "simulation " + std::to_string(s.duration_s).substr(0, 5) + " s";
    return c;
}

void SimulationPanel::run() {
    try {
        const int id = controller_.submit(computation());
        error_->clear();
        emit submitted(id);
    } catch (const std::exception& e) {
        error_->setText(QString::fromUtf8(e.what()));
    }
}

}  // namespace spinscape::app
