// The equilibrium surface the workstation shows is drawn straight from the computed result
// (gui/SurfaceResultScene.h), its rows computed on the machine's threads: the shown surface
// must stay what the JSON path and the serial builder gave. The ALFLEX surface over
// (delta_a, delta_e) from the Surface panel, checked number for number against
//  - figures::surfaceData(analysis::surfaceJson(...)), the path the window used before
//    (vertices, stability, triangles, eigenvalue real parts, curves, CP/BT/GH/ZH, titles);
//  - analysis::buildEquilibriumSurface run serially on the same options (every vertex's
//    state bit for bit, the triangles, the fold and Hopf curves).
#include <gtest/gtest.h>

#include "WorkstationDriver.h"
#include "figures/Figures.h"
#include "gui/SurfacePanel.h"
#include "gui/SurfacePicker.h"
#include "gui/SurfaceResultScene.h"
#include "spinscape/core/analysis/SurfaceBuilder.h"
#include "spinscape/core/analysis/SurfaceIO.h"

namespace {

namespace an = spinscape::core::analysis;
namespace render = spinscape::render;
namespace study = spinscape::core::study;
using spinscape::app::MainWindow;
using namespace spinscape::testing;

void expectSameData(const render::SurfaceSceneData& a, const render::SurfaceSceneData& b) {
    EXPECT_EQ(a.vertices, b.vertices);
    EXPECT_EQ(a.stability, b.stability);
    EXPECT_EQ(a.triangles, b.triangles);
    EXPECT_EQ(a.real_parts, b.real_parts);
    ASSERT_EQ(a.curves.size(), b.curves.size());
    for (std::size_t i = 0; i < a.curves.size(); ++i) {
        EXPECT_EQ(a.curves[i].type, b.curves[i].type) << i;
        EXPECT_EQ(a.curves[i].points, b.curves[i].points) << i;
    }
    ASSERT_EQ(a.special_points.size(), b.special_points.size());
    for (std::size_t i = 0; i < a.special_points.size(); ++i) {
        EXPECT_EQ(a.special_points[i].type, b.special_points[i].type) << i;
        EXPECT_EQ(a.special_points[i].at, b.special_points[i].at) << i;
    }
    EXPECT_EQ(a.axis_labels, b.axis_labels);
}

TEST(SurfaceScene, ShownSurfaceEqualsTheJsonPathAndTheSerialBuilder) {
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    ASSERT_TRUE(setUpContinuation(w, "alflex", "delta_a", "-20", "20"));
    ASSERT_TRUE(setUpSurface(w, "delta_e", "-7", "13", "11"));
    auto& controller = w.studyController();
    const int id = runSurfaceAndWait(w);
    ASSERT_GE(id, 0);
    const study::Computation& c = *controller.study().find(id);
    const an::EquilibriumSurface& shown = *controller.study().result(id).surface;
    ASSERT_EQ(shown.parameter2_values.size(), 11u);
    ASSERT_GT(shown.vertices.size(), 500u);
    ASSERT_FALSE(shown.fold_curves.empty());

    const render::SurfaceSceneData direct = spinscape::app::surfaceSceneData(*c.system, shown);
    ASSERT_EQ(direct.real_parts.size(), direct.vertices.size()) << "every vertex carries its eigenvalues";
    expectSameData(direct, spinscape::app::figures::surfaceData(an::surfaceJson(*c.system, shown), "surface"));

    // The rows on threads give the serial builder's surface, number for number.
    const an::EquilibriumSurface serial = an::buildEquilibriumSurface(c.system, c.surface);
    ASSERT_EQ(serial.vertices.size(), shown.vertices.size());
    for (std::size_t i = 0; i < serial.vertices.size(); ++i) {
        ASSERT_EQ(serial.vertices[i].row, shown.vertices[i].row) << i;
        ASSERT_EQ(serial.vertices[i].state, shown.vertices[i].state) << i;
        ASSERT_EQ(serial.vertices[i].parameter1, shown.vertices[i].parameter1) << i;
    }
    EXPECT_EQ(serial.triangles, shown.triangles);
    EXPECT_EQ(serial.branch_row, shown.branch_row);
    ASSERT_EQ(serial.fold_curves.size(), shown.fold_curves.size());
    for (std::size_t i = 0; i < serial.fold_curves.size(); ++i) {
        ASSERT_EQ(serial.fold_curves[i].points.size(), shown.fold_curves[i].points.size()) << i;
        for (std::size_t k = 0; k < serial.fold_curves[i].points.size(); ++k)
            EXPECT_EQ(serial.fold_curves[i].points[k].state, shown.fold_curves[i].points[k].state) << i << "/" << k;
    }
}

}  // namespace
