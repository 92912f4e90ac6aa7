#include "gui/MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMetaMethod>
#include <QPushButton>
#include <QShortcut>
#include <QStatusBar>
#include <QTreeWidget>
#include <cmath>
#include <exception>
#include <numbers>

#include "gui/AircraftFraming.h"
#include "gui/AircraftPose.h"
#include "gui/BasinPanel.h"
#include "gui/BranchPlotDock.h"
#include "gui/ContinuationPanel.h"
#include "gui/CurveActions.h"
#include "gui/CycleDock.h"
#include "gui/InspectorDock.h"
#include "gui/MapPanel.h"
#include "gui/PlaybackDock.h"
#include "gui/PointMenu.h"
#include "gui/ModelBrowserDock.h"
#include "gui/Selection.h"
#include "gui/SimulationPanel.h"
#include "gui/SurfacePanel.h"
#include "gui/SurfacePicker.h"
#include "gui/SurfaceResultScene.h"
#include "gui/StudyController.h"
#include "gui/StudyTreeDock.h"
#include "gui/TimePlotDock.h"
#include "gui/TrimPanel.h"
#include "gui/ViewControlsPanel.h"
#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/render/SurfaceScene.h"
#include "spinscape/render/SurfaceFraming.h"
#include "spinscape/render/Png.h"
#include "spinscape/widgets/RenderView.h"

namespace spinscape::app {

namespace cont = core::continuation;
namespace study = core::study;

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
}

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      mesh_(render::loadObjMesh(render::AircraftSceneOptions::defaultAircraftMeshPath())),
      study_(new StudyController(this)),
      selection_(new Selection(this)),
      view_(new widgets::RenderView(this)),
      plot_(new widgets::PlotPanel(this)),
      controls_(new ViewControlsPanel(this)),
      session_tree_(new QTreeWidget(this)),
      frame_label_(new QLabel(this)),
      run_label_(new QLabel(this)),
      cancel_(new QPushButton(tr("Cancel run"), this)) {
    setWindowTitle(tr("Spinscape"));
    setCentralWidget(view_);
    surface_picker_ = new SurfacePicker(*study_, *selection_, *view_, this);
    createDocks();
    createMenus();
    wireStudy();
    statusBar()->addPermanentWidget(run_label_);
    statusBar()->addPermanentWidget(cancel_);
    statusBar()->addPermanentWidget(frame_label_);
    cancel_->setEnabled(false);
    connect(view_, &widgets::RenderView::frameRendered, this, &MainWindow::updateStatus);
    connect(view_, &widgets::RenderView::renderFailed, this,
            [this](const QString& m) { statusBar()->showMessage(tr("Render failed: %1").arg(m)); });
    connect(controls_, &ViewControlsPanel::attitudeChanged, this, &MainWindow::rebuildScene);
    connect(controls_, &ViewControlsPanel::layersToggled, this, &MainWindow::rebuildScene);
    connect(controls_, &ViewControlsPanel::viewPresetChosen, this, &MainWindow::applyViewPreset);
    controls_->setAttitudeDegrees(30.0, 10.0, 0.0);
    rebuildScene();
    applyViewPreset(render::ViewPreset::ThreeQuarter);
    resize(1400, 900);
    statusBar()->showMessage(tr("Choose a model, a free parameter and its range in the Continuation panel, "
                                "then Run; click a point of the branch to inspect it."));
}

// The docks go first: they hold references to the study controller and the selection,
// which QObject would otherwise delete before them (children die in creation order).
MainWindow::~MainWindow() {
    for (QDockWidget* d : docks_) delete d;
}

QDockWidget* MainWindow::dock(const QString& title, const char* name, QWidget* content, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(QString::fromLatin1(name));  // for saveState/restoreState
    d->setWidget(content);
    addDockWidget(area, d);
    docks_.push_back(d);
    return d;
}

