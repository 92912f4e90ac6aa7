#include "gui/ContinuationPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "cli/ContinuationCli.h"
#include "cli/StartOptions.h"
#include "cli/ModelOptions.h"
#include "gui/StudyController.h"
#include "gui/ValueTable.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/models/ModelRegistry.h"

namespace spinscape::app {

namespace cont = core::continuation;
namespace study = core::study;
using core::InputError;

namespace {

QString number(double v) { return QString::number(v, 'g', 10); }

}  // namespace

ContinuationPanel::ContinuationPanel(StudyController& controller, Selection& selection, QWidget* parent)
    : QWidget(parent), controller_(controller), selection_(selection),
      model_(new QComboBox(this)), formulation_(new QComboBox(this)), free_(new QComboBox(this)),
      min_(new QLineEdit(this)), max_(new QLineEdit(this)), min_unit_(new QLabel(this)),
      max_unit_(new QLabel(this)), fixed_(new QTableWidget(0, 4, this)), start_(new QComboBox(this)),
      both_(new QCheckBox(tr("both directions"), this)),
      discover_(new QCheckBox(tr("discover disconnected branches (+ mirrors)"), this)),
      live_(new QCheckBox(tr("recompute on Enter in the table"), this)),
      advanced_(new QGroupBox(tr("Advanced"), this)), method_(new QComboBox(this)),
      scaling_(new QComboBox(this)), ds_(new QLineEdit(this)), ds_max_(new QLineEdit(this)), max_steps_(new QLineEdit(this)),
      tolerance_(new QLineEdit(this)), error_(new QLabel(this)), run_(new QPushButton(tr("Run continuation"), this)) {
    auto* form = new QFormLayout;
    for (const auto& m : core::listModels()) model_->addItem(QString::fromStdString(m.name));
    form->addRow(tr("Model"), model_);
    form->addRow(tr("Formulation"), formulation_);
    form->addRow(tr("Free parameter"), free_);
    auto range_row = [this](QLineEdit* edit, QLabel* unit) {
        auto* row = new QHBoxLayout;
        row->addWidget(edit, 1);
        row->addWidget(unit);
        return row;
    };
    form->addRow(tr("from"), range_row(min_, min_unit_));
    form->addRow(tr("to"), range_row(max_, max_unit_));
    start_->addItem(tr("model default state (trivial)"));
    start_->addItem(tr("selected point"));
    start_->addItem(tr("trim (equilibrium from the default state)"));
    form->addRow(tr("Start"), start_);
    both_->setChecked(true);
    discover_->setChecked(true);
    live_->setChecked(true);
    setUpValueTable(*fixed_, {tr("fixed parameter"), tr("value"), tr("unit"), tr("range")});
    auto* adv = new QFormLayout(advanced_);
    method_->addItem(QStringLiteral("pseudo-arclength"));
    method_->addItem(QStringLiteral("kubicek"));
    scaling_->addItems({QStringLiteral("internal"), QStringLiteral("display")});
    // The step fields start at the command line's defaults, read from its own
    // continuationOptionsFrom (one place): display scaling ds 0.5, ds_max 2; internal ds
    // 0.01, ds_max 0.05. Same inputs, same branch as `spinscape continue`.
    scaling_->setCurrentIndex(1);
    fillStepDefaults();
    connect(scaling_, &QComboBox::currentIndexChanged, this, &ContinuationPanel::fillStepDefaults);
    adv->addRow(tr("method"), method_);
    adv->addRow(tr("arclength scaling"), scaling_);
    // Labelled with the CLI's option names: a refused value is reported by that name.
    adv->addRow(tr("initial step --ds"), ds_);
    adv->addRow(tr("largest step --ds-max"), ds_max_);
    adv->addRow(tr("--max-steps per direction"), max_steps_);
    adv->addRow(tr("Newton --tolerance"), tolerance_);
    advanced_->setCheckable(true);
    advanced_->setChecked(false);  // collapsed: the defaults suit the shipped models
    connect(advanced_, &QGroupBox::toggled, this, [this](bool on) {
        for (auto* w : advanced_->findChildren<QWidget*>()) w->setVisible(on);
    });
    for (auto* w : advanced_->findChildren<QWidget*>()) w->setVisible(false);
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("color: #b00000"));
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(fixed_, 1);
    layout->addWidget(both_);
    layout->addWidget(discover_);
    layout->addWidget(live_);
    layout->addWidget(advanced_);
    layout->addWidget(error_);
    layout->addWidget(run_);
    connect(model_, &QComboBox::currentIndexChanged, this, [this] {
        if (model_->currentIndex() < 0) return;
        filling_ = true;
        formulation_->clear();
        try {
            for (const auto& f : core::modelFormulations(model_->currentText().toStdString()))
                formulation_->addItem(QString::fromStdString(f));
        } catch (const std::exception& e) {
            error_->setText(QString::fromUtf8(e.what()));
        }
        filling_ = false;
        loadModel();
    });
    connect(formulation_, &QComboBox::currentIndexChanged, this, [this] {
        if (!filling_) loadModel();
    });
    connect(free_, &QComboBox::currentIndexChanged, this, [this] {
        if (!filling_) fillFreeRange();
    });
    connect(fixed_, &QTableWidget::itemChanged, this, &ContinuationPanel::onFixedEdited);
    connect(run_, &QPushButton::clicked, this, &ContinuationPanel::run);
    const int alflex = model_->findText(QStringLiteral("alflex"));
    model_->setCurrentIndex(-1);
    model_->setCurrentIndex(alflex >= 0 ? alflex : 0);
}

