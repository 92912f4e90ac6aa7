#include <gtest/gtest.h>

#include <QTest>
#include <numbers>
#include <qcustomplot.h>

#include "spinscape/render/AircraftScene.h"
#include "spinscape/render/ImageMetrics.h"
#include "spinscape/widgets/CameraController.h"
#include "spinscape/widgets/ImageConversion.h"
#include "spinscape/widgets/PlotPanel.h"
#include "spinscape/widgets/RenderView.h"

using namespace spinscape;
using spinscape::render::operator-;

TEST(ImageConversion, KeepsPixelsAndForcesOpaqueAlpha) {
    render::Image img(3, 2);
    img.pixel(2, 1)[0] = 200;
    img.pixel(2, 1)[3] = 0;  // transparent in the source
    const QImage q = widgets::toQImage(img);
    ASSERT_EQ(q.width(), 3);
    ASSERT_EQ(q.height(), 2);
    EXPECT_EQ(qRed(q.pixel(2, 1)), 200);
    EXPECT_EQ(qAlpha(q.pixel(2, 1)), 255);
    const render::Image back = widgets::fromQImage(q);
    EXPECT_EQ(back.pixel(2, 1)[0], 200);
    EXPECT_EQ(back.pixel(2, 1)[3], 255);
}

TEST(CameraController, GesturesMoveTheCameraTheDocumentedWay) {
    const widgets::CameraController c;
    render::Camera cam;
    const render::Camera start = cam;
    EXPECT_TRUE(c.drag(cam, widgets::DragMode::Orbit, 10, 0, 600));
    EXPECT_NEAR(cam.azimuth_deg, start.azimuth_deg - 10 * c.degrees_per_pixel, 1e-9);
    EXPECT_TRUE(c.drag(cam, widgets::DragMode::Orbit, 0, -10, 600));  // drag up raises the eye
    EXPECT_GT(cam.elevation_deg, start.elevation_deg);
    const double d = cam.distance_m;
    EXPECT_TRUE(c.wheel(cam, 120));
    EXPECT_NEAR(cam.distance_m, d / c.zoom_per_wheel_notch, 1e-9);
    const render::Vec3 f = cam.focal_point;
    EXPECT_TRUE(c.drag(cam, widgets::DragMode::Pan, 60, 0, 600));
    const render::Vec3 moved = cam.focal_point - f;
    EXPECT_LT(render::dot(moved, cam.screenRight()), 0);  // scene follows the pointer
    EXPECT_FALSE(c.drag(cam, widgets::DragMode::None, 5, 5, 600));
}

class RenderViewTest : public ::testing::Test {
protected:
    void SetUp() override {
        render::AircraftSceneOptions o;
        o.attitude.phi_rad = 30 * std::numbers::pi / 180;
        view.setScene(render::makeAircraftScene(o));
        view.setCamera(render::cameraForView(render::ViewPreset::ThreeQuarter, o.attitude));
        view.resize(320, 240);
        view.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
        view.renderNow();
    }
    widgets::RenderView view;
};

TEST_F(RenderViewTest, ShowsARenderedFrameOfItsSize) {
    const QImage& img = view.currentImage();
    ASSERT_FALSE(img.isNull());
    EXPECT_EQ(img.size(), view.size() * view.devicePixelRatioF());
    EXPECT_GE(render::countDistinctColors(widgets::fromQImage(img), 100), 100);
}

TEST_F(RenderViewTest, MouseDragOrbitsAndRendersReducedThenFull) {
    const double az = view.camera().azimuth_deg;
    const int frames = view.framesRendered();
    QTest::mousePress(&view, Qt::LeftButton, {}, QPoint(100, 100));
    QMouseEvent move(QEvent::MouseMove, QPointF(160, 100), view.mapToGlobal(QPointF(160, 100)),
                     Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&view, &move);
    QApplication::processEvents();  // the coalesced frame
    EXPECT_NEAR(view.camera().azimuth_deg, az - 60 * view.controller().degrees_per_pixel, 1e-9);
    EXPECT_GT(view.framesRendered(), frames);
    EXPECT_LT(view.currentImage().width(), view.width());  // reduced while dragging
    QTest::mouseRelease(&view, Qt::LeftButton, {}, QPoint(160, 100));
    QApplication::processEvents();
    EXPECT_EQ(view.currentImage().width(), static_cast<int>(view.width() * view.devicePixelRatioF()));
}

TEST_F(RenderViewTest, WheelZoomsIn) {
    const double d = view.camera().distance_m;
    QWheelEvent wheel(QPointF(50, 50), view.mapToGlobal(QPointF(50, 50)), QPoint(), QPoint(0, 120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view, &wheel);
    EXPECT_LT(view.camera().distance_m, d);
}

TEST(PlotPanel, ShowsSeriesWithUnitLabelsAndRejectsRaggedData) {
    widgets::PlotPanel panel;
    panel.setAxisLabels("t [s]", "phi [deg]");
    EXPECT_TRUE(panel.addSeries({"phi", {0, 1, 2}, {0, 10, 40}}));
    EXPECT_FALSE(panel.addSeries({"bad", {0, 1}, {0}}));
    EXPECT_EQ(panel.seriesCount(), 1);
    EXPECT_EQ(panel.xLabel(), "t [s]");
    EXPECT_DOUBLE_EQ(panel.plot()->xAxis->range().upper, 2.0);
    EXPECT_DOUBLE_EQ(panel.plot()->yAxis->range().upper, 40.0);
}