void MainWindow::createDocks() {
    models_ = new ModelBrowserDock(this);
    tree_ = new StudyTreeDock(*study_, *selection_, this);
    continuation_ = new ContinuationPanel(*study_, *selection_, this);
    simulation_ = new SimulationPanel(*study_, this);
    basin_ = new BasinPanel(*study_, this);
    surface_ = new SurfacePanel(*study_, *continuation_, this);
    trim_ = new TrimPanel(*study_, this);
    map_ = new MapPanel(*study_, *continuation_, this);
    inspector_ = new InspectorDock(*study_, *selection_, this);
    branches_ = new BranchPlotDock(*study_, *selection_, this);
    time_plot_ = new TimePlotDock(*study_, this);
    playback_ = new PlaybackDock(*study_, *view_, *time_plot_, this);
    cycles_ = new CycleDock(*study_, this);
    session_tree_->setHeaderLabels({tr("Item"), tr("Details")});

    auto* study_dock = dock(tr("Study"), "studyDock", tree_, Qt::LeftDockWidgetArea);
    auto* models_dock = dock(tr("Models"), "modelsDock", models_, Qt::LeftDockWidgetArea);
    session_dock_ = dock(tr("Session"), "sessionDock", session_tree_, Qt::LeftDockWidgetArea);
    auto* view_dock = dock(tr("View"), "viewDock", controls_, Qt::LeftDockWidgetArea);
    tabifyDockWidget(study_dock, models_dock);
    tabifyDockWidget(models_dock, session_dock_);
    tabifyDockWidget(session_dock_, view_dock);
    study_dock->raise();
    // Compute panels tabbed above the inspector (split first, then tabify onto the top one).
    continuation_dock_ = dock(tr("Continuation"), "continuationDock", continuation_, Qt::RightDockWidgetArea);
    auto* inspector_dock = dock(tr("Inspector"), "inspectorDock", inspector_, Qt::RightDockWidgetArea);
    splitDockWidget(continuation_dock_, inspector_dock, Qt::Vertical);
    auto* surface_dock = dock(tr("Surface"), "surfaceDock", surface_, Qt::RightDockWidgetArea);
    simulation_dock_ = dock(tr("Simulation"), "simulationDock", simulation_, Qt::RightDockWidgetArea);
    auto* basin_dock = dock(tr("Basin"), "basinDock", basin_, Qt::RightDockWidgetArea);
    tabifyDockWidget(continuation_dock_, surface_dock);
    tabifyDockWidget(continuation_dock_, dock(tr("Trim"), "trimDock", trim_, Qt::RightDockWidgetArea));
    tabifyDockWidget(surface_dock, dock(tr("Map"), "mapDock", map_, Qt::RightDockWidgetArea));
    tabifyDockWidget(surface_dock, simulation_dock_);
    tabifyDockWidget(simulation_dock_, basin_dock);
    tabifyDockWidget(basin_dock, dock(tr("Playback"), "playbackDock", playback_, Qt::RightDockWidgetArea));
    continuation_dock_->raise();
    branches_dock_ = dock(tr("Branches"), "branchesDock", branches_, Qt::BottomDockWidgetArea);
    time_dock_ = dock(tr("Time history"), "timeDock", time_plot_, Qt::BottomDockWidgetArea);
    plot_dock_ = dock(tr("Session plot"), "plotDock", plot_, Qt::BottomDockWidgetArea);
    tabifyDockWidget(branches_dock_, time_dock_);
    tabifyDockWidget(time_dock_, plot_dock_);
    tabifyDockWidget(plot_dock_, dock(tr("Limit cycles"), "cyclesDock", cycles_, Qt::BottomDockWidgetArea));
    auto* map_plot_dock = dock(tr("Catastrophe map"), "mapPlotDock", map_->mapPlot(), Qt::BottomDockWidgetArea);
    tabifyDockWidget(branches_dock_, map_plot_dock);
    connect(map_, &MapPanel::submitted, map_plot_dock, &QDockWidget::raise);
    branches_dock_->raise();
    resizeDocks({branches_dock_}, {330}, Qt::Vertical);  // room for axis labels with units
    resizeDocks({continuation_dock_}, {430}, Qt::Horizontal);
    resizeDocks({study_dock}, {300}, Qt::Horizontal);
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("Open &model..."), this, &MainWindow::openModel);
    // Open/Save/Export of studies: StudyDocument adds them to this menu.
    file->addAction(tr("Export mo&vie..."), playback_, &PlaybackDock::exportMovie);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, qApp, &QApplication::quit);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(tr("&Rear camera"), this, [this] { applyViewPreset(render::ViewPreset::Rear); });
    view->addAction(tr("&Three-quarter camera"), this,
                    [this] { applyViewPreset(render::ViewPreset::ThreeQuarter); });
    view->addAction(tr("Show the &aircraft"), this, [this] {
        showing_surface_ = false;
        rebuildScene();
        applyViewPreset(render::ViewPreset::ThreeQuarter);
    });
    view->addSeparator();
    for (QDockWidget* d : docks_) view->addAction(d->toggleViewAction());

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Spinscape"), this, [this] {
        QMessageBox::about(this, tr("About Spinscape"),
                           tr("<b>Spinscape</b> %1<br>Nonlinear flight dynamics workstation: "
                              "equilibrium branches, stability, bifurcations and 3-D views.<br>"
                              "Rendering: VTK off-screen (OSMesa); plots: QCustomPlot.")
                               .arg(QStringLiteral("0.1.0")));
    });
}

