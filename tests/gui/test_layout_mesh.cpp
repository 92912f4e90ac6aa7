// The starting layout and the exploration view's aircraft (real MainWindow, offscreen):
//  - the Branches dock's legend lies outside the axis rect at the starting layout, so it
//    never covers a branch, and the plot keeps room for its labels;
//  - the 3-D view draws the chosen model's own mesh (ALFLEX, F-111A, F-16) with the camera
//    fitted to the posed mesh and its arrows: all inside the view, not from far away.
//    Screenshots: workstation-start-alflex.png, workstation-start-<model>-view.png.
#include <gtest/gtest.h>

#include <QComboBox>
#include <set>
#include <variant>
#include <filesystem>
#include <qcustomplot.h>

#include "SpinscapeTestPaths.h"
#include "WorkstationDriver.h"
#include "gui/AircraftFraming.h"
#include "gui/AircraftPose.h"
#include "gui/ViewControlsPanel.h"
#include "spinscape/render/SurfaceScene.h"
#include "spinscape/render/AircraftMesh.h"
#include "spinscape/widgets/RenderView.h"

namespace {

namespace fs = std::filesystem;
using spinscape::app::MainWindow;
using namespace spinscape::testing;

void shot(MainWindow& w, const std::string& name) {
    QApplication::processEvents();
    const fs::path path = fs::path(SPINSCAPE_BINARY_DIR) / ("workstation-start-" + name + ".png");
    EXPECT_TRUE(w.grab().save(QString::fromStdString(path.string()))) << path;
}

TEST(Layout, BranchLegendOutsideTheAxisRectAtTheStartingLayout) {
    MainWindow w;
    w.resize(1500, 950);
    w.show();
    ASSERT_TRUE(setUpContinuation(w, "alflex", "delta_a", "-20", "20"));
    ASSERT_TRUE(setFixed(*w.continuationPanel(), "delta_e", "7"));
    ASSERT_GT(runAndWait(w), 0);
    QCustomPlot* plot = w.branchPlot()->panel()->plot();
    plot->replot();
    ASSERT_TRUE(plot->legend->visible());
    const QRect legend = plot->legend->outerRect(), axes = plot->axisRect()->rect();
    EXPECT_FALSE(legend.intersects(axes)) << "legend " << legend.x() << "," << legend.y() << " " << legend.width()
                                          << "x" << legend.height() << " over the axis rect";
    EXPECT_GE(axes.height(), 100) << "the plot itself keeps room";
    // Labels inside the widget: the axis rect leaves margins for the tick labels and titles.
    EXPECT_GE(axes.left(), 30);
    EXPECT_LE(axes.bottom(), plot->height() - 30);
    EXPECT_LE(legend.right(), plot->width());
    shot(w, "alflex");
}

// Every extent point (posed mesh, arrow tips) projects inside the view at least `margin`
// pixels from its edges.
bool insideWithMargin(const spinscape::render::Camera& camera, const std::vector<spinscape::render::Vec3>& points,
                      int w, int h, double margin) {
    for (const auto& p : points) {
        const auto s = spinscape::render::projectToImage(camera, p, w, h);
        if (!(s[2] > 0) || s[0] < margin || s[0] > w - margin || s[1] < margin || s[1] > h - margin) return false;
    }
    return true;
}

TEST(Layout, TheAircraftViewFramesEachModelsOwnMesh) {
    MainWindow w;
    w.resize(1500, 950);
    w.show();
    QApplication::processEvents();
    auto* view = w.renderView();
    std::set<std::size_t> mesh_sizes;
    // ALFLEX (the panel's first model, the 6 m vehicle that was cut off at the right), the
    // F-111A and the F-16: each framed whole, with its arrows, and not from far away.
    for (const char* model : {"alflex", "f111a", "f16"}) {
        SCOPED_TRACE(model);
        ASSERT_TRUE(chooseText(w.continuationPanel()->modelBox(), model));
        QApplication::processEvents();
        const auto points = spinscape::app::aircraftExtent(view->scene());
        ASSERT_FALSE(points.empty());
        const auto mesh = spinscape::app::meshForModel(model);
        mesh_sizes.insert(mesh.mesh.points.size());
        const auto camera = view->camera();
        const int vw = view->width(), vh = view->height();
        const double margin = 0.06 * std::min(vw, vh);
        EXPECT_TRUE(insideWithMargin(camera, points, vw, vh, margin - 0.5)) << "cut off in a " << vw << "x" << vh << " view";
        auto closer = camera;
        closer.distance_m *= 0.85;
        EXPECT_FALSE(insideWithMargin(closer, points, vw, vh, margin)) << "framed from too far: fits at 0.85x the distance";
        spinscape::render::Bounds bounds;
        for (const auto& p : points) bounds.include(p);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(camera.focal_point[i], bounds.center()[i], 1e-9);
        shot(w, std::string(model) + "-view");
    }
    EXPECT_EQ(mesh_sizes.size(), 3u) << "each model draws its own mesh";
    // A new attitude (a selected roll equilibrium) is framed again; a camera the user moved
    // stays where the user put it.
    auto* controls = w.findChild<spinscape::app::ViewControlsPanel*>();
    ASSERT_NE(controls, nullptr);
    controls->setAttitudeDegrees(60, 20, 30);
    emit controls->attitudeChanged();  // as the spin boxes do
    QApplication::processEvents();
    const auto points = spinscape::app::aircraftExtent(view->scene());
    EXPECT_TRUE(insideWithMargin(view->camera(), points, view->width(), view->height(),
                                 0.06 * std::min(view->width(), view->height()) - 0.5));
    auto moved = view->camera();
    moved.orbit(20, 5);
    view->setCamera(moved);
    controls->setAttitudeDegrees(0, 0, 0);
    emit controls->attitudeChanged();
    QApplication::processEvents();
    EXPECT_EQ(view->camera().azimuth_deg, moved.azimuth_deg);
    EXPECT_EQ(view->camera().distance_m, moved.distance_m);
}

}  // namespace
