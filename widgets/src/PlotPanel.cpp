#include "spinscape/widgets/PlotPanel.h"

#include <QMouseEvent>
#include <QVBoxLayout>
#include <cmath>
#include <limits>
#include <qcustomplot.h>

namespace spinscape::widgets {

namespace {

QCPScatterStyle::ScatterShape shapeOf(Marker m) {
    switch (m) {
        case Marker::None: return QCPScatterStyle::ssNone;
        case Marker::Circle: return QCPScatterStyle::ssCircle;
        case Marker::Square: return QCPScatterStyle::ssSquare;
        case Marker::Triangle: return QCPScatterStyle::ssTriangle;
        case Marker::TriangleInverted: return QCPScatterStyle::ssTriangleInverted;
        case Marker::Diamond: return QCPScatterStyle::ssDiamond;
        case Marker::Cross: return QCPScatterStyle::ssCross;
        case Marker::Plus: return QCPScatterStyle::ssPlus;
        case Marker::Star: return QCPScatterStyle::ssStar;
    }
    return QCPScatterStyle::ssNone;
}

// A click that moved less than this is a pick; more is a pan (QCustomPlot's range drag).
constexpr double kClickSlopPx = 4.0;

}  // namespace

PlotPanel::PlotPanel(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(plot_);
    plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    plot_->legend->setVisible(true);
    plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
    setMinimumSize(240, 160);
    connect(plot_, &QCustomPlot::mousePress, this, [this](QMouseEvent* event) {
        const QPointF p = event->position();
        press_pixel_ = p;
        emit clicked(plot_->xAxis->pixelToCoord(p.x()), plot_->yAxis->pixelToCoord(p.y()));
    });
    connect(plot_, &QCustomPlot::mouseRelease, this, [this](QMouseEvent* event) {
        const QPointF p = event->position();
        if (event->button() != Qt::LeftButton || std::hypot(p.x() - press_pixel_.x(), p.y() - press_pixel_.y()) > kClickSlopPx)
            return;
        if (auto pick = pickAt(p)) emit pointPicked(pick->tag, pick->id);
    });
}

void PlotPanel::setAxisLabels(const QString& x_label, const QString& y_label) {
    plot_->xAxis->setLabel(x_label);
    plot_->yAxis->setLabel(y_label);
    requestReplot();
}

void PlotPanel::setTitle(const QString& title) {
    if (plot_->plotLayout()->rowCount() < 2) {
        plot_->plotLayout()->insertRow(0);
        plot_->plotLayout()->addElement(0, 0, new QCPTextElement(plot_, title));
    } else if (auto* text = qobject_cast<QCPTextElement*>(plot_->plotLayout()->element(0, 0))) {
        text->setText(title);
    }
    requestReplot();
}

QString PlotPanel::title() const {
    if (plot_->plotLayout()->rowCount() < 2) return {};
    const auto* text = qobject_cast<QCPTextElement*>(plot_->plotLayout()->element(0, 0));
    return text ? text->text() : QString();
}

QCPCurve* PlotPanel::makeCurve(const PlotSeries& series) {
    // QCPCurve, not QCPGraph: a graph assumes data sorted in x and culls what it thinks is
    // outside the visible range, so folded branch segments vanished when zoomed or panned.
    auto* curve = new QCPCurve(plot_->xAxis, plot_->yAxis);
    curve->setName(series.name);
    QPen pen(series.color, 2.0);
    pen.setStyle(series.dashed ? Qt::DashLine : series.pen_style);
    curve->setPen(pen);
    if (series.markers_only) {
        curve->setLineStyle(QCPCurve::lsNone);
        QPen marker_pen(series.color, 1.5);
        curve->setScatterStyle(QCPScatterStyle(shapeOf(series.marker), marker_pen, series.color,
                                               series.marker_size));
    }
    QVector<double> t(static_cast<qsizetype>(series.x.size()));
    for (qsizetype i = 0; i < t.size(); ++i) t[i] = static_cast<double>(i);
    curve->setData(t, QVector<double>(series.x.begin(), series.x.end()),
                   QVector<double>(series.y.begin(), series.y.end()), true);
    if (!series.in_legend) curve->removeFromLegend();
    if (series.pick_tag >= 0) targets_.push_back({curve, series.pick_tag, series.pick_ids});
    return curve;
}

bool PlotPanel::addSeries(const PlotSeries& series) {
    if (series.x.size() != series.y.size()) return false;
    makeCurve(series);
    plot_->rescaleAxes();
    requestReplot();
    return true;
}

int PlotPanel::addSeries(const std::vector<PlotSeries>& series, bool keep_range) {
    int added = 0;
    for (const auto& s : series) {
        if (s.x.size() != s.y.size()) continue;
        makeCurve(s);
        ++added;
    }
    if (!keep_range) resetView();
    requestReplot();
    return added;
}

void PlotPanel::addLegendEntry(const QString& name, const QColor& color, Qt::PenStyle style, Marker marker) {
    auto* curve = new QCPCurve(plot_->xAxis, plot_->yAxis);
    curve->setName(name);
    QPen pen(color, 2.0);
    pen.setStyle(style);
    curve->setPen(pen);
    if (marker != Marker::None) {
        curve->setLineStyle(QCPCurve::lsNone);
        curve->setScatterStyle(QCPScatterStyle(shapeOf(marker), QPen(color, 1.5), color, 7));
    }
    curve->setSelectable(QCP::stNone);
}

void PlotPanel::setHighlight(std::optional<QPointF> point) {
    if (!highlight_) {
        highlight_ = new QCPCurve(plot_->xAxis, plot_->yAxis);
        highlight_->removeFromLegend();
        highlight_->setLineStyle(QCPCurve::lsNone);
        highlight_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(QColor(230, 0, 200), 2.5),
                                                    Qt::NoBrush, 16));
    }
    highlight_->data()->clear();
    if (point) highlight_->addData(0.0, point->x(), point->y());
    requestReplot();
}