void MainWindow::wireStudy() {
    connect(continuation_, &ContinuationPanel::modelChanged, branches_, &BranchPlotDock::showModel);
    branches_->showModel(continuation_->model());
    connect(continuation_, &ContinuationPanel::modelChanged, this,
            [this](const study::ModelRef& m) { useModelMesh(m.name); });
    useModelMesh(continuation_->model().name);
    connect(models_, &ModelBrowserDock::modelChosen, this, [this](const QString& m) {
        continuation_->addModel(m);
        continuation_dock_->raise();
    });
    auto say = [this](const QString& m) { statusBar()->showMessage(m, 8000); };
    connect(continuation_, &ContinuationPanel::message, this, say);
    connect(inspector_, &InspectorDock::message, this, say);
    connect(inspector_, &InspectorDock::continueFrom, this, [this](const PointRef& ref) {
        continuation_->startFrom(ref);
        continuation_dock_->raise();
    });
    connect(inspector_, &InspectorDock::simulateFrom, this, [this](const PointRef& ref) {
        simulation_->startFrom(ref);
        basin_->startFrom(ref);
        simulation_dock_->raise();
    });
    connect(inspector_, &InspectorDock::followCurve, this, &MainWindow::followCurve);
    connect(inspector_, &InspectorDock::switchBranch, this, &MainWindow::switchBranch);
    // Curve points (item 7): a branch in either of the curve's parameters; the other curve at BT/ZH.
    connect(inspector_, &InspectorDock::continueIn, this, [this](const PointRef& ref, int parameter) {
        continuation_->startFrom(ref);
        continuation_->freeBox()->setCurrentIndex(parameter);
        continuation_dock_->raise();
        continuation_->runButton()->click();
    });
    connect(inspector_, &InspectorDock::switchCurve, this, [this, say](const PointRef& ref) {
        std::string why;
        if (auto c = otherCurveAt(study_->study(), ref, why)) study_->submit(*c);
        else say(tr("Switch curve: %1").arg(QString::fromStdString(why)));
    });
    // Limit cycles (issue 13): from an HB in the inspector; an orbit picked in the branch plot
    // is drawn in the cycle dock's phase plane and puts the aircraft on it.
    connect(inspector_, &InspectorDock::continueCycle, cycles_, &CycleDock::continueFrom);
    // A right-click on a plot point: the inspector's actions for it as a menu.
    connect(branches_, &BranchPlotDock::pointMenuRequested, new PointMenu(*inspector_, branches_), &PointMenu::popup);
    connect(branches_, &BranchPlotDock::orbitPicked, this, [this](int computation, int family, int orbit) {
        cycles_->showOrbit(computation, family, orbit);
        if (auto* d = findChild<QDockWidget*>(QStringLiteral("cyclesDock"))) d->raise();
    });
    connect(cycles_, &CycleDock::message, this, say);
    // "Animate" plays one period of the orbit, looped, through the Playback dock (issue 12).
    connect(cycles_, &CycleDock::animateOrbit, this,
            [this](const core::SimulationResult& h, const std::string& name, const std::string& model) {
                playback_->playHistory(h, name, model, true);
                if (auto* d = findChild<QDockWidget*>(QStringLiteral("playbackDock"))) d->raise();
            });
    connect(playback_, &PlaybackDock::timeChanged, cycles_, [this](double t) {
        if (playback_->run() < 0) cycles_->followPlayback(t);
    });
    connect(cycles_, &CycleDock::attitudeAt, this, [this](const render::Attitude& a, double) {
        showing_surface_ = false;
        setAttitude(a);
    });
    connect(simulation_, &SimulationPanel::submitted, this, [this] { time_dock_->raise(); });
    connect(time_plot_, &TimePlotDock::attitudeAt, this, [this](const render::Attitude& a, double t) {
        setAttitude(a);
        statusBar()->showMessage(tr("t = %1 s: phi %2, theta %3, psi %4 deg").arg(t, 0, 'f', 2)
                                     .arg(a.phi_rad / kDegToRad, 0, 'f', 1).arg(a.theta_rad / kDegToRad, 0, 'f', 1)
                                     .arg(a.psi_rad / kDegToRad, 0, 'f', 1), 8000);
    });
    // Playback follows a click on the time plot (after the still attitude above).
    connect(time_plot_, &TimePlotDock::attitudeAt, playback_, [this](const render::Attitude&, double t) { playback_->setTime(t); });
    connect(playback_, &PlaybackDock::message, this, say);
    connect(selection_, &Selection::changed, this, &MainWindow::onSelectionChanged);
    connect(study_, &StudyController::runFinished, this, [this](int id) {
        const auto* c = study_->study().find(id);
        if (c && c->kind == study::ComputationKind::Surface) showSurface(id);
        // A converged trim is selected: the inspector shows it, the aircraft flies it.
        if (c && c->kind == study::ComputationKind::Trim && !study_->study().result(id).branches.empty())
            selection_->set(PointRef{id, 0, false, 0, -1});
    });
    connect(cancel_, &QPushButton::clicked, study_, &StudyController::cancelCurrent);
    for (auto signal : {&StudyController::runStarted, &StudyController::runFinished, &StudyController::resultChanged})
        connect(study_, signal, this, &MainWindow::updateRunStatus);
    // Arrow keys step along the branch, Page Up/Down through its special points.
    auto step = [this](QKeySequence key, auto fn) {
        auto* s = new QShortcut(key, branches_);
        s->setContext(Qt::WidgetWithChildrenShortcut);
        connect(s, &QShortcut::activated, this, fn);
    };
    step(QKeySequence(Qt::Key_Right), [this] { selection_->set(steppedPoint(study_->study(), selection_->current(), 1)); });
    step(QKeySequence(Qt::Key_Left), [this] { selection_->set(steppedPoint(study_->study(), selection_->current(), -1)); });
    step(QKeySequence(Qt::Key_PageDown), [this] { selection_->set(steppedSpecialPoint(study_->study(), selection_->current(), 1)); });
    step(QKeySequence(Qt::Key_PageUp), [this] { selection_->set(steppedSpecialPoint(study_->study(), selection_->current(), -1)); });
}

