#pragma once
// A 2-D plot panel (QCustomPlot) for data series: branch diagrams, curves and time
// histories. Axis labels carry units, e.g. "t [s]", "phi [deg]"; the caller converts to
// display units (Variable::display_per_internal). Series are drawn as parametric curves in
// the order given, so data that fold back in x (branches through an LP) draw at any zoom.
// Series may be pickable: a click selects the nearest sample in screen distance over every
// pickable series (never by x alone) and reports the series' tag and the sample's id.

#include <QColor>
#include <QPointF>
#include <QString>
#include <QWidget>
#include <optional>
#include <vector>

class QCustomPlot;
class QCPCurve;

namespace spinscape::widgets {

enum class Marker { None, Circle, Square, Triangle, TriangleInverted, Diamond, Cross, Plus, Star };

struct PlotSeries {
    QString name;            ///< legend entry
    std::vector<double> x;   ///< display units; same length as y
    std::vector<double> y;
    QColor color = QColor(31, 119, 180);
    bool dashed = false;     ///< e.g. unstable branch segments (Qt::DashLine)
    bool markers_only = false;
    Qt::PenStyle pen_style = Qt::SolidLine;  ///< used when !dashed
    Marker marker = Marker::Circle;          ///< shape when markers_only
    double marker_size = 5.0;
    bool in_legend = true;
    int pick_tag = -1;            ///< >= 0: pickable; reported back by pointPicked
    std::vector<int> pick_ids;    ///< one id per sample (empty: the sample index)
};

/// A picked sample: the series' tag, the sample's id and its distance in pixels.
struct PlotPick {
    int tag = -1;
    int id = -1;
    double distance_px = 0.0;
};

class PlotPanel : public QWidget {
    Q_OBJECT
public:
    explicit PlotPanel(QWidget* parent = nullptr);

    /// Axis titles including units, e.g. ("t [s]", "phi [deg]").
    void setAxisLabels(const QString& x_label, const QString& y_label);
    void setTitle(const QString& title);
    /// The title shown above the axes ("" if none was set).
    QString title() const;
    /// Appends a series and rescales the axes. Series whose x and y lengths differ are
    /// rejected (returns false) rather than drawn wrongly.
    bool addSeries(const PlotSeries& series);
    /// Appends many series, then rescales (unless keep_range) and replots once; returns how
    /// many were accepted.
    int addSeries(const std::vector<PlotSeries>& series, bool keep_range = false);
    /// A legend-only entry explaining a line style or marker (draws no data).
    void addLegendEntry(const QString& name, const QColor& color, Qt::PenStyle style,
                        Marker marker = Marker::None);
    /// Moves the legend out of the axis rectangle into a column at its right, top-aligned,
    /// so it can cover neither data nor labels drawn in the plot. Calling it again does nothing.
    void placeLegendOutside();
    /// Rings the point (x, y) (display units); nullopt removes the ring.
    void setHighlight(std::optional<QPointF> point);
    void clear();
    /// Fits the axes to the data (the "reset" after zooming or panning).
    void resetView();
    void replot();
    /// Holds the replots of the calls that follow (clear, titles, series, highlight: each
    /// redraws the whole plot) until the matching endUpdate, which replots once if any was
    /// asked for. Nests. (A branch redraw made five full replots of every series.)
    void beginUpdate();
    void endUpdate();
    int seriesCount() const;
    QString xLabel() const;
    QString yLabel() const;
    /// Widget pixel position (in plot()'s coordinates) of the data point (x, y).
    QPointF pixelOf(double x, double y) const;
    /// The nearest pickable sample to a pixel position within max_px, or nullopt.
    std::optional<PlotPick> pickAt(const QPointF& pixel, double max_px = 15.0) const;
    /// Direct access (markers, text labels, colour maps, ...).
    QCustomPlot* plot() { return plot_; }

signals:
    /// The user clicked the plot area at (x, y) in axis coordinates.
    void clicked(double x, double y);
    /// A click (not a drag) landed near a pickable sample.
    void pointPicked(int tag, int id);

private:
    struct PickTarget {
        QCPCurve* curve;
        int tag;
        std::vector<int> ids;
    };
    QCPCurve* makeCurve(const PlotSeries& series);
    void requestReplot();
    QCustomPlot* plot_;
    QCPCurve* highlight_ = nullptr;
    std::vector<PickTarget> targets_;
    QPointF press_pixel_;
    int held_ = 0;             ///< beginUpdate depth
    bool replot_held_ = false;  ///< a replot was asked for while held
};

/// beginUpdate for a scope.
class PlotUpdate {
public:
    explicit PlotUpdate(PlotPanel& panel) : panel_(panel) { panel_.beginUpdate(); }
    ~PlotUpdate() { panel_.endUpdate(); }
    PlotUpdate(const PlotUpdate&) = delete;
    PlotUpdate& operator=(const PlotUpdate&) = delete;

private:
    PlotPanel& panel_;
};

}  // namespace spinscape::widgets
