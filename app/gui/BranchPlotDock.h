#pragma once
// The branch-diagram dock: every continuation and curve result of the current model in one
// plot, any state, parameter or derived output on either axis (chosen from lists), line
// styles by stability (solid S, dashed real-unstable U, dash-dot oscillatory-unstable L),
// markers by special-point type, a legend explaining both, zoom/pan with a reset. A click
// selects the nearest computed point in screen distance; the selection is ringed.

#include <QWidget>
#include <set>
#include <vector>

#include "gui/Selection.h"
#include "spinscape/widgets/PlotPanel.h"

class QComboBox;
class QTimer;

namespace spinscape::app {

class StudyController;

class BranchPlotDock : public QWidget {
    Q_OBJECT
public:
    BranchPlotDock(StudyController& controller, Selection& selection, QWidget* parent = nullptr);

    widgets::PlotPanel* panel() { return panel_; }
    /// Shows the computations of this model; picks default axes (the free parameter, the
    /// first state) the first time.
    void showModel(const core::study::ModelRef& model);
    /// Axis by variable name ("delta_a", "p", ...); false for an unknown name.
    bool setAxes(const std::string& x_name, const std::string& y_name);
    /// Redraws from the study (keeps the zoom unless `reset`).
    void redraw(bool reset = false);
    /// Display-unit plot coordinates of a point (for tests and the highlight).
    std::optional<QPointF> plotPosition(const PointRef& ref) const;
    /// Room for the plot with its axis labels at the starting layout.
    QSize sizeHint() const override;

signals:
    /// An orbit of a limit-cycle family was clicked (its line or an LPC/PD/NS marker).
    void orbitPicked(int computation, int family, int orbit);
    /// A right-click selected the branch or curve point nearest to it (as a left-click
    /// does): open the point's context menu at this global position (gui/PointMenu.h).
    void pointMenuRequested(const QPoint& global_pos);

private:
    struct Target {
        int computation;
        int branch;
        bool curve;
        bool special;  ///< ids are special-point indices
        bool cycle = false;  ///< a limit-cycle family (branch = family index)
    };
    struct Axis {
        char kind = 'p';  ///< p parameter, x state, y output
        int index = 0;
    };
    void fillAxisLists();
    Axis axis(const QComboBox* box) const;
    double valueOf(const Axis& a, const core::Vector& x, const core::Vector& p) const;
    void addRun(int computation, int branch, bool curve, std::vector<widgets::PlotSeries>& out);
    void addCycleFamilies(int computation, std::vector<widgets::PlotSeries>& out,
                          std::set<core::cycles::CycleEventType>& types);
    void updateHighlight();
    void onPicked(int tag, int id);
    void onRightClick(const QPointF& pixel);

    StudyController& controller_;
    Selection& selection_;
    widgets::PlotPanel* panel_;
    QComboBox* x_box_;
    QComboBox* y_box_;
    core::study::ModelRef model_;
    std::shared_ptr<const core::DynamicalSystem> system_;
    std::vector<Target> targets_;
    mutable core::Vector outputs_;  ///< valueOf's scratch for derived outputs
    QTimer* partial_redraw_;  ///< coalesces redraws of partial results
    QPointF right_press_;  ///< where the right button went down (a click, not a drag)
    bool user_moved_ = false;
    bool axes_chosen_ = false;  ///< by the user (or setAxes): no longer follow the free parameter  ///< zoomed or panned since the last reset
};

}  // namespace spinscape::app