void MainWindow::updateRunStatus() {
    const int id = study_->runningId();
    const int queued = study_->queuedCount();
    cancel_->setEnabled(id >= 0);
    if (id < 0) {
        run_label_->setText(queued ? tr("%1 queued").arg(queued) : tr("idle"));
        return;
    }
    const auto* c = study_->study().find(id);
    const auto& r = study_->study().result(id);
    QString text = tr("running #%1 %2: %3 points").arg(id).arg(c ? QString::fromStdString(c->name) : QString()).arg(r.pointCount());
    if (queued) text += tr(" (+%1 queued)").arg(queued);
    run_label_->setText(text);
}

void MainWindow::onSelectionChanged() {
    const auto v = resolvePoint(study_->study(), selection_->current());
    if (!v) return;
    if (showing_surface_ && surface_picker_->markSelection()) return;  // marked on the shown surface
    // Back to the aircraft with the camera it had, before the scene changes, so its framing
    // (gui/AircraftFraming.h) sees its own camera and refits it for the new attitude.
    if (showing_surface_) view_->setCamera(aircraft_camera_);
    showing_surface_ = false;
    if (const auto* c = study_->study().find(selection_->current().computation)) useModelMesh(c->model.name);
    setAttitude(attitudeOfState(*v->system, v->state));
}

