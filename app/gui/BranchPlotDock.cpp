#include "gui/BranchPlotDock.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <map>
#include <qcustomplot.h>
#include <set>

#include "gui/CycleSeries.h"
#include "gui/SpecialMarkers.h"
#include "gui/StabilityStyle.h"
#include "gui/StudyController.h"

namespace spinscape::app {

namespace cont = core::continuation;
namespace study = core::study;

namespace {

QString styleName(Style s) {
    switch (s) {
        case Style::Stable: return QObject::tr("stable (S)");
        case Style::RealUnstable: return QObject::tr("real-unstable (U)");
        case Style::OscillatoryUnstable: return QObject::tr("oscillatory-unstable (L)");
    }
    return {};
}

}  // namespace

BranchPlotDock::BranchPlotDock(StudyController& controller, Selection& selection, QWidget* parent)
    : QWidget(parent),
      controller_(controller),
      selection_(selection),
      panel_(new widgets::PlotPanel(this)),
      x_box_(new QComboBox(this)),
      y_box_(new QComboBox(this)),
      partial_redraw_(new QTimer(this)) {
    setFocusPolicy(Qt::StrongFocus);  // a click on the plot focuses the dock: arrow keys step
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* bar = new QHBoxLayout;
    auto* reset = new QPushButton(tr("Reset view"), this);
    x_box_->setObjectName(QStringLiteral("xAxis"));
    y_box_->setObjectName(QStringLiteral("yAxis"));
    bar->addWidget(new QLabel(tr("x:"), this));
    bar->addWidget(x_box_, 1);
    bar->addWidget(new QLabel(tr("y:"), this));
    bar->addWidget(y_box_, 1);
    bar->addWidget(reset);
    layout->addLayout(bar);
    layout->addWidget(panel_, 1);
    panel_->placeLegendOutside();  // never covers a branch
    connect(reset, &QPushButton::clicked, this, [this] {
        user_moved_ = false;
        panel_->resetView();
        panel_->replot();
    });
    // New points rescale the plot until the user zooms or pans; then the view stays put.
    connect(panel_->plot(), &QCustomPlot::mouseWheel, this, [this] { user_moved_ = true; });
    connect(panel_->plot(), &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) {
        if (e->buttons() != Qt::NoButton) user_moved_ = true;
    });
    for (auto* box : {x_box_, y_box_})
        connect(box, &QComboBox::activated, this, [this] {
            axes_chosen_ = true;
            redraw(true);
        });
    connect(panel_, &widgets::PlotPanel::pointPicked, this, &BranchPlotDock::onPicked);
    connect(panel_->plot(), &QCustomPlot::mousePress, this, [this](QMouseEvent* e) {
        if (e->button() == Qt::RightButton) right_press_ = e->position();
    });
    connect(panel_->plot(), &QCustomPlot::mouseRelease, this, [this](QMouseEvent* e) {
        const QPointF p = e->position();
        if (e->button() == Qt::RightButton && std::hypot(p.x() - right_press_.x(), p.y() - right_press_.y()) <= 4.0)
            onRightClick(p);
    });
    connect(&selection_, &Selection::changed, this, &BranchPlotDock::updateHighlight);
    connect(&controller_, &StudyController::computationRemoved, this, [this] { redraw(false); });
    connect(&controller_, &StudyController::resultChanged, this, [this](int id) {
        const auto* c = controller_.study().find(id);
        if (!c || !system_ || !(c->model == model_)) return;
        // Until the user picks axes, x is the free parameter of the latest branch.
        if (c->kind == study::ComputationKind::Continuation && !axes_chosen_)
            x_box_->setCurrentIndex(static_cast<int>(c->continuation.problem.free_parameter));
        if (c->kind != study::ComputationKind::Continuation && c->kind != study::ComputationKind::Curve &&
            c->kind != study::ComputationKind::Cycles)
            return;
        // A growing branch is redrawn at most every 100 ms (each redraw rebuilds every series
        // of the model); a finished one at once.
        if (controller_.study().result(id).status == study::ResultStatus::Running) {
            if (!partial_redraw_->isActive()) partial_redraw_->start();
            return;
        }
        partial_redraw_->stop();
        redraw(false);
    });
    partial_redraw_->setSingleShot(true);
    partial_redraw_->setInterval(100);
    connect(partial_redraw_, &QTimer::timeout, this, [this] { redraw(false); });
}

