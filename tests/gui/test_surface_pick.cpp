// Picking on the equilibrium surface in the 3-D view (issue 10 item 8, issue 12 item 5):
// the ALFLEX surface over (delta_a, delta_e) computed through the Surface panel; a click at
// a vertex's screen position selects that vertex's equilibrium (the shared Selection, so
// the inspector and plots follow) and puts the marker there; the marked view is saved.
#include <gtest/gtest.h>

#include <filesystem>

#include "SpinscapeTestPaths.h"
#include "WorkstationDriver.h"
#include "gui/Selection.h"
#include "gui/SurfacePanel.h"
#include "gui/SurfacePicker.h"
#include "spinscape/render/Png.h"
#include "spinscape/widgets/RenderView.h"

namespace {

namespace fs = std::filesystem;
namespace study = spinscape::core::study;
namespace render = spinscape::render;
using spinscape::app::MainWindow;
using namespace spinscape::testing;

}  // namespace

TEST(SurfacePick, ClickOnTheSurfaceSelectsThatEquilibriumAndMarksIt) {
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    ASSERT_TRUE(setUpContinuation(w, "alflex", "delta_a", "-20", "20"));
    ASSERT_TRUE(setUpSurface(w, "delta_e", "-7", "13", "11"));
    auto& controller = w.studyController();
    const int id = runSurfaceAndWait(w);
    ASSERT_GE(id, 0);
    const auto& surface = *controller.study().result(id).surface;
    auto* view = w.renderView();
    view->renderNow();
    // A vertex in the middle of the stable rolling sheet (largest p), where no other sheet
    // is drawn nearer the camera at that pixel.
    std::size_t target = 0;
    for (std::size_t i = 0; i < surface.vertices.size(); ++i)
        if (surface.lifted(i) > surface.lifted(target) && surface.vertices[i].row == 5) target = i;
    const render::SurfaceSceneData data = [&] {
        render::SurfaceSceneData d;
        for (const auto& v : surface.vertices) {
            const auto& s = *controller.study().find(id)->system;
            d.vertices.push_back({s.parameters()[static_cast<std::size_t>(surface.parameter1)].toDisplay(v.parameter1),
                                  s.parameters()[static_cast<std::size_t>(surface.parameter2)].toDisplay(v.parameter2),
                                  s.states()[static_cast<std::size_t>(surface.lifted_state)].toDisplay(v.state[surface.lifted_state])});
        }
        for (const auto& c : surface.fold_curves) {
            render::SurfaceSceneData::Curve curve;
            const auto& s = *controller.study().find(id)->system;
            for (const auto& q : c.points)
                curve.points.push_back({s.parameters()[static_cast<std::size_t>(surface.parameter1)].toDisplay(q.parameter1),
                                        s.parameters()[static_cast<std::size_t>(surface.parameter2)].toDisplay(q.parameter2),
                                        s.states()[static_cast<std::size_t>(surface.lifted_state)].toDisplay(q.state[surface.lifted_state])});
            curve.type = "LP";
            d.curves.push_back(curve);
        }
        return d;
    }();
    const render::SurfaceBox box = render::fitSurfaceBox(data);
    const render::Vec3 at = render::projectToImage(view->camera(), box.toWorld(data.vertices[target]), view->width(), view->height());
    ASSERT_GT(at[0], 0);
    ASSERT_LT(at[0], view->width());
    ASSERT_GT(at[1], 0);
    ASSERT_LT(at[1], view->height());
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, QPoint(static_cast<int>(std::lround(at[0])), static_cast<int>(std::lround(at[1]))));
    QApplication::processEvents();
    const auto& ref = w.selection().current();
    EXPECT_EQ(ref.computation, id);
    ASSERT_GE(ref.branch, 0);
    // The selected equilibrium is drawn within a few pixels of the click (the target or a
    // neighbour of it on the same sheet).
    const auto v = spinscape::app::resolvePoint(controller.study(), ref);
    ASSERT_TRUE(v.has_value());
    const auto& sys = *controller.study().find(id)->system;
    const render::Vec3 picked{sys.parameters()[static_cast<std::size_t>(surface.parameter1)].toDisplay(v->parameters[surface.parameter1]),
                              sys.parameters()[static_cast<std::size_t>(surface.parameter2)].toDisplay(v->parameters[surface.parameter2]),
                              sys.states()[static_cast<std::size_t>(surface.lifted_state)].toDisplay(v->state[surface.lifted_state])};
    const render::Vec3 shown = render::projectToImage(view->camera(), box.toWorld(picked), view->width(), view->height());
    EXPECT_LE(std::hypot(shown[0] - at[0], shown[1] - at[1]), 12.0);
    EXPECT_NEAR(picked[2], data.vertices[target][2], 0.2 * (box.hi[2] - box.lo[2]));  // the same sheet
    // The view still shows the surface, now with the marker at the selected point.
    EXPECT_TRUE(w.showingSurface());
    ASSERT_NE(view->scene().find("marker"), nullptr);
    ASSERT_TRUE(w.surfacePicker()->marker().has_value());
    EXPECT_NEAR((*w.surfacePicker()->marker())[0], picked[0], 1e-9);
    view->renderNow();
    const fs::path png = fs::path(SPINSCAPE_BINARY_DIR) / "workstation-surface-picked.png";
    EXPECT_TRUE(view->currentImage().save(QString::fromStdString(png.string())));
}

// Back from the surface to the aircraft: a point of a branch off the shown surface
// puts the aircraft back with the camera it had, framed for that point's attitude - not the
// surface's camera, which left the aircraft a speck or out of the frame.
TEST(SurfacePick, LeavingTheSurfaceGivesTheAircraftItsCameraBack) {
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    ASSERT_TRUE(setUpContinuation(w, "alflex", "delta_a", "-20", "20"));
    // At the default delta_e = 3 deg: off the surface's rows (-7 to 1 deg), so its points
    // leave the surface.
    const int branch_id = runAndWait(w);
    ASSERT_GT(branch_id, 0);
    const spinscape::app::PointRef first{branch_id, 0, false, 20, -1}, second{branch_id, 0, false, 40, -1};
    ASSERT_TRUE(clickPoint(w, first));
    ASSERT_EQ(w.selection().current(), first);
    auto* view = w.renderView();
    const render::Camera aircraft = view->camera();

    ASSERT_TRUE(setUpSurface(w, "delta_e", "-7", "1", "5"));
    ASSERT_GE(runSurfaceAndWait(w), 0);
    ASSERT_NE(view->camera().distance_m, aircraft.distance_m) << "the surface is framed on its own";

    ASSERT_TRUE(clickPoint(w, second));
    ASSERT_EQ(w.selection().current(), second);

    EXPECT_FALSE(w.showingSurface());
    ASSERT_TRUE(clickPoint(w, first));
    ASSERT_EQ(w.selection().current(), first);
    const render::Camera back = view->camera();
    EXPECT_EQ(back.focal_point, aircraft.focal_point);
    EXPECT_EQ(back.distance_m, aircraft.distance_m);
    EXPECT_EQ(back.azimuth_deg, aircraft.azimuth_deg);
    EXPECT_EQ(back.elevation_deg, aircraft.elevation_deg);
}