void MainWindow::useModelMesh(const std::string& model) {
    if (model == mesh_model_) return;
    try {
        ModelMesh m = meshForModel(model);
        mesh_ = std::move(m.mesh);
        mesh_model_ = model;
    } catch (const std::exception& e) {
        statusBar()->showMessage(tr("Mesh of %1: %2").arg(QString::fromStdString(model), QString::fromUtf8(e.what())), 10000);
        return;
    }
    if (!showing_surface_) {
        rebuildScene();
        applyViewPreset(render::ViewPreset::ThreeQuarter);
    }
}

void MainWindow::showSurface(int id) {
    const auto& r = study_->study().result(id);
    if (!r.surface) return;
    try {
        // Straight from the result, not through its JSON (gui/SurfaceResultScene.h).
        SurfaceView surface = makeSurfaceView(*study_->study().find(id)->system, *r.surface);
        if (!showing_surface_) aircraft_camera_ = view_->camera();
        showing_surface_ = true;
        view_->setScene(surface.scene);
        // Back far enough that the axis titles fit this view's shape (issue 12).
        view_->setCamera(render::fitCameraToScene(surface.scene, render::cameraForSurface(), view_->width(), view_->height()));
        surface_picker_->setSurface(id, std::move(surface.data));
    } catch (const std::exception& e) {
        statusBar()->showMessage(tr("Surface: %1").arg(QString::fromUtf8(e.what())), 10000);
    }
}

void MainWindow::followCurve(const PointRef& ref, int second_parameter, double min_display, double max_display) {
    const auto v = resolvePoint(study_->study(), ref);
    const auto* from = study_->study().find(ref.computation);
    if (!v || !from || !v->special || !v->branch) return;
    try {
        study::Computation c;
        c.kind = study::ComputationKind::Curve;
        c.model = from->model;
        c.system = from->system;
        c.options = from->options;
        c.curve.problem = cont::curveProblemFrom(*v->branch, c.system, *v->special, second_parameter);
        const auto& second = c.system->parameters()[static_cast<std::size_t>(second_parameter)];
        c.curve.problem.parameter_min = {v->branch->parameter_min, second.fromDisplay(min_display)};
        c.curve.problem.parameter_max = {v->branch->parameter_max, second.fromDisplay(max_display)};
        const std::string label(cont::label(v->special->type));
        const auto& first = c.system->parameters()[static_cast<std::size_t>(v->branch->free_parameter)];
        c.name = (label == "LP" ? "fold curve in (" : "Hopf curve in (") + first.name + ", " + second.name + ")";
        c.provenance = {ref.computation, ref.branch, ref.point, ref.special, label};
        study_->submit(c);
    } catch (const std::exception& e) {
        statusBar()->showMessage(tr("Follow in 2 parameters: %1").arg(QString::fromUtf8(e.what())), 10000);
    }
}

