#include "gui/MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMetaMethod>
#include <QStatusBar>
#include <QTreeWidget>
#include <cmath>
#include <exception>
#include <numbers>

#include "gui/ViewControlsPanel.h"
#include "spinscape/render/Png.h"
#include "spinscape/widgets/RenderView.h"

namespace spinscape::app {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
}

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      mesh_(render::loadObjMesh(render::AircraftSceneOptions::defaultAircraftMeshPath())),
      view_(new widgets::RenderView(this)),
      plot_(new widgets::PlotPanel(this)),
      controls_(new ViewControlsPanel(this)),
      session_tree_(new QTreeWidget(this)),
      frame_label_(new QLabel(this)) {
    setWindowTitle(tr("Spinscape"));
    setCentralWidget(view_);
    createDocks();
    createMenus();
    statusBar()->addPermanentWidget(frame_label_);
    connect(view_, &widgets::RenderView::frameRendered, this, &MainWindow::updateStatus);
    connect(view_, &widgets::RenderView::renderFailed, this,
            [this](const QString& m) { statusBar()->showMessage(tr("Render failed: %1").arg(m)); });
    connect(controls_, &ViewControlsPanel::attitudeChanged, this, &MainWindow::rebuildScene);
    connect(controls_, &ViewControlsPanel::layersToggled, this, &MainWindow::rebuildScene);
    connect(controls_, &ViewControlsPanel::viewPresetChosen, this, &MainWindow::applyViewPreset);
    showExampleData();
    resize(1280, 800);
    statusBar()->showMessage(tr("Built-in example: roll response. Drag to orbit, shift-drag to "
                                "pan, wheel to zoom; click the plot to set the bank angle."));
}

void MainWindow::createDocks() {
    auto dock = [this](const QString& title, const char* name, QWidget* content,
                       Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(QString::fromLatin1(name));  // for saveState/restoreState
        d->setWidget(content);
        addDockWidget(area, d);
        return d;
    };
    session_tree_->setHeaderLabels({tr("Item"), tr("Details")});
    auto* root = new QTreeWidgetItem(session_tree_, {tr("Example session"), tr("built-in")});
    new QTreeWidgetItem(root, {tr("Aircraft"), tr("low-poly fighter mesh")});
    new QTreeWidgetItem(root, {tr("Branches"), tr("none yet (continuation runs appear here)")});
    new QTreeWidgetItem(root, {tr("Simulations"), tr("roll response (closed form)")});
    root->setExpanded(true);
    session_dock_ = dock(tr("Session / Branches"), "sessionDock", session_tree_, Qt::LeftDockWidgetArea);
    controls_dock_ = dock(tr("View"), "viewDock", controls_, Qt::LeftDockWidgetArea);
    plot_dock_ = dock(tr("Plot"), "plotDock", plot_, Qt::BottomDockWidgetArea);
    resizeDocks({plot_dock_}, {260}, Qt::Vertical);  // room for axis labels with units
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open session..."), QKeySequence::Open, this, &MainWindow::openSession);
    file->addAction(tr("Save session &as..."), QKeySequence::SaveAs, this, &MainWindow::saveSession);
    file->addAction(tr("&Export image..."), this, &MainWindow::exportImage);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, qApp, &QApplication::quit);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(tr("&Rear camera"), this, [this] { applyViewPreset(render::ViewPreset::Rear); });
    view->addAction(tr("&Three-quarter camera"), this,
                    [this] { applyViewPreset(render::ViewPreset::ThreeQuarter); });
    view->addSeparator();
    for (QDockWidget* d : {session_dock_, controls_dock_, plot_dock_}) view->addAction(d->toggleViewAction());

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Spinscape"), this, [this] {
        QMessageBox::about(this, tr("About Spinscape"),
                           tr("<b>Spinscape</b> %1<br>Nonlinear flight dynamics workstation: "
                              "equilibrium branches, stability, bifurcations and 3-D views.<br>"
                              "Rendering: VTK off-screen (OSMesa); plots: QCustomPlot.")
                               .arg(QStringLiteral("0.1.0")));
    });
}

void MainWindow::showSeries(const QString& title, const QString& x_label, const QString& y_label,
                            const std::vector<widgets::PlotSeries>& series) {
    plot_->clear();
    plot_->setTitle(title);
    plot_->setAxisLabels(x_label, y_label);
    for (const auto& s : series) plot_->addSeries(s);
}

void MainWindow::showExampleData() {
    // tau = 0.5 s and a 60 deg/s steady rate: typical fighter roll-mode figures.
    example_ = computeRollResponse(0.5, 60.0, 3.0, 121);
    widgets::PlotSeries phi{tr("phi (bank angle)"), example_.t_s, example_.phi_deg, QColor(31, 119, 180)};
    widgets::PlotSeries p{tr("p (roll rate) [deg/s]"), example_.t_s, example_.p_deg_s, QColor(214, 39, 40)};
    p.dashed = true;
    showSeries(tr("Roll response to a step aileron (tau = %1 s)").arg(example_.tau_s),
               tr("t [s]"), tr("phi [deg], p [deg/s]"), {phi, p});
    connect(plot_, &widgets::PlotPanel::clicked, this, [this](double t, double) {
        const double phi_deg = std::remainder(example_.phiAt(t), 360.0);
        controls_->setAttitudeDegrees(phi_deg, 10.0, 0.0);
        rebuildScene();
        statusBar()->showMessage(tr("t = %1 s: phi = %2 deg").arg(t, 0, 'f', 2).arg(phi_deg, 0, 'f', 1));
    });
    controls_->setAttitudeDegrees(std::remainder(example_.phiAt(0.8), 360.0), 10.0, 0.0);
    rebuildScene();
    applyViewPreset(render::ViewPreset::ThreeQuarter);
}

void MainWindow::setAttitude(const render::Attitude& a) {
    controls_->setAttitudeDegrees(a.phi_rad / kDegToRad, a.theta_rad / kDegToRad, a.psi_rad / kDegToRad);
    rebuildScene();
}

void MainWindow::rebuildScene() {
    render::AircraftSceneOptions options;
    options.attitude = controls_->attitude();
    options.show_body_axes = controls_->showBodyAxes();
    options.show_ground = controls_->showGround();
    view_->setScene(render::makeAircraftScene(options, mesh_));
}

void MainWindow::applyViewPreset(render::ViewPreset preset) {
    view_->setCamera(render::cameraForView(preset, controls_->attitude()));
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