// The legend sits in its own column right of the axis rect (not inside it), so at the
// starting layout, where the dock is short, it never covers the branches.
QSize BranchPlotDock::sizeHint() const { return {900, 330}; }

void BranchPlotDock::showModel(const study::ModelRef& model) {
    if (system_ && model == model_) return;
    model_ = model;
    system_ = controller_.study().model(model);
    fillAxisLists();
    user_moved_ = false;
    axes_chosen_ = false;
    redraw(true);
}

void BranchPlotDock::fillAxisLists() {
    for (auto* box : {x_box_, y_box_}) {
        box->clear();
        auto add = [box](const std::vector<core::Variable>& vars, char kind) {
            for (std::size_t i = 0; i < vars.size(); ++i)
                box->addItem(QString::fromStdString(vars[i].name + " [" + vars[i].display_unit + "]"),
                             QString(QChar(kind)) + QString::number(i));
        };
        add(system_->parameters(), 'p');
        add(system_->states(), 'x');
        add(system_->outputs(), 'y');
    }
    y_box_->setCurrentIndex(static_cast<int>(system_->parameters().size()));
}

bool BranchPlotDock::setAxes(const std::string& x_name, const std::string& y_name) {
    auto choose = [](QComboBox* box, const std::string& name) {
        for (int i = 0; i < box->count(); ++i)
            if (box->itemText(i).startsWith(QString::fromStdString(name + " ["))) {
                box->setCurrentIndex(i);
                return true;
            }
        return false;
    };
    const bool ok = choose(x_box_, x_name) && choose(y_box_, y_name);
    axes_chosen_ = true;
    redraw(true);
    return ok;
}

BranchPlotDock::Axis BranchPlotDock::axis(const QComboBox* box) const {
    const QString data = box->currentData().toString();
    if (data.isEmpty()) return {};
    return {data[0].toLatin1(), data.mid(1).toInt()};
}

double BranchPlotDock::valueOf(const Axis& a, const core::Vector& x, const core::Vector& p) const {
    switch (a.kind) {
        case 'x': return system_->states()[static_cast<std::size_t>(a.index)].toDisplay(x[a.index]);
        case 'y': {
            outputs_.resize(static_cast<Eigen::Index>(system_->outputs().size()));
            system_->evaluateOutputs(x, p, outputs_);
            return system_->outputs()[static_cast<std::size_t>(a.index)].toDisplay(outputs_[a.index]);
        }
        default: return system_->parameters()[static_cast<std::size_t>(a.index)].toDisplay(p[a.index]);
    }
}