void PlotPanel::placeLegendOutside() {
    auto* inset = plot_->axisRect()->insetLayout();
    if (!inset->take(plot_->legend)) return;  // already outside
    inset->simplify();
    auto* column = new QCPLayoutGrid;
    plot_->plotLayout()->addElement(plot_->plotLayout()->rowCount() - 1, 1, column);
    column->addElement(0, 0, plot_->legend);
    column->addElement(1, 0, new QCPLayoutElement(plot_));  // spacer: the legend stays at the top
    column->setRowStretchFactor(0, 0.01);
    column->setMargins(QMargins(0, 0, 4, 0));
    plot_->plotLayout()->setColumnStretchFactor(1, 0.01);
}

void PlotPanel::clear() {
    // Everything a figure drew: curves, colour maps and text labels (a branch diagram's
    // LP/HB labels would otherwise stay on the next figure shown).
    plot_->clearPlottables();
    plot_->clearItems();
    highlight_ = nullptr;
    targets_.clear();
    requestReplot();
}

void PlotPanel::resetView() {
    // Fit to the data only: legend-only entries and the highlight ring hold no samples.
    plot_->rescaleAxes(true);
    for (QCPAxis* axis : {plot_->xAxis, plot_->yAxis}) {
        const QCPRange r = axis->range();
        const double pad = r.size() > 0 ? 0.04 * r.size() : 1.0;
        axis->setRange(r.lower - pad, r.upper + pad);
    }
}

void PlotPanel::replot() { requestReplot(); }

void PlotPanel::requestReplot() {
    if (held_ > 0) {
        replot_held_ = true;
        return;
    }
    plot_->replot();
}

void PlotPanel::beginUpdate() { ++held_; }

void PlotPanel::endUpdate() {
    if (held_ > 0 && --held_ == 0 && replot_held_) {
        replot_held_ = false;
        plot_->replot();
    }
}

int PlotPanel::seriesCount() const { return plot_->plottableCount(); }
QString PlotPanel::xLabel() const { return plot_->xAxis->label(); }
QString PlotPanel::yLabel() const { return plot_->yAxis->label(); }

QPointF PlotPanel::pixelOf(double x, double y) const {
    return {plot_->xAxis->coordToPixel(x), plot_->yAxis->coordToPixel(y)};
}

std::optional<PlotPick> PlotPanel::pickAt(const QPointF& pixel, double max_px) const {
    std::optional<PlotPick> best;
    double best_d = max_px;
    for (const auto& target : targets_) {
        int i = 0;
        for (auto it = target.curve->data()->constBegin(); it != target.curve->data()->constEnd(); ++it, ++i) {
            const double d = std::hypot(plot_->xAxis->coordToPixel(it->key) - pixel.x(),
                                        plot_->yAxis->coordToPixel(it->value) - pixel.y());
            // <= so that a later series (special-point markers drawn over their branch) wins ties.
            if (d <= best_d) {
                best_d = d;
                const int id = i < static_cast<int>(target.ids.size()) ? target.ids[static_cast<std::size_t>(i)] : i;
                best = PlotPick{target.tag, id, d};
            }
        }
    }
    return best;
}

}  // namespace spinscape::widgets
