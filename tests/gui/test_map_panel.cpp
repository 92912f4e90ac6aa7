// The Map panel driven through its widgets (real MainWindow, offscreen): the cusp
// x' = -(x^3 + a x + b) over b in [-1, 1] (the Continuation panel's free parameter) and
// a in [-2, 1]: every node's equilibrium count and stable count equal what
// `spinscape map --counts` writes for the same grid; the map has one- and three-equilibrium
// regions and the fold curve is drawn over it. A large map is cancelled mid-run: it stops
// within 1 s, keeps the rows counted so far and says "cancelled".
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"
#include "WorkstationDriver.h"
#include "gui/MapPanel.h"

namespace {

namespace fs = std::filesystem;
namespace study = spinscape::core::study;
using spinscape::app::MainWindow;
using spinscape::app::MapPanel;
using namespace spinscape::testing;

struct Node {
    int count, stable;
};

// The CLI's counts CSV (b, a, count, stable_count; rows of a, b fastest).
std::vector<Node> cliCounts() {
    const fs::path surface = spinscape::testing::scratchFile("map_cli.json");
    const fs::path counts = spinscape::testing::scratchFile("map_cli.csv");
    const auto r = runProcess({SPINSCAPE_EXE, "map", "--model", "cusp", "--free", "b=-1:1", "--over", "a=-2:1",
                               "--steps", "11", "--lift", "x", "--grid", "21x15", "--starts", "16", "--threads", "1",
                               "--output", surface.string(), "--counts", counts.string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(counts);
    std::string line;
    std::getline(in, line);  // header
    std::vector<Node> nodes;
    while (std::getline(in, line)) {
        std::stringstream s(line);
        std::string b, a, n, st;
        std::getline(s, b, ',');
        std::getline(s, a, ',');
        std::getline(s, n, ',');
        std::getline(s, st, ',');
        nodes.push_back({std::stoi(n), std::stoi(st)});
    }
    fs::remove(surface);
    fs::remove(counts);
    return nodes;
}

int runMap(MainWindow& w, int timeout_ms = 60000) {
    MapPanel* panel = w.mapPanel();
    const int before = panel->lastRunId();
    QTest::mouseClick(panel->runButton(), Qt::LeftButton);
    const int id = panel->lastRunId();
    if (id == before) return -1;
    const bool done = waitUntil([&] { return !w.studyController().busy(); }, timeout_ms);
    QApplication::processEvents();
    return done ? id : -1;
}

void setUpCusp(MainWindow& w, const QString& grid) {
    ASSERT_TRUE(setUpContinuation(w, "cusp", "b", "-1", "1"));
    MapPanel* panel = w.mapPanel();
    ASSERT_TRUE(chooseText(panel->secondParameter(), "a"));
    typeInto(panel->minEdit(), "-2");
    typeInto(panel->maxEdit(), "1");
    typeInto(panel->gridEdit(), grid);
    typeInto(panel->startsEdit(), "16");
    typeInto(panel->rowsEdit(), "11");
}

TEST(MapPanel, CuspCountsEqualTheCli) {
    MainWindow w;
    w.resize(1500, 950);
    w.show();
    setUpCusp(w, "21x15");
    MapPanel* panel = w.mapPanel();
    // A grid the CLI refuses is refused with its reason.
    typeInto(panel->gridEdit(), "1x15");
    QTest::mouseClick(panel->runButton(), Qt::LeftButton);
    EXPECT_TRUE(panel->errorLabel()->text().contains("count grid")) << panel->errorLabel()->text().toStdString();
    typeInto(panel->gridEdit(), "21x15");

    const int id = runMap(w);
    ASSERT_GT(id, 0) << panel->errorLabel()->text().toStdString();
    const auto& r = w.studyController().study().result(id);
    ASSERT_EQ(r.status, study::ResultStatus::Finished) << r.message;
    ASSERT_TRUE(r.map.has_value());
    const auto& g = r.map->grid;
    ASSERT_EQ(g.counts.cols(), 21);
    ASSERT_EQ(g.counts.rows(), 15);
    const std::vector<Node> cli = cliCounts();
    ASSERT_EQ(cli.size(), 21u * 15u);
    std::set<int> seen;
    for (Eigen::Index j = 0; j < g.counts.rows(); ++j)
        for (Eigen::Index i = 0; i < g.counts.cols(); ++i) {
            const Node& n = cli[static_cast<std::size_t>(j * g.counts.cols() + i)];
            EXPECT_EQ(g.counts(j, i), n.count) << "node " << i << "," << j;
            EXPECT_EQ(g.stable_counts(j, i), n.stable) << "node " << i << "," << j;
            seen.insert(g.counts(j, i));
        }
    EXPECT_TRUE(seen.count(1) && seen.count(3)) << "the cusp has one- and three-equilibrium regions";
    // The fold curve of the surface lies over the map, drawn in the map dock.
    bool fold = false;
    for (const auto& c : r.map->curves) fold = fold || c.type == spinscape::core::continuation::SpecialPointType::LP;
    EXPECT_TRUE(fold);
    EXPECT_GE(panel->mapPlot()->plot()->plottableCount(), 2);  // the colour map and a curve
    const fs::path shot = fs::path(SPINSCAPE_BINARY_DIR) / "workstation-map.png";
    EXPECT_TRUE(w.grab().save(QString::fromStdString(shot.string())));
}

TEST(MapPanel, CancelStopsAMapWithinASecond) {
    MainWindow w;
    w.resize(1500, 950);
    w.show();
    setUpCusp(w, "301x301");
    MapPanel* panel = w.mapPanel();
    auto& controller = w.studyController();
    QTest::mouseClick(panel->runButton(), Qt::LeftButton);
    const int id = panel->lastRunId();
    ASSERT_GT(id, 0) << panel->errorLabel()->text().toStdString();
    // Wait for the first rows, then press the status bar's Cancel.
    ASSERT_TRUE(waitUntil([&] { return controller.study().result(id).progress > 0; }, 30000));
    QElapsedTimer t;
    t.start();
    QTest::mouseClick(w.cancelButton(), Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return !controller.busy(); }, 5000));
    EXPECT_LT(t.elapsed(), 1000);
    const auto& r = controller.study().result(id);
    EXPECT_EQ(r.status, study::ResultStatus::Cancelled);
    ASSERT_TRUE(r.map.has_value());
    EXPECT_GE(r.map->grid.counts(0, 0), 1);                      // the first row was counted
    EXPECT_EQ(r.map->grid.counts(r.map->grid.counts.rows() - 1, 0), -1);  // the last was not
}

}  // namespace
