#include "gui/TrimPanel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QRegularExpression>
#include <QVBoxLayout>

#include "cli/Arguments.h"
#include "cli/ModelOptions.h"
#include "gui/StudyController.h"
#include "gui/ValueTable.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/Variable.h"
#include "spinscape/core/models/ModelRegistry.h"

namespace spinscape::app {

namespace study = core::study;
using core::InputError;

namespace {

QString number(double v) { return QString::number(v, 'g', 10); }

// An empty field is an option not given (NaN for the spec), otherwise the CLI's number check.
std::optional<double> optionalNumber(const QLineEdit* edit, const std::string& option) {
    const std::string text = edit->text().trimmed().toStdString();
    if (text.empty()) return std::nullopt;
    return parseNumber(text, option);
}

QWidget* withUnit(QLineEdit* edit, const QString& unit, QWidget* parent) {
    auto* box = new QWidget(parent);
    auto* row = new QHBoxLayout(box);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(edit, 1);
    row->addWidget(new QLabel(unit, box));
    return box;
}

}  // namespace

TrimPanel::TrimPanel(StudyController& controller, QWidget* parent)
    : QWidget(parent), controller_(controller), model_(new QComboBox(this)), formulation_(new QComboBox(this)),
      condition_(new QComboBox(this)), gamma_(new QLineEdit(QStringLiteral("3"), this)),
      bank_(new QLineEdit(QStringLiteral("30"), this)), load_factor_(new QLineEdit(this)),
      roll_rate_(new QLineEdit(QStringLiteral("60"), this)), free_(new QLineEdit(this)),
      values_(new QTableWidget(0, 4, this)), error_(new QLabel(this)), run_(new QPushButton(tr("Run trim"), this)) {
    for (const auto& m : core::listModels()) model_->addItem(QString::fromStdString(m.name));
    // The CLI's condition names, in its order (spinscape trim --help).
    condition_->addItems({QStringLiteral("equilibrium"), QStringLiteral("level"), QStringLiteral("climb"),
                          QStringLiteral("turn"), QStringLiteral("roll")});
    load_factor_->setPlaceholderText(tr("or give the load factor"));
    free_->setPlaceholderText(tr("e.g. delta_e, delta_a"));
    auto* form = new QFormLayout;
    form->addRow(tr("Model"), model_);
    form->addRow(tr("Formulation"), formulation_);
    form->addRow(tr("Condition"), condition_);
    form->addRow(tr("flight-path angle (climb)"), withUnit(gamma_, QStringLiteral("deg"), this));
    form->addRow(tr("bank angle (turn)"), withUnit(bank_, QStringLiteral("deg"), this));
    form->addRow(tr("load factor (turn)"), withUnit(load_factor_, QStringLiteral("-"), this));
    form->addRow(tr("roll rate about V (roll)"), withUnit(roll_rate_, QStringLiteral("deg/s"), this));
    form->addRow(tr("also solve for (equilibrium)"), free_);
    setUpValueTable(*values_, {tr("value of"), tr("value"), tr("unit"), tr("kind")});
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("color: #b00000"));
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(new QLabel(tr("Guess and parameters (the unknowns of the condition are solved):"), this));
    layout->addWidget(values_, 1);
    layout->addWidget(error_);
    layout->addWidget(run_);
    for (auto [edit, field] : {std::pair{gamma_, "--gamma"}, {bank_, "--bank"}, {load_factor_, "--load-factor"},
                               {roll_rate_, "--roll-rate"}, {free_, "--free"}}) {
        accepted_[edit] = edit->text();
        connect(edit, &QLineEdit::editingFinished, this,
                [this, edit = edit, field = QString::fromLatin1(field)] { onConditionField(edit, field); });
    }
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
    connect(condition_, &QComboBox::currentIndexChanged, this, &TrimPanel::updateConditionFields);
    connect(values_, &QTableWidget::itemChanged, this, &TrimPanel::onValueEdited);
    connect(run_, &QPushButton::clicked, this, [this] {
        try {
            last_run_ = controller_.submit(computation());
            error_->clear();
            emit submitted(last_run_);
        } catch (const std::exception& e) {
            error_->setText(QString::fromUtf8(e.what()));
        }
    });
    const int alflex = model_->findText(QStringLiteral("alflex"));
    model_->setCurrentIndex(-1);
    model_->setCurrentIndex(alflex >= 0 ? alflex : 0);
    updateConditionFields();
}

study::ModelRef TrimPanel::model() const {
    return {model_->currentText().toStdString(), formulation_->currentText().toStdString()};
}

void TrimPanel::loadModel() {
    error_->clear();
    try {
        system_ = controller_.study().model(model());
    } catch (const std::exception& e) {
        system_.reset();
        error_->setText(QString::fromUtf8(e.what()));
        return;
    }
    state_ = system_->defaultState();
    parameters_ = system_->defaultParameters();
    assigned_.clear();
    fillValues();
    updateConditionFields();
}