// One series per stretch of equal stability style (sharing the boundary point, so the line
// stays continuous), then one marker per special point.
void BranchPlotDock::addRun(int computation, int branch, bool curve, std::vector<widgets::PlotSeries>& out) {
    const study::Result& r = controller_.study().result(computation);
    const Axis ax = axis(x_box_), ay = axis(y_box_);
    const int line_tag = static_cast<int>(targets_.size());
    targets_.push_back({computation, branch, curve, false});
    const int special_tag = static_cast<int>(targets_.size());
    targets_.push_back({computation, branch, curve, true});
    const auto b = static_cast<std::size_t>(branch);
    const std::vector<cont::SpecialPoint>& specials = curve ? r.curves[b].special_points : r.branches[b].special_points;
    const std::size_t n = curve ? r.curves[b].points.size() : r.branches[b].points.size();
    widgets::PlotSeries s;
    std::optional<Style> current;
    auto flush = [&] {
        if (s.x.size() >= 1) out.push_back(s);
        s.x.clear();
        s.y.clear();
        s.pick_ids.clear();
    };
    // One parameter vector for every point (parametersAt would allocate one per point).
    core::Vector p = curve ? r.curves[b].parameters : r.branches[b].parameters;
    s.x.reserve(n), s.y.reserve(n), s.pick_ids.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const core::Vector& x = curve ? r.curves[b].points[i].state : r.branches[b].points[i].state;
        if (curve) {
            p[r.curves[b].free_parameters[0]] = r.curves[b].points[i].parameters[0];
            p[r.curves[b].free_parameters[1]] = r.curves[b].points[i].parameters[1];
        } else {
            p[r.branches[b].free_parameter] = r.branches[b].points[i].parameter;
        }
        const std::string& label = curve ? r.curves[b].points[i].stability.label : r.branches[b].points[i].stability.label;
        const Style style = curve ? Style::Stable : styleOf(label);
        const double vx = valueOf(ax, x, p), vy = valueOf(ay, x, p);
        if (current && *current != style) {
            const double lx = s.x.back(), ly = s.y.back();
            const int lid = s.pick_ids.back();
            flush();
            s.x.push_back(lx), s.y.push_back(ly), s.pick_ids.push_back(lid);
        }
        current = style;
        s.name = curve ? (r.curves[b].type == cont::CurveType::Fold ? tr("fold curve") : tr("Hopf curve")) : styleName(style);
        s.color = curve ? (r.curves[b].type == cont::CurveType::Fold ? QColor(0, 0, 0) : QColor(30, 60, 200)) : colorOf(style);
        s.pen_style = curve ? Qt::SolidLine : penOf(style);
        s.in_legend = false;
        s.pick_tag = line_tag;
        s.x.push_back(vx), s.y.push_back(vy), s.pick_ids.push_back(static_cast<int>(i));
    }
    flush();
    for (std::size_t k = 0; k < specials.size(); ++k) {
        const auto& sp = specials[k];
        if (sp.type == cont::SpecialPointType::EP) continue;
        out.push_back(specialMarkerSeries(QString::fromLatin1(cont::label(sp.type).data()), markerOf(sp.type),
                                          valueOf(ax, sp.state, sp.parameters), valueOf(ay, sp.state, sp.parameters),
                                          special_tag, static_cast<int>(k)));
    }
}

// Limit-cycle families: max and min of the y state per orbit (gui/CycleSeries).
void BranchPlotDock::addCycleFamilies(int computation, std::vector<widgets::PlotSeries>& out,
                                      std::set<core::cycles::CycleEventType>& types) {
    const study::Result& r = controller_.study().result(computation);
    const Axis ax = axis(x_box_), ay = axis(y_box_);
    for (std::size_t f = 0; f < r.cycle_families.size(); ++f) {
        const int line_tag = static_cast<int>(targets_.size());
        const int special_tag = line_tag + 1;
        if (!addCycleFamilySeries(*system_, r.cycle_families[f], {ax.kind, ax.index, ay.kind, ay.index},
                                  line_tag, special_tag, out))
            continue;
        targets_.push_back({computation, static_cast<int>(f), false, false, true});
        targets_.push_back({computation, static_cast<int>(f), false, true, true});
        for (const auto& sp : r.cycle_families[f].special_points) types.insert(sp.type);
    }
}

