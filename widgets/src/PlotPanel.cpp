#include "spinscape/widgets/PlotPanel.h"

#include <QVBoxLayout>
#include <qcustomplot.h>

namespace spinscape::widgets {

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
        emit clicked(plot_->xAxis->pixelToCoord(p.x()), plot_->yAxis->pixelToCoord(p.y()));
    });
}

void PlotPanel::setAxisLabels(const QString& x_label, const QString& y_label) {
    plot_->xAxis->setLabel(x_label);
    plot_->yAxis->setLabel(y_label);
    plot_->replot();
}

void PlotPanel::setTitle(const QString& title) {
    if (plot_->plotLayout()->rowCount() < 2) {
        plot_->plotLayout()->insertRow(0);
        plot_->plotLayout()->addElement(0, 0, new QCPTextElement(plot_, title));
    } else if (auto* text = qobject_cast<QCPTextElement*>(plot_->plotLayout()->element(0, 0))) {
        text->setText(title);
    }
    plot_->replot();
}

bool PlotPanel::addSeries(const PlotSeries& series) {
    if (series.x.size() != series.y.size()) return false;
    QCPGraph* graph = plot_->addGraph();
    graph->setName(series.name);
    QPen pen(series.color, 2.0);
    if (series.dashed) pen.setStyle(Qt::DashLine);
    graph->setPen(pen);
    if (series.markers_only) {
        graph->setLineStyle(QCPGraph::lsNone);
        graph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, 5));
    }
    // Branch data is not sorted in x (folds turn back), so keep the given order.
    graph->setData(QVector<double>(series.x.begin(), series.x.end()),
                   QVector<double>(series.y.begin(), series.y.end()), true);
    plot_->rescaleAxes();
    plot_->replot();
    return true;
}

void PlotPanel::clear() {
    // Everything a figure drew: graphs, colour maps and text labels (a branch diagram's
    // LP/HB labels would otherwise stay on the next figure shown).
    plot_->clearPlottables();
    plot_->clearItems();
    plot_->replot();
}

int PlotPanel::seriesCount() const { return plot_->graphCount(); }
QString PlotPanel::xLabel() const { return plot_->xAxis->label(); }
QString PlotPanel::yLabel() const { return plot_->yAxis->label(); }

}  // namespace spinscape::widgets