void TrimPanel::fillValues() {
    filling_ = true;
    values_->setRowCount(0);
    auto add = [this](const core::Variable& v, double value, const QString& kind) { addValueRow(*values_, v, value, kind); };
    const auto& states = system_->states();
    for (std::size_t i = 0; i < states.size(); ++i) add(states[i], state_[static_cast<Eigen::Index>(i)], tr("state (guess)"));
    const auto& params = system_->parameters();
    for (std::size_t i = 0; i < params.size(); ++i) add(params[i], parameters_[static_cast<Eigen::Index>(i)], tr("parameter"));
    filling_ = false;
}

// Only the condition's own values are editable; the others keep what they hold.
void TrimPanel::updateConditionFields() {
    const QString c = condition_->currentText();
    gamma_->setEnabled(c == QLatin1String("climb"));
    bank_->setEnabled(c == QLatin1String("turn"));
    load_factor_->setEnabled(c == QLatin1String("turn"));
    roll_rate_->setEnabled(c == QLatin1String("roll"));
    free_->setEnabled(c == QLatin1String("equilibrium"));
    if (!system_) return;
    try {
        (void)core::makeTrimProblem(*system_, state_, parameters_, spec());
        error_->clear();
    } catch (const std::exception& e) {
        error_->setText(tr("Condition: %1").arg(QString::fromUtf8(e.what())));
    }
}

// A committed table value: checked like `--set NAME=VALUE` (display units, inside the range),
// or refused with the command line's message and the old value restored.
void TrimPanel::onValueEdited(QTableWidgetItem* item) {
    if (filling_ || !system_ || item->column() != 1) return;
    const std::string name = values_->item(item->row(), 0)->text().toStdString();
    core::Vector x = state_, p = parameters_;
    try {
        applyAssignment(*system_, name + "=" + item->text().trimmed().toStdString(), "--set", true, x, p);
        state_ = x;
        parameters_ = p;
        assigned_.insert(name);
        error_->clear();
    } catch (const InputError& e) {
        error_->setText(QString::fromUtf8(e.what()));
        filling_ = true;
        const auto row = static_cast<std::size_t>(item->row());
        const auto& states = system_->states();
        const auto k = static_cast<Eigen::Index>(row < states.size() ? row : row - states.size());
        item->setText(row < states.size() ? number(states[row].toDisplay(state_[k]))
                                          : number(system_->parameters()[static_cast<std::size_t>(k)].toDisplay(parameters_[k])));
        filling_ = false;
    }
}

void TrimPanel::onConditionField(QLineEdit* edit, const QString& field) {
    if (!system_ || edit->text() == accepted_[edit]) return;
    const QString now = edit->text();
    auto check = [this] { (void)core::makeTrimProblem(*system_, state_, parameters_, spec()); };
    try {
        check();
        accepted_[edit] = now;
        error_->clear();
    } catch (const InputError& e) {
        // Refuse the value only where the previous one passed: a condition the model cannot
        // trim at all (level on a 5-state model) is not this field's fault.
        const QString reason = QString::fromUtf8(e.what());
        edit->setText(accepted_[edit]);
        bool old_ok = true;
        try {
            check();
        } catch (const InputError&) {
            old_ok = false;
        }
        if (!old_ok) {
            edit->setText(now);
            accepted_[edit] = now;
        }
        error_->setText(old_ok ? tr("%1: '%2' refused: %3").arg(field, now, reason) : reason);
    }
}

// The CLI's trimSpecFrom: V is held at the table's value when it was given there.
core::TrimSpec TrimPanel::spec() const {
    const std::string name = condition_->currentText().toStdString();
    const auto c = core::parseTrimCondition(name);
    if (!c) throw InputError("condition: '" + name + "' is not level, climb, turn, roll or equilibrium");
    core::TrimSpec s;
    s.condition = *c;
    if (auto v = system_->stateIndex("V"); v && assigned_.count("V")) s.V_mps = state_[*v];
    if (s.condition == core::TrimCondition::Climb) {
        const auto g = optionalNumber(gamma_, "--gamma");
        if (!g) throw InputError("--condition climb needs --gamma DEG");
        s.gamma_rad = *g / core::kDegPerRad;
    }
    if (s.condition == core::TrimCondition::Turn) {
        if (auto b = optionalNumber(bank_, "--bank")) s.bank_rad = *b / core::kDegPerRad;
        if (auto n = optionalNumber(load_factor_, "--load-factor")) s.load_factor = *n;
    }
    if (s.condition == core::TrimCondition::VelocityVectorRoll)
        if (auto p = optionalNumber(roll_rate_, "--roll-rate")) s.roll_rate_radps = *p / core::kDegPerRad;
    if (s.condition == core::TrimCondition::Equilibrium)
        for (const QString& f : free_->text().split(QRegularExpression(QStringLiteral("[,\\s]+")), Qt::SkipEmptyParts)) {
            const std::string n = f.toStdString();
            system_->requireParameterIndex(n);  // "unknown parameter 'x'" with the candidates
            s.free_parameters.push_back(n);
        }
    return s;
}

study::Computation TrimPanel::computation() const {
    if (!system_) throw InputError("trim: no model loaded");
    study::Computation c;
    c.kind = study::ComputationKind::Trim;
    c.model = model();
    c.system = system_;
    c.trim.spec = spec();
    c.trim.state = state_;
    c.trim.parameters = parameters_;
    c.name = "trim " + condition_->currentText().toStdString();
    c.validate();
    return c;
}

}  // namespace spinscape::app