void BranchPlotDock::redraw(bool reset) {
    if (!system_) return;
    const widgets::PlotUpdate once(*panel_);  // one replot for the whole redraw
    targets_.clear();
    std::vector<widgets::PlotSeries> series;
    std::set<int> styles;
    std::set<cont::SpecialPointType> types;
    bool fold_curve = false, hopf_curve = false;
    std::set<core::cycles::CycleEventType> cycle_types;
    for (int id : controller_.study().idsFor(model_)) {
        const study::Result& r = controller_.study().result(id);
        addCycleFamilies(id, series, cycle_types);
        for (std::size_t b = 0; b < r.branches.size(); ++b) {
            addRun(id, static_cast<int>(b), false, series);
            for (const auto& pt : r.branches[b].points) styles.insert(static_cast<int>(styleOf(pt.stability.label)));
            for (const auto& sp : r.branches[b].special_points) types.insert(sp.type);
        }
        for (std::size_t c = 0; c < r.curves.size(); ++c) {
            addRun(id, static_cast<int>(c), true, series);
            (r.curves[c].type == cont::CurveType::Fold ? fold_curve : hopf_curve) = true;
            for (const auto& sp : r.curves[c].special_points) types.insert(sp.type);
        }
    }
    const bool keep = !reset && user_moved_ && !series.empty();
    const QCPRange xr = panel_->plot()->xAxis->range(), yr = panel_->plot()->yAxis->range();
    panel_->clear();
    panel_->setTitle(QString::fromStdString(model_.label()) + tr(": equilibria"));
    panel_->setAxisLabels(x_box_->currentText(), y_box_->currentText());
    // Legend first: it explains line styles and markers, not individual runs.
    for (int s : styles) panel_->addLegendEntry(styleName(Style(s)), colorOf(Style(s)), penOf(Style(s)));
    if (fold_curve) panel_->addLegendEntry(tr("fold curve"), QColor(0, 0, 0), Qt::SolidLine);
    if (hopf_curve) panel_->addLegendEntry(tr("Hopf curve"), QColor(30, 60, 200), Qt::SolidLine);
    for (auto t : types) {
        if (t == cont::SpecialPointType::EP) continue;
        const MarkerStyle m = markerOf(t);
        panel_->addLegendEntry(QString::fromLatin1(cont::label(t).data()), m.color, Qt::SolidLine, m.marker);
    }
    for (auto t : cycle_types) {
        if (t == core::cycles::CycleEventType::EP || t == core::cycles::CycleEventType::HB) continue;
        const MarkerStyle m = markerOf(t);
        panel_->addLegendEntry(QString::fromLatin1(core::cycles::label(t).data()), m.color, Qt::SolidLine, m.marker);
    }
    panel_->addSeries(series, keep);
    if (keep) {
        panel_->plot()->xAxis->setRange(xr);
        panel_->plot()->yAxis->setRange(yr);
    }
    panel_->plot()->legend->setVisible(!series.empty());
    updateHighlight();
}

std::optional<QPointF> BranchPlotDock::plotPosition(const PointRef& ref) const {
    if (!system_) return std::nullopt;
    const auto v = resolvePoint(controller_.study(), ref);
    if (!v || v->system != system_.get()) return std::nullopt;
    return QPointF(valueOf(axis(x_box_), v->state, v->parameters), valueOf(axis(y_box_), v->state, v->parameters));
}

void BranchPlotDock::updateHighlight() { panel_->setHighlight(plotPosition(selection_.current())); }

// The nearest point within the pick radius is selected as by a left-click; then the menu of
// that point (none for a cycle family's orbit, or far from every point).
void BranchPlotDock::onRightClick(const QPointF& pixel) {
    const auto pick = panel_->pickAt(pixel);
    if (!pick || pick->tag < 0 || pick->tag >= static_cast<int>(targets_.size()) ||
        targets_[static_cast<std::size_t>(pick->tag)].cycle)
        return;
    onPicked(pick->tag, pick->id);
    emit pointMenuRequested(panel_->plot()->mapToGlobal(pixel.toPoint()));
}

void BranchPlotDock::onPicked(int tag, int id) {
    if (tag < 0 || tag >= static_cast<int>(targets_.size())) return;
    const Target& t = targets_[static_cast<std::size_t>(tag)];
    if (t.cycle) {
        const study::Result& r = controller_.study().result(t.computation);
        const auto& family = r.cycle_families[static_cast<std::size_t>(t.branch)];
        const std::size_t orbit =
            t.special ? std::min(family.special_points[static_cast<std::size_t>(id)].index, family.orbits.size() - 1)
                      : static_cast<std::size_t>(id);
        emit orbitPicked(t.computation, t.branch, static_cast<int>(orbit));
        return;
    }
    PointRef ref{t.computation, t.branch, t.curve, id, -1};
    if (t.special) {
        const study::Result& r = controller_.study().result(t.computation);
        const auto& sp = t.curve ? r.curves[static_cast<std::size_t>(t.branch)].special_points[static_cast<std::size_t>(id)]
                                 : r.branches[static_cast<std::size_t>(t.branch)].special_points[static_cast<std::size_t>(id)];
        ref.special = id;
        ref.point = static_cast<int>(sp.bracket_indices[0]);
    }
    selection_.set(ref);
}

}  // namespace spinscape::app
