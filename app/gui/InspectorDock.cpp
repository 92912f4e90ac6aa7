#include "gui/InspectorDock.h"

#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <nlohmann/json.hpp>
#include <tuple>

#include "gui/CurveActions.h"
#include "gui/StudyController.h"

namespace spinscape::app {

namespace cont = core::continuation;

namespace {

QTableWidgetItem* numberItem(double v, int precision = 6) {
    auto* item = new QTableWidgetItem(std::isfinite(v) ? QString::number(v, 'g', precision) : QStringLiteral("-"));
    item->setData(Qt::UserRole, v);  // the full double, for copying and for tests
    item->setFlags(item->flags() & ~Qt::ItemIsEditable);
    return item;
}

QTableWidgetItem* textItem(const QString& text) {
    auto* item = new QTableWidgetItem(text);
    item->setFlags(item->flags() & ~Qt::ItemIsEditable);
    return item;
}

QTableWidget* makeTable(const QStringList& headers, QWidget* parent) {
    auto* t = new QTableWidget(0, static_cast<int>(headers.size()), parent);
    t->setHorizontalHeaderLabels(headers);
    t->verticalHeader()->setVisible(false);
    t->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    t->horizontalHeader()->setStretchLastSection(true);
    return t;
}

}  // namespace

InspectorDock::Mode InspectorDock::modeOf(std::complex<double> lambda) {
    const double sigma = lambda.real(), omega = std::abs(lambda.imag()), mag = std::abs(lambda);
    Mode m{};
    m.frequency = omega;
    m.damping_ratio = mag > 0 ? -sigma / mag : std::nan("");
    // Amplitude e^(sigma t) doubles (sigma > 0) or halves (sigma < 0) after ln 2 / |sigma|.
    m.time_to_double_or_half = sigma != 0 ? std::log(2.0) / sigma : std::nan("");
    return m;
}

InspectorDock::InspectorDock(StudyController& controller, Selection& selection, QWidget* parent)
    : QWidget(parent),
      controller_(controller),
      selection_(selection),
      header_(new QLabel(tr("No point selected: click a branch."), this)),
      special_(new QLabel(this)),
      values_(makeTable({tr("name"), tr("value"), tr("unit")}, this)),
      eigen_(makeTable({tr("Re [1/s]"), tr("Im [rad/s]"), tr("omega [rad/s]"), tr("zeta"),
                        tr("t2 / t1/2 [s]")}, this)),
      second_(new QComboBox(this)),
      second_min_(new QLineEdit(this)),
      second_max_(new QLineEdit(this)),
      continue_button_(new QPushButton(tr("Continue from here..."), this)),
      curve_button_(new QPushButton(tr("Follow in 2 parameters"), this)),
      switch_button_(new QPushButton(tr("Switch branch (BP)"), this)),
      simulate_button_(new QPushButton(tr("Simulate from here..."), this)),
      cycle_button_(new QPushButton(tr("Continue limit cycle"), this)),
      branch_first_(new QPushButton(tr("Branch in parameter 1"), this)),
      branch_second_(new QPushButton(tr("Branch in parameter 2"), this)),
      switch_curve_(new QPushButton(tr("Switch curve (BT/ZH)"), this)),
      copy_json_(new QPushButton(tr("Copy JSON"), this)),
      copy_csv_(new QPushButton(tr("Copy CSV"), this)) {
    header_->setWordWrap(true);
    special_->setWordWrap(true);
    eigen_->setToolTip(tr("t2 > 0: time for an unstable mode to double; < 0: time to halve (magnitude)"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(header_);
    layout->addWidget(special_);
    layout->addWidget(values_, 2);
    layout->addWidget(new QLabel(tr("Eigenvalues"), this));
    layout->addWidget(eigen_, 1);
    auto* curve_row = new QGridLayout;
    curve_row->addWidget(new QLabel(tr("2nd parameter"), this), 0, 0);
    curve_row->addWidget(second_, 0, 1);
    curve_row->addWidget(second_min_, 0, 2);
    curve_row->addWidget(second_max_, 0, 3);
    second_min_->setPlaceholderText(tr("min"));
    second_max_->setPlaceholderText(tr("max"));
    curve_row->addWidget(curve_button_, 1, 0, 1, 2);
    curve_row->addWidget(switch_button_, 1, 2, 1, 2);
    curve_row->addWidget(continue_button_, 2, 0, 1, 2);
    curve_row->addWidget(simulate_button_, 2, 2, 1, 2);
    curve_row->addWidget(copy_json_, 3, 0, 1, 2);
    curve_row->addWidget(copy_csv_, 3, 2, 1, 2);
    curve_row->addWidget(cycle_button_, 4, 0, 1, 4);
    curve_row->addWidget(branch_first_, 5, 0, 1, 2);
    curve_row->addWidget(branch_second_, 5, 2, 1, 2);
    curve_row->addWidget(switch_curve_, 6, 0, 1, 4);
    for (int k = 0; k < 2; ++k)
        connect(k == 0 ? branch_first_ : branch_second_, &QPushButton::clicked, this, [this, k] {
            const auto v = resolvePoint(controller_.study(), selection_.current());
            if (v && v->curve) emit continueIn(selection_.current(), static_cast<int>(v->curve->free_parameters[static_cast<std::size_t>(k)]));
        });
    connect(switch_curve_, &QPushButton::clicked, this, [this] { emit switchCurve(selection_.current()); });
    cycle_button_->setObjectName(QStringLiteral("continueCycle"));
    connect(cycle_button_, &QPushButton::clicked, this, [this] { emit continueCycle(selection_.current()); });
    layout->addLayout(curve_row);
    for (auto* edit : {second_min_, second_max_})
        connect(edit, &QLineEdit::textEdited, this, [this] { range_typed_ = true; });
    connect(second_, &QComboBox::activated, this, [this] {
        range_typed_ = false;  // another parameter: its own range
        fillSecondRange();
    });
    connect(&selection_, &Selection::changed, this, &InspectorDock::refresh);
    connect(&controller_, &StudyController::resultChanged, this, [this](int id) {
        if (id == selection_.current().computation) refresh();
    });
    connect(continue_button_, &QPushButton::clicked, this, [this] { emit continueFrom(selection_.current()); });
    connect(simulate_button_, &QPushButton::clicked, this, [this] { emit simulateFrom(selection_.current()); });
    connect(switch_button_, &QPushButton::clicked, this, [this] { emit switchBranch(selection_.current()); });
    connect(curve_button_, &QPushButton::clicked, this, [this] {
        bool ok_min = false, ok_max = false;
        const double lo = second_min_->text().toDouble(&ok_min), hi = second_max_->text().toDouble(&ok_max);
        if (!ok_min || !ok_max || !(lo < hi)) {
            emit message(tr("Follow in 2 parameters: give the second parameter's range as two numbers, min < max"));
            return;
        }
        emit followCurve(selection_.current(), second_->currentData().toInt(), lo, hi);
    });
    connect(copy_json_, &QPushButton::clicked, this, [this] { QApplication::clipboard()->setText(pointJson()); });
    connect(copy_csv_, &QPushButton::clicked, this, [this] { QApplication::clipboard()->setText(pointCsv()); });
    refresh();
}

std::vector<QPushButton*> InspectorDock::actionButtons() const {
    return {continue_button_, curve_button_, switch_button_, cycle_button_, branch_first_, branch_second_,
            switch_curve_, simulate_button_, copy_json_, copy_csv_};
}

void InspectorDock::refresh() {
    const auto v = resolvePoint(controller_.study(), selection_.current());
    values_->setRowCount(0);
    eigen_->setRowCount(0);
    special_->clear();
    for (auto* b : {continue_button_, curve_button_, switch_button_, simulate_button_, copy_json_, copy_csv_})
        b->setEnabled(v.has_value());
    cycle_button_->setEnabled(false);
    for (auto* b : {branch_first_, branch_second_, switch_curve_}) b->setVisible(v && v->curve);
    if (!v) {
        header_->setText(tr("No point selected: click a branch."));
        return;
    }
    const auto& ref = selection_.current();
    const auto* c = controller_.study().find(ref.computation);
    header_->setText(tr("%1 #%2, %3 %4, point %5 of %6 - stability %7")
                         .arg(QString::fromStdString(c->name)).arg(ref.computation)
                         .arg(ref.curve ? tr("curve") : tr("branch")).arg(ref.branch + 1)
                         .arg(ref.point).arg(v->point_count)
                         .arg(QString::fromStdString(v->stability.empty() ? "-" : v->stability)));
    const auto& sys = *v->system;
    auto addRows = [this](const std::vector<core::Variable>& vars, const core::Vector& values) {
        for (std::size_t i = 0; i < vars.size(); ++i) {
            const int row = values_->rowCount();
            values_->insertRow(row);
            values_->setItem(row, 0, textItem(QString::fromStdString(vars[i].name)));
            values_->setItem(row, 1, numberItem(vars[i].toDisplay(values[static_cast<Eigen::Index>(i)]), 8));
            values_->setItem(row, 2, textItem(QString::fromStdString(vars[i].display_unit)));
        }
    };
    addRows(sys.parameters(), v->parameters);
    addRows(sys.states(), v->state);
    for (Eigen::Index k = 0; k < v->eigenvalues.size(); ++k) {
        const auto lambda = v->eigenvalues[k];
        const Mode m = modeOf(lambda);
        eigen_->insertRow(static_cast<int>(k));
        eigen_->setItem(static_cast<int>(k), 0, numberItem(lambda.real()));
        eigen_->setItem(static_cast<int>(k), 1, numberItem(lambda.imag()));
        eigen_->setItem(static_cast<int>(k), 2, numberItem(m.frequency));
        eigen_->setItem(static_cast<int>(k), 3, numberItem(m.damping_ratio, 4));
        eigen_->setItem(static_cast<int>(k), 4, numberItem(m.time_to_double_or_half, 4));
    }
    if (v->special) showSpecial(*v);
    else if (v->curve) showCurvePoint(*v);
    if (v->curve) {
        for (int k = 0; k < 2; ++k) {
            const auto& name = sys.parameters()[static_cast<std::size_t>(v->curve->free_parameters[static_cast<std::size_t>(k)])].name;
            (k == 0 ? branch_first_ : branch_second_)->setText(tr("Branch in %1 from here").arg(QString::fromStdString(name)));
        }
        switch_curve_->setEnabled(startsOtherCurve(*v));
        // At a BT or ZH the button names the curve it starts ("Hopf curve from this BT").
        const bool fold_curve = v->curve->type == cont::CurveType::Fold;
        const auto at = v->special ? cont::label(v->special->type) : std::string_view();
        switch_curve_->setText(startsOtherCurve(*v)
                                   ? tr("%1 curve from this %2").arg(fold_curve ? tr("Hopf") : tr("Fold"),
                                                                     QString::fromUtf8(at.data(), static_cast<qsizetype>(at.size())))
                                   : tr("Switch to the %1 curve here (BT/ZH)").arg(fold_curve ? tr("Hopf") : tr("fold")));
    }
    const bool lp_or_hb = v->special && (v->special->type == cont::SpecialPointType::LP ||
                                         v->special->type == cont::SpecialPointType::HB) && v->branch;
    curve_button_->setEnabled(lp_or_hb);
    switch_button_->setEnabled(v->special && v->special->type == cont::SpecialPointType::BP && v->branch);
    cycle_button_->setEnabled(v->special && v->special->type == cont::SpecialPointType::HB && v->branch);
    const int keep = second_->currentIndex();
    second_->clear();
    const Eigen::Index free = v->branch ? v->branch->free_parameter : -1;
    for (std::size_t k = 0; k < sys.parameters().size(); ++k)
        if (static_cast<Eigen::Index>(k) != free)
            second_->addItem(QString::fromStdString(sys.parameters()[k].name + " [" + sys.parameters()[k].display_unit + "]"),
                             static_cast<int>(k));
    if (keep >= 0 && keep < second_->count()) second_->setCurrentIndex(keep);
    fillSecondRange();
}

void InspectorDock::fillSecondRange() {
    const auto v = resolvePoint(controller_.study(), selection_.current());
    if (!v || second_->currentIndex() < 0 || (range_typed_ && !second_min_->text().isEmpty())) return;
    const auto k = static_cast<std::size_t>(second_->currentData().toInt());
    const core::Variable& var = v->system->parameters()[k];
    const double value = var.toDisplay(v->parameters[static_cast<Eigen::Index>(k)]);
    const bool limited = std::isfinite(var.lower) && std::isfinite(var.upper);
    second_min_->setText(QString::number(limited ? var.toDisplay(var.lower) : value - 20, 'g', 10));
    second_max_->setText(QString::number(limited ? var.toDisplay(var.upper) : value + 20, 'g', 10));
}

void InspectorDock::showSpecial(const PointValues& v) {
    const auto& sp = *v.special;
    QString text = tr("<b>%1</b> (special point %2), %3")
                       .arg(QString::fromLatin1(cont::label(sp.type).data()))
                       .arg(selection_.current().special + 1)
                       .arg(sp.converged ? tr("located to tolerance") : tr("<b>not located</b>: ") +
                                                                               QString::fromStdString(sp.note));
    if (std::isfinite(sp.lyapunov))
        text += tr("; l1 = %1 (%2)").arg(sp.lyapunov, 0, 'g', 5).arg(sp.lyapunov < 0 ? tr("supercritical") : tr("subcritical"));
    if (std::isfinite(sp.frequency)) text += tr("; omega = %1 rad/s").arg(sp.frequency, 0, 'g', 5);
    if (std::isfinite(sp.fold_coefficient)) text += tr("; fold coefficient a = %1").arg(sp.fold_coefficient, 0, 'g', 5);
    special_->setText(text);
}

// An ordinary point of a fold or Hopf curve: what the curve carries there.
void InspectorDock::showCurvePoint(const PointValues& v) {
    const auto& pt = v.curve->points[static_cast<std::size_t>(selection_.current().point)];
    QString text;
    if (v.curve->type == cont::CurveType::Fold) {
        text = tr("<b>fold curve</b> point (LP in each of its parameters)");
        if (std::isfinite(pt.fold_coefficient)) text += tr("; fold coefficient a = %1").arg(pt.fold_coefficient, 0, 'g', 5);
    } else {
        text = pt.kappa >= 0 ? tr("<b>Hopf curve</b> point") : tr("<b>Hopf curve</b> point: neutral saddle (kappa < 0), not a Hopf point");
        text += tr("; kappa = omega^2 = %1").arg(pt.kappa, 0, 'g', 5);
        if (std::isfinite(pt.frequency)) text += tr("; omega = %1 rad/s").arg(pt.frequency, 0, 'g', 5);
        if (std::isfinite(pt.lyapunov))
            text += tr("; l1 = %1 (%2)").arg(pt.lyapunov, 0, 'g', 5).arg(pt.lyapunov < 0 ? tr("supercritical") : tr("subcritical"));
    }
    special_->setText(text);
}

QString InspectorDock::pointJson() const {
    const auto v = resolvePoint(controller_.study(), selection_.current());
    if (!v) return {};
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [key, vars, values] : {std::tuple{"parameters", &v->system->parameters(), &v->parameters},
                                            std::tuple{"state", &v->system->states(), &v->state}}) {
        nlohmann::json group = nlohmann::json::object();
        for (std::size_t i = 0; i < vars->size(); ++i)
            group[(*vars)[i].header()] = (*vars)[i].toDisplay((*values)[static_cast<Eigen::Index>(i)]);
        j[key] = group;
    }
    j["stability"] = v->stability;
    if (v->special) {
        j["special"] = std::string(cont::label(v->special->type));
        auto finite = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
        j["located"] = v->special->converged;
        j["lyapunov"] = finite(v->special->lyapunov);
        j["fold_coefficient"] = finite(v->special->fold_coefficient);
        j["frequency[rad/s]"] = finite(v->special->frequency);
    }
    if (v->curve) j["curve"] = std::string(cont::toString(v->curve->type));
    return QString::fromStdString(j.dump(2));
}

QString InspectorDock::pointCsv() const {
    const auto v = resolvePoint(controller_.study(), selection_.current());
    if (!v) return {};
    QStringList header, row;
    for (const auto& [vars, values] : {std::pair{&v->system->parameters(), &v->parameters},
                                       std::pair{&v->system->states(), &v->state}})
        for (std::size_t i = 0; i < vars->size(); ++i) {
            header << QString::fromStdString((*vars)[i].header());
            row << QString::number((*vars)[i].toDisplay((*values)[static_cast<Eigen::Index>(i)]), 'g', 17);
        }
    header << QStringLiteral("stability");
    row << QString::fromStdString(v->stability);
    return header.join(',') + '\n' + row.join(',') + '\n';
}

}  // namespace spinscape::app