void ContinuationPanel::addModel(const QString& name_or_path) {
    int i = model_->findText(name_or_path);
    if (i < 0) {
        model_->addItem(name_or_path);
        i = model_->count() - 1;
    }
    model_->setCurrentIndex(i);
}

study::ModelRef ContinuationPanel::model() const {
    // The registry's default formulation is the first listed: store it explicitly so two
    // runs on "alflex" and "alflex/alflex5" share one model.
    return {model_->currentText().toStdString(), formulation_->currentText().toStdString()};
}

void ContinuationPanel::loadModel() {
    error_->clear();
    try {
        system_ = controller_.study().model(model());
    } catch (const std::exception& e) {
        system_.reset();
        error_->setText(QString::fromUtf8(e.what()));
        return;
    }
    parameters_ = system_->defaultParameters();
    state_ = system_->defaultState();
    start_point_.reset();
    start_->setCurrentIndex(0);
    filling_ = true;
    free_->clear();
    for (const auto& p : system_->parameters()) free_->addItem(QString::fromStdString(p.name));
    filling_ = false;
    fillFreeRange();
    emit modelChanged(model());
}

// The range defaults to the parameter's own limits (or +-20 display units around its
// default where it has none); the table lists every other parameter.
void ContinuationPanel::fillFreeRange() {
    if (!system_ || free_->currentIndex() < 0) return;
    const auto& vars = system_->parameters();
    const auto k = static_cast<std::size_t>(free_->currentIndex());
    const auto& v = vars[k];
    const double d = v.toDisplay(v.default_value);
    min_->setText(number(std::isfinite(v.lower) ? v.toDisplay(v.lower) : d - 20));
    max_->setText(number(std::isfinite(v.upper) ? v.toDisplay(v.upper) : d + 20));
    const QString unit = QString::fromStdString(v.display_unit);
    min_unit_->setText(unit);
    max_unit_->setText(unit);
    filling_ = true;
    fixed_->setRowCount(0);
    for (std::size_t i = 0; i < vars.size(); ++i) {
        if (i == k) continue;
        const QString range = std::isfinite(vars[i].lower) || std::isfinite(vars[i].upper)
                                  ? number(vars[i].toDisplay(vars[i].lower)) + " .. " + number(vars[i].toDisplay(vars[i].upper))
                                  : QString();
        addValueRow(*fixed_, vars[i], parameters_[static_cast<Eigen::Index>(i)], range);
    }
    filling_ = false;
}

// A committed edit: checked like `--set NAME=VALUE`, refused (the old value restored) with
// the command line's message, or accepted and - with "recompute" on - the last run redone.
void ContinuationPanel::onFixedEdited(QTableWidgetItem* item) {
    if (filling_ || !system_ || item->column() != 1) return;
    const std::string name = fixed_->item(item->row(), 0)->text().toStdString();
    const auto k = *system_->parameterIndex(name);
    core::Vector x = state_, p = parameters_;
    try {
        applyAssignment(*system_, name + "=" + item->text().trimmed().toStdString(), name, true, x, p);
        parameters_ = p;
        error_->clear();
    } catch (const InputError& e) {
        error_->setText(QString::fromUtf8(e.what()));
        filling_ = true;
        item->setText(number(system_->parameters()[static_cast<std::size_t>(k)].toDisplay(parameters_[k])));
        filling_ = false;
        return;
    }
    const auto* last = controller_.study().find(last_run_);
    if (live_->isChecked() && last && last->model == model()) {
        try {
            study::Computation c = computation();
            c.id = last_run_;
            c.name = last->name;
            controller_.resubmit(c);
        } catch (const std::exception& e) {
            error_->setText(QString::fromUtf8(e.what()));
        }
    }
}

