#pragma once
// The workstation window. It wires docks together and owns no numerical logic (house style:
// "a main window wires panels; panels own their logic").
//
//   central widget     3-D view (widgets::RenderView): the aircraft at the selected point
//   dock "Models"      built-in models and opened model files (ModelBrowserDock)
//   dock "Study"       provenance tree of the study (StudyTreeDock)
//   dock "Session"     the session file's runs and figures (SessionController fills it)
//   docks "Continuation", "Trim", "Surface", "Map", "Simulation", "Basin": compute panels
//   dock "Catastrophe map"  the Map panel's counts and curves
//   dock "Inspector"   the selected point (InspectorDock)
//   dock "Branches"    branch diagrams of the study (BranchPlotDock)
//   dock "Time"        time histories of the study's simulations (TimePlotDock)
//   dock "Plot"        session figures (widgets::PlotPanel; showSeries)
//   dock "View"        attitude and camera controls
// One Selection is shared by every view; one StudyController runs the computations.

#include <QMainWindow>
#include <vector>

#include "spinscape/render/AircraftScene.h"
#include "spinscape/render/Camera.h"
#include "spinscape/render/TriangleMesh.h"
#include "spinscape/widgets/PlotPanel.h"

class QDockWidget;
class QLabel;
class QPushButton;
class QTreeWidget;

namespace spinscape::widgets {
class RenderView;
}

namespace spinscape::app {

class BasinPanel;
class BranchPlotDock;
class ContinuationPanel;
class InspectorDock;
class ModelBrowserDock;
class Selection;
class SimulationPanel;
class SurfacePanel;
class SurfacePicker;
class StudyController;
class StudyTreeDock;
class TimePlotDock;
class TrimPanel;
class MapPanel;
class PlaybackDock;
class CycleDock;
struct PointRef;
class ViewControlsPanel;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// Loads the aircraft mesh; throws core::InputError if the resource file is unreadable.
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    widgets::RenderView* renderView() { return view_; }
    widgets::PlotPanel* plotPanel() { return plot_; }
    QTreeWidget* sessionTree() { return session_tree_; }
    QDockWidget* sessionDock() { return session_dock_; }
    StudyController& studyController() { return *study_; }
    Selection& selection() { return *selection_; }
    ContinuationPanel* continuationPanel() { return continuation_; }
    SimulationPanel* simulationPanel() { return simulation_; }
    BasinPanel* basinPanel() { return basin_; }
    SurfacePanel* surfacePanel() { return surface_; }
    TrimPanel* trimPanel() { return trim_; }
    MapPanel* mapPanel() { return map_; }
    /// The 3-D view shows a surface result (true) or the aircraft (false).
    bool showingSurface() const { return showing_surface_; }
    SurfacePicker* surfacePicker() { return surface_picker_; }
    InspectorDock* inspector() { return inspector_; }
    BranchPlotDock* branchPlot() { return branches_; }
    TimePlotDock* timePlot() { return time_plot_; }
    PlaybackDock* playback() { return playback_; }
    CycleDock* cycleDock() { return cycles_; }
    StudyTreeDock* studyTree() { return tree_; }
    ModelBrowserDock* modelBrowser() { return models_; }
    QPushButton* cancelButton() { return cancel_; }
    ViewControlsPanel* viewControls() { return controls_; }

    /// Replaces the session plot's contents (display units; labels carry units).
    void showSeries(const QString& title, const QString& x_label, const QString& y_label,
                    const std::vector<widgets::PlotSeries>& series);
    /// Brings the session plot dock to the front (a session figure is being shown).
    void raiseSessionPlot();
    /// Puts the aircraft at an attitude (radians) and re-renders.
    void setAttitude(const render::Attitude& attitude);

signals:
    /// File > Open session... chose a file; the session layer loads it.
    void openSessionRequested(const QString& path);
    /// File > Save session as... chose a file.
    void saveSessionRequested(const QString& path);

private:
    void createMenus();
    void createDocks();
    void wireStudy();
    void rebuildScene();
    void applyViewPreset(render::ViewPreset preset);
    void exportImage();
    void openSession();
    void openModel();
    void saveSession();
    void updateStatus(int width, int height, double ms);
    void updateRunStatus();
    void onSelectionChanged();
    void showSurface(int id);
    /// The aircraft drawn is the model's own mesh, the camera scaled to its size.
    void useModelMesh(const std::string& model);
    void followCurve(const PointRef& ref, int second_parameter, double min_display, double max_display);
    void switchBranch(const PointRef& ref);
    QDockWidget* dock(const QString& title, const char* name, QWidget* content, Qt::DockWidgetArea area);

    render::TriangleMesh mesh_;
    std::string mesh_model_;   ///< the model whose mesh mesh_ is ("" = the generic fighter)
    StudyController* study_;
    Selection* selection_;
    widgets::RenderView* view_;
    widgets::PlotPanel* plot_;
    ViewControlsPanel* controls_;
    QTreeWidget* session_tree_;
    ModelBrowserDock* models_ = nullptr;
    StudyTreeDock* tree_ = nullptr;
    ContinuationPanel* continuation_ = nullptr;
    SimulationPanel* simulation_ = nullptr;
    BasinPanel* basin_ = nullptr;
    SurfacePanel* surface_ = nullptr;
    TrimPanel* trim_ = nullptr;
    MapPanel* map_ = nullptr;
    bool showing_surface_ = false;
    render::Camera aircraft_camera_;  ///< the aircraft's camera, put back when the surface is left
    SurfacePicker* surface_picker_ = nullptr;  ///< picking and the marker on the shown surface
    InspectorDock* inspector_ = nullptr;
    BranchPlotDock* branches_ = nullptr;
    TimePlotDock* time_plot_ = nullptr;
    PlaybackDock* playback_ = nullptr;
    CycleDock* cycles_ = nullptr;
    std::vector<QDockWidget*> docks_;
    QDockWidget* session_dock_ = nullptr;
    QDockWidget* continuation_dock_ = nullptr;
    QDockWidget* simulation_dock_ = nullptr;
    QDockWidget* branches_dock_ = nullptr;
    QDockWidget* time_dock_ = nullptr;
    QDockWidget* plot_dock_ = nullptr;
    QLabel* frame_label_;
    QLabel* run_label_;
    QPushButton* cancel_;
};

}  // namespace spinscape::app
