// The catastrophe map from the window (issue 12 item 5): the ALFLEX surface over (delta_a,
// delta_e) run through the Surface panel with "count equilibria on a grid" fills the count
// grid; its counts must equal those `spinscape map --counts` writes for the same grid, and
// the map window shows the 2-D map (every region label inside the axis rectangle, item 2)
// and the 3-D map (not blank). Screenshots: build/catastrophe-map-gui-2d.png, -3d.png.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTabWidget>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <qcustomplot.h>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"
#include "WorkstationDriver.h"
#include "gui/CatastropheMapWindow.h"
#include "gui/SurfacePanel.h"
#include "spinscape/render/ImageMetrics.h"
#include "spinscape/render/Png.h"
#include "spinscape/widgets/PlotPanel.h"
#include "spinscape/widgets/RenderView.h"

namespace {

namespace fs = std::filesystem;
using spinscape::app::MainWindow;
using namespace spinscape::testing;

constexpr int kGridW = 13, kGridH = 9;

/// The same grid through the CLI: counts[j][i] at the node (i, j), -1 where absent.
std::vector<std::vector<int>> cliCounts(bool stable) {
    const fs::path d = spinscape::testing::scratchFolder("catmap_gui");
    spinscape::testing::ProcessOptions o;
    o.timeout_s = 300;
    const auto r = runProcess({SPINSCAPE_EXE, "map", "--model", "alflex", "--free", "delta_a=-20:20", "--over",
                               "delta_e=-7:13", "--steps", "3", "--lift", "p", "--output", (d / "s.json").string(),
                               "--counts", (d / "counts.csv").string(), "--grid",
                               std::to_string(kGridW) + "x" + std::to_string(kGridH), "--threads", "1"},
                              o);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(d / "counts.csv");
    std::string line;
    std::getline(in, line);  // header: delta_a[deg],delta_e[deg],count,stable_count
    std::vector<std::vector<int>> out(kGridH, std::vector<int>(kGridW, -1));
    while (std::getline(in, line)) {
        double a = 0, e = 0;
        int c = 0, s = 0;
        if (std::sscanf(line.c_str(), "%lf,%lf,%d,%d", &a, &e, &c, &s) != 4) continue;
        const int i = static_cast<int>(std::lround((a + 20.0) / 40.0 * (kGridW - 1)));
        const int j = static_cast<int>(std::lround((e + 7.0) / 20.0 * (kGridH - 1)));
        out[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] = stable ? s : c;
    }
    fs::remove_all(d);
    return out;
}

/// The pixel rectangle QCustomPlot draws a text item in (anchor, alignment, padding).
QRectF textRect(QCPItemText* t) {
    const QPointF at = t->position->pixelPosition();
    const QFontMetricsF fm(t->font());
    const QRectF box = fm.boundingRect(t->text());
    const QMargins pad = t->padding();
    const double w = box.width() + pad.left() + pad.right(), h = box.height() + pad.top() + pad.bottom();
    const Qt::Alignment a = t->positionAlignment();
    const double x = a & Qt::AlignLeft ? at.x() : a & Qt::AlignRight ? at.x() - w : at.x() - w / 2;
    const double y = a & Qt::AlignTop ? at.y() : a & Qt::AlignBottom ? at.y() - h : at.y() - h / 2;
    return {x, y, w, h};
}

}  // namespace

TEST(CatastropheMapGui, SurfacePanelCountsEqualTheCliAndTheMapIsShown) {
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    ASSERT_TRUE(setUpContinuation(w, "alflex", "delta_a", "-20", "20"));
    ASSERT_TRUE(setUpSurface(w, "delta_e", "-7", "13", "3"));
    auto* panel = w.surfacePanel();
    typeInto(panel->gridEdit(), QString("%1x%2").arg(kGridW).arg(kGridH));
    panel->countsCheck()->setChecked(true);
    EXPECT_FALSE(panel->mapButton()->isEnabled());
    QTest::mouseClick(panel->runButton(), Qt::LeftButton);
    const int id = panel->lastRunId();
    ASSERT_GE(id, 0) << panel->errorLabel()->text().toStdString();
    auto& controller = w.studyController();
    ASSERT_TRUE(waitUntil([&] { return panel->mapButton()->isEnabled(); }, 240000));
    const auto& grid = *controller.study().result(id).counts;
    ASSERT_EQ(grid.counts.cols(), kGridW);
    ASSERT_EQ(grid.counts.rows(), kGridH);
    const auto counts = cliCounts(false), stable = cliCounts(true);
    int zero = 0;
    for (int j = 0; j < kGridH; ++j)
        for (int i = 0; i < kGridW; ++i) {
            EXPECT_EQ(grid.counts(j, i), counts[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)]) << i << "," << j;
            EXPECT_EQ(grid.stable_counts(j, i), stable[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)]) << i << "," << j;
            zero += grid.counts(j, i) == 0;
        }
    EXPECT_EQ(zero, 0);  // every control point of this map has an equilibrium
    EXPECT_GT(grid.counts.maxCoeff(), 1);  // and the fold's multiple equilibria are there

    QTest::mouseClick(panel->mapButton(), Qt::LeftButton);
    auto* map = panel->mapWindow();
    ASSERT_NE(map, nullptr);
    ASSERT_TRUE(map->isVisible());
    map->resize(1000, 750);
    QApplication::processEvents();
    QCustomPlot* plot = map->plotPanel()->plot();
    plot->replot();
    const QRect axis = plot->axisRect()->rect();
    // The legend sits beside the map (issue 12: inside the axis rect it covered a label).
    const QRect legend = plot->legend->outerRect();
    EXPECT_TRUE(plot->legend->visible());
    EXPECT_FALSE(legend.intersects(axis)) << "legend " << legend.x() << "," << legend.y() << " " << legend.width()
                                          << "x" << legend.height() << " inside the axis rect";
    EXPECT_GE(plot->legend->itemCount(), 3);
    int labels = 0;
    for (int k = 0; k < plot->itemCount(); ++k) {
        auto* t = qobject_cast<QCPItemText*>(plot->item(k));
        if (!t || !t->text().contains("eq.")) continue;
        ++labels;
        const QRectF r = textRect(t);
        EXPECT_TRUE(QRectF(axis).contains(r)) << t->text().toStdString() << " at " << r.x() << "," << r.y() << " "
                                              << r.width() << "x" << r.height() << " outside the axis rect "
                                              << axis.x() << "," << axis.y() << " " << axis.width() << "x" << axis.height();
        EXPECT_FALSE(r.intersects(QRectF(legend))) << t->text().toStdString() << ": covered by the legend";
    }
    EXPECT_GE(labels, 3);
    const QImage shot = map->plotPanel()->grab().toImage();
    shot.save(QString::fromUtf8(SPINSCAPE_BINARY_DIR "/catastrophe-map-gui-2d.png"));

    map->tabs()->setCurrentIndex(1);
    QApplication::processEvents();
    auto* view = map->renderView();
    view->renderNow();
    const QImage frame = view->currentImage();
    ASSERT_FALSE(frame.isNull());
    frame.save(QString::fromUtf8(SPINSCAPE_BINARY_DIR "/catastrophe-map-gui-3d.png"));
    const auto image = spinscape::render::readPng(SPINSCAPE_BINARY_DIR "/catastrophe-map-gui-3d.png");
    EXPECT_GE(spinscape::render::countDistinctColors(image, 500), 100) << "3-D map looks blank";
}