void MainWindow::switchBranch(const PointRef& ref) {
    const auto v = resolvePoint(study_->study(), ref);
    const auto* from = study_->study().find(ref.computation);
    if (!v || !from || !v->special || !v->branch || from->kind != study::ComputationKind::Continuation) return;
    study::Computation c = *from;
    c.id = -1;
    c.name = "branches switched at BP " + std::to_string(ref.special + 1);
    c.continuation.problem = cont::restartProblem(from->continuation.problem, *v->special);
    c.continuation.discover = false;
    c.continuation.switch_at_branch_points = true;
    c.provenance = {ref.computation, ref.branch, ref.point, ref.special, "BP"};
    study_->submit(c);
}

void MainWindow::showSeries(const QString& title, const QString& x_label, const QString& y_label,
                            const std::vector<widgets::PlotSeries>& series) {
    plot_->clear();
    plot_->setTitle(title);
    plot_->setAxisLabels(x_label, y_label);
    for (const auto& s : series) plot_->addSeries(s);
}

void MainWindow::raiseSessionPlot() { plot_dock_->raise(); }

void MainWindow::setAttitude(const render::Attitude& a) {
    controls_->setAttitudeDegrees(a.phi_rad / kDegToRad, a.theta_rad / kDegToRad, a.psi_rad / kDegToRad);
    rebuildScene();
}

void MainWindow::rebuildScene() {
    render::AircraftSceneOptions options;
    options.attitude = controls_->attitude();
    options.show_body_axes = controls_->showBodyAxes();
    options.show_ground = controls_->showGround();
    render::Scene scene = render::makeAircraftScene(options, mesh_);
    fitAxisArrowsToMesh(scene, mesh_);
    view_->setScene(std::move(scene));
    refitAircraftView(*view_);  // the new attitude framed, unless the user moved the camera
}

void MainWindow::applyViewPreset(render::ViewPreset preset) {
    // The preset's direction, as close as the aircraft and its arrows fit (gui/AircraftFraming.h).
    frameAircraftView(*view_, render::cameraForView(preset, controls_->attitude()));
}

void MainWindow::exportImage() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export image"), QStringLiteral("spinscape.png"),
                                                      tr("PNG images (*.png)"));
    if (path.isEmpty()) return;
    try {
        const QSize size = view_->size() * view_->devicePixelRatioF();
        render::writePng(view_->renderImage(size.width(), size.height()), path.toStdString());
        statusBar()->showMessage(tr("Wrote %1").arg(path));
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Export image"), QString::fromUtf8(e.what()));
    }
}

void MainWindow::openModel() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open model"), {},
                                                      tr("Models (*.json *.xml *.dml);;All files (*)"));
    if (path.isEmpty()) return;
    QString error;
    if (!models_->addModelFile(path, &error)) {
        QMessageBox::warning(this, tr("Open model"), error);
        return;
    }
    continuation_->addModel(path);
}

void MainWindow::openSession() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open session"), {},
                                                      tr("Spinscape sessions (*.json);;All files (*)"));
    if (path.isEmpty()) return;
    if (isSignalConnected(QMetaMethod::fromSignal(&MainWindow::openSessionRequested)))
        emit openSessionRequested(path);
    else
        statusBar()->showMessage(tr("Session files are not supported yet: %1").arg(path));
}

void MainWindow::saveSession() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save session as"), QStringLiteral("session.json"),
                                                      tr("Spinscape sessions (*.json)"));
    if (path.isEmpty()) return;
    if (isSignalConnected(QMetaMethod::fromSignal(&MainWindow::saveSessionRequested)))
        emit saveSessionRequested(path);
    else
        statusBar()->showMessage(tr("Session files are not supported yet: %1").arg(path));
}

void MainWindow::updateStatus(int width, int height, double ms) {
    const auto& c = view_->camera();
    frame_label_->setText(tr("%1x%2 in %3 ms | az %4 el %5 dist %6 m")
                              .arg(width).arg(height).arg(ms, 0, 'f', 1)
                              .arg(c.azimuth_deg, 0, 'f', 0).arg(c.elevation_deg, 0, 'f', 0)
                              .arg(c.distance_m, 0, 'f', 1));
}

}  // namespace spinscape::app