void ContinuationPanel::startFrom(const PointRef& ref) {
    const auto v = resolvePoint(controller_.study(), ref);
    const auto* c = controller_.study().find(ref.computation);
    if (!v || !c) return;
    addModel(QString::fromStdString(c->model.name));
    const int f = formulation_->findText(QString::fromStdString(c->model.formulation));
    if (f >= 0) formulation_->setCurrentIndex(f);
    parameters_ = v->parameters;
    start_point_ = ref;
    start_state_ = v->state;
    start_->setCurrentIndex(1);
    fillFreeRange();
    emit message(tr("Continuation panel: start at the selected point; choose the free parameter and Run"));
}

namespace {

// The panel's options as `spinscape continue` arguments: --scaling, --method and each step
// field that differs from the CLI's default (a default is not "given", so it yields to a
// given bound there, e.g. ds lowered to a smaller ds_max).
cont::ContinuationOptions cliOptions(const std::vector<std::string>& argv) {
    return continuationOptionsFrom(Arguments(argv, continuationOptionSpecs(), "continuation panel"));
}

}  // namespace

// A field the user changed keeps its value; the others follow the scaling's defaults.
void ContinuationPanel::fillStepDefaults() {
    const cont::ContinuationOptions o = cliOptions({"--scaling", scaling_->currentText().toStdString()});
    const std::array<QString, 4> defaults{number(o.ds), number(o.ds_max), QString::number(o.max_steps),
                                          number(o.newton_tolerance)};
    const std::array<QLineEdit*, 4> edits{ds_, ds_max_, max_steps_, tolerance_};
    for (std::size_t i = 0; i < edits.size(); ++i)
        if (edits[i]->text().trimmed().isEmpty() || edits[i]->text().trimmed() == step_defaults_[i])
            edits[i]->setText(defaults[i]);
    step_defaults_ = defaults;
}

cont::ContinuationOptions ContinuationPanel::advancedOptions() const {
    std::vector<std::string> argv{"--scaling", scaling_->currentText().toStdString(), "--method",
                                  method_->currentText().toStdString()};
    const std::pair<const QLineEdit*, const char*> fields[] = {
        {ds_, "--ds"}, {ds_max_, "--ds-max"}, {max_steps_, "--max-steps"}, {tolerance_, "--tolerance"}};
    for (std::size_t i = 0; i < std::size(fields); ++i) {
        const QString text = fields[i].first->text().trimmed();
        if (text != step_defaults_[i]) argv.insert(argv.end(), {fields[i].second, text.toStdString()});
    }
    return cliOptions(argv);
}

study::Computation ContinuationPanel::computation() const {
    if (!system_) throw InputError("no model loaded");
    const std::string free = free_->currentText().toStdString();
    const auto k = system_->requireParameterIndex(free);
    core::Vector x = state_, p = parameters_;
    // The range is checked like --free NAME=LO:HI: numbers inside the parameter's limits.
    applyAssignment(*system_, free + "=" + min_->text().trimmed().toStdString(), "from", true, x, p);
    const double lo = p[k];
    applyAssignment(*system_, free + "=" + max_->text().trimmed().toStdString(), "to", true, x, p);
    const double hi = p[k];
    if (!(lo < hi)) throw InputError("free parameter range: 'from' must be below 'to'");
    p = parameters_;
    p[k] = std::clamp(p[k], lo, hi);
    study::Computation c;
    c.kind = study::ComputationKind::Continuation;
    c.name = "continuation in " + free;
    c.model = model();
    c.system = system_;
    c.options = advancedOptions();
    core::Vector x0;
    if (start_->currentIndex() == 1 && start_point_) {
        x0 = start_state_;
        c.provenance = {start_point_->computation, start_point_->branch, start_point_->point, start_point_->special, ""};
        if (const auto v = resolvePoint(controller_.study(), *start_point_); v && v->special)
            c.provenance.special_label = std::string(cont::label(v->special->type));
    } else {
        // The command line's --start trivial|trim: the default state (Newton-corrected if
        // needed) or an equilibrium trim from it at these parameters.
        LoadedSystem loaded;
        loaded.system = system_;
        loaded.state = state_;
        loaded.parameters = p;
        loaded.assigned = {};
        std::string note;
        const std::string kind = start_->currentIndex() == 2 ? "trim" : "trivial";
        const Arguments no_options({}, trimConditionSpecs(), "continuation panel");
        x0 = equilibriumStart(loaded, startPoint(loaded, no_options, kind).state, p, kind, note);
    }
    c.continuation.problem = cont::makeProblem(system_, free, p, x0, lo, hi);
    c.continuation.both_directions = both_->isChecked();
    c.continuation.discover = discover_->isChecked();
    return c;
}

void ContinuationPanel::run() {
    try {
        last_run_ = controller_.submit(computation());
        error_->clear();
        emit submitted(last_run_);
    } catch (const std::exception& e) {
        error_->setText(QString::fromUtf8(e.what()));
    }
}

}  // namespace spinscape::app
