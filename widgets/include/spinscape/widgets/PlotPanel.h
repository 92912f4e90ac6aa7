#pragma once
// A 2-D plot panel (QCustomPlot) for data series: time histories now, branch diagrams
// (a state against a control parameter) in later issues. Axis labels carry units, e.g.
// "t [s]", "phi [deg]"; the caller converts to display units (Variable::display_per_internal).

#include <QColor>
#include <QString>
#include <QWidget>
#include <vector>

class QCustomPlot;

namespace spinscape::widgets {

struct PlotSeries {
    QString name;            ///< legend entry
    std::vector<double> x;   ///< display units; same length as y
    std::vector<double> y;
    QColor color = QColor(31, 119, 180);
    bool dashed = false;     ///< e.g. unstable branch segments
    bool markers_only = false;
};

class PlotPanel : public QWidget {
    Q_OBJECT
public:
    explicit PlotPanel(QWidget* parent = nullptr);

    /// Axis titles including units, e.g. ("t [s]", "phi [deg]").
    void setAxisLabels(const QString& x_label, const QString& y_label);
    void setTitle(const QString& title);
    /// Appends a series and rescales the axes. Series whose x and y lengths differ are
    /// rejected (returns false) rather than drawn wrongly.
    bool addSeries(const PlotSeries& series);
    void clear();
    int seriesCount() const;
    QString xLabel() const;
    QString yLabel() const;
    /// Direct access for later issues (markers for folds/Hopf points, cursors, ...).
    QCustomPlot* plot() { return plot_; }

signals:
    /// The user clicked the plot area at (x, y) in axis coordinates.
    void clicked(double x, double y);

private:
    QCustomPlot* plot_;
};

}  // namespace spinscape::widgets
