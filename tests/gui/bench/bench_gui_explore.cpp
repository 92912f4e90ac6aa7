// Exploration speed through the real widgets (issue 10 item 9): a fixed parameter edited in
// the continuation panel's table and committed (Enter) recomputes the last run on the
// worker and redraws the branch plot. Wall time from the edit to the redrawn plot.
// Targets: ALFLEX branch (delta_a in [-20, 20] deg, both directions, located special
// points) < 100 ms; F-111A wind8 elevator branch < 300 ms; and the 21-row ALFLEX equilibrium
// surface (Run in the Surface panel to the surface drawn in the 3-D view) < 250 ms.
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QCheckBox>
#include <QGroupBox>

#include "../WorkstationDriver.h"
#include "gui/SurfacePanel.h"
#include "spinscape/widgets/RenderView.h"

namespace {

using namespace spinscape::testing;
using spinscape::app::MainWindow;
namespace study = spinscape::core::study;

// Sets up and runs once, then times edit -> recompute -> redraw, alternating two values.
void recomputeOnEnter(benchmark::State& state, MainWindow& w, const QString& edited, const QString& a,
                      const QString& b) {
    auto& controller = w.studyController();
    const int id = runAndWait(w);
    if (id < 0 || controller.study().result(id).status != study::ResultStatus::Finished) {
        state.SkipWithError("the first run did not finish");
        return;
    }
    std::size_t points = 0;
    bool flip = false;
    for (auto _ : state) {
        int finished = -1;
        auto connection = QObject::connect(&controller, &spinscape::app::StudyController::runFinished, &w,
                                           [&finished](int done) { finished = done; });
        flip = !flip;
        setFixed(*w.continuationPanel(), edited, flip ? b : a);
        // runFinished comes after the plot's redraw of that result (same queued delivery).
        if (!waitUntil([&] { return finished == id; }, 30000)) state.SkipWithError("recompute timed out");
        QObject::disconnect(connection);
        points += controller.study().result(id).pointCount();
    }
    state.counters["points"] = benchmark::Counter(static_cast<double>(points), benchmark::Counter::kAvgIterations);
    state.counters["series"] = w.branchPlot()->panel()->seriesCount();
}

void BM_AlflexBranchRecompute(benchmark::State& state) {
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    setUpContinuation(w, "alflex", "delta_a", "-20", "20");
    setFixed(*w.continuationPanel(), "delta_e", "7");
    w.continuationPanel()->discoverBox()->setChecked(state.range(0) != 0);
    recomputeOnEnter(state, w, "delta_e", "7", "7.01");
}
BENCHMARK(BM_AlflexBranchRecompute)->Arg(0)->Arg(1)->ArgName("discover")->Unit(benchmark::kMillisecond)->UseRealTime();

// The edit alternates two values of a fixed parameter. Arg 0 edits the altitude h (20000 /
// 20010 ft): the branch keeps the lateral symmetry, 4.9 k points as `spinscape continue
// --model f111a --free delta_e --start trim --both --ds-max 0.5` (test_gui_cli_branch).
// Arg 1 edits delta_a (0 / 0.001 deg), last session's edit: 0.001 deg breaks the symmetry
// and that branch has 9.2 k points, so the average is 7 k.
void BM_F111AElevatorBranchRecompute(benchmark::State& state) {
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    auto* panel = w.continuationPanel();
    chooseText(panel->modelBox(), "f111a");
    chooseText(panel->freeBox(), "delta_e");  // range: the elevator's limits
    panel->discoverBox()->setChecked(false);
    panel->startBox()->setCurrentIndex(2);  // trim at the given values
    panel->advancedBox()->setChecked(true);
    chooseText(panel->scalingBox(), "display");
    typeInto(panel->dsMaxEdit(), "0.5");
    if (state.range(0) == 0)
        recomputeOnEnter(state, w, "h", "20000", "20010");
    else
        recomputeOnEnter(state, w, "delta_a", "0", "0.001");
}
BENCHMARK(BM_F111AElevatorBranchRecompute)->Arg(0)->Arg(1)->ArgName("aileron_edit")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_AlflexSurface21Rows(benchmark::State& state) {
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    setUpContinuation(w, "alflex", "delta_a", "-20", "20");
    setUpSurface(w, "delta_e", "-7", "13", "21");
    auto* panel = w.surfacePanel();
    auto& controller = w.studyController();
    std::size_t vertices = 0;
    double frame_ms = 0, last_frame_ms = 0;
    int frames_seen = 0;
    const auto frame_connection = QObject::connect(w.renderView(), &spinscape::widgets::RenderView::frameRendered, &w,
                                                   [&last_frame_ms](int, int, double ms) { last_frame_ms = ms; });
    for (auto _ : state) {
        int finished = -1;
        // MainWindow draws the surface in its own runFinished slot, connected before this one.
        auto connection = QObject::connect(&controller, &spinscape::app::StudyController::runFinished, &w,
                                           [&finished](int done) { finished = done; });
        QTest::mouseClick(panel->runButton(), Qt::LeftButton);
        const int id = panel->lastRunId();
        const bool done = id >= 0 && waitUntil([&] { return finished == id; }, 30000);
        QObject::disconnect(connection);
        if (!done || !w.showingSurface() || controller.study().result(id).status != study::ResultStatus::Finished) {
            state.SkipWithError("the surface did not finish or was not drawn");
            break;
        }
        vertices += controller.study().result(id).surface->vertices.size();
        // The view's frame of the new scene (llvmpipe, on the GUI thread's event loop) is
        // reported apart, untimed: frame_ms.
        state.PauseTiming();
        const int frames = w.renderView()->framesRendered();
        if (waitUntil([&] { return w.renderView()->framesRendered() > frames; }, 10000)) {
            frame_ms += last_frame_ms;
            ++frames_seen;
        }
        state.ResumeTiming();
    }
    QObject::disconnect(frame_connection);
    state.counters["vertices"] = benchmark::Counter(static_cast<double>(vertices), benchmark::Counter::kAvgIterations);
    if (frames_seen > 0) state.counters["frame_ms"] = frame_ms / frames_seen;
}
BENCHMARK(BM_AlflexSurface21Rows)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
