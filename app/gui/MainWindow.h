#pragma once
// The workstation window. It wires panels together and owns no numerical logic (house
// style: "a main window wires panels; panels own their logic").
//
//   central widget   3-D view (widgets::RenderView) of the aircraft scene
//   dock "Plot"      widgets::PlotPanel; showSeries() puts any data on it
//   dock "View"      attitude and camera controls
//   dock "Session"   placeholder tree for session items / branches (later issues fill it)
//
// Hooks for later issues: plotPanel()/showSeries() for branch diagrams, renderView()->scene()
// plus setScene() for extra layers (surfaces, trails), sessionTree() for the session's
// items, and the openSessionRequested/saveSessionRequested signals for session files.

#include <QMainWindow>
#include <vector>

#include "gui/ExampleSeries.h"
#include "spinscape/render/AircraftScene.h"
#include "spinscape/render/TriangleMesh.h"
#include "spinscape/widgets/PlotPanel.h"

class QDockWidget;
class QLabel;
class QTreeWidget;

namespace spinscape::widgets {
class RenderView;
}

namespace spinscape::app {

class ViewControlsPanel;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// Loads the aircraft mesh; throws core::InputError if the resource file is unreadable.
    explicit MainWindow(QWidget* parent = nullptr);

    widgets::RenderView* renderView() { return view_; }
    widgets::PlotPanel* plotPanel() { return plot_; }
    QTreeWidget* sessionTree() { return session_tree_; }
    QDockWidget* sessionDock() { return session_dock_; }

    /// Replaces the plot's contents (display units; labels carry units, e.g. "t [s]").
    void showSeries(const QString& title, const QString& x_label, const QString& y_label,
                    const std::vector<widgets::PlotSeries>& series);
    /// Puts the aircraft at an attitude (radians) and re-renders.
    void setAttitude(const render::Attitude& attitude);

signals:
    /// File > Open session... chose a file; the session layer (later issue) loads it.
    void openSessionRequested(const QString& path);
    /// File > Save session as... chose a file.
    void saveSessionRequested(const QString& path);

private:
    void createMenus();
    void createDocks();
    void showExampleData();
    void rebuildScene();
    void applyViewPreset(render::ViewPreset preset);
    void exportImage();
    void openSession();
    void saveSession();
    void updateStatus(int width, int height, double ms);

    render::TriangleMesh mesh_;
    widgets::RenderView* view_;
    widgets::PlotPanel* plot_;
    ViewControlsPanel* controls_;
    QTreeWidget* session_tree_;
    QDockWidget* plot_dock_;
    QDockWidget* controls_dock_;
    QDockWidget* session_dock_;
    QLabel* frame_label_;
    RollResponse example_;
};

}  // namespace spinscape::app
