// Limit cycles in the workstation (issue 13, item 5), driven as a user drives it: the ALFLEX
// branch at delta_e = 7 deg, its Hopf point clicked in the branch plot, "Continue limit
// cycle" in the inspector with the cycle dock's options; the family is drawn in the branch
// plot (max and min of p) and equals what `spinscape cycles` writes for the same options;
// a click on an orbit draws it in the phase plane and puts the aircraft on it.
#include <gtest/gtest.h>

#include <QLabel>
#include <QPushButton>
#include <QLineEdit>
#include <QSpinBox>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"
#include "WorkstationDriver.h"
#include "gui/CycleDock.h"
#include "gui/InspectorDock.h"
#include "gui/PlaybackCursor.h"
#include "gui/PlaybackDock.h"
#include "spinscape/core/cycles/CollocationBasis.h"
#include "spinscape/render/AircraftMotionScene.h"
#include "spinscape/core/cycles/CycleFamily.h"

namespace {

namespace fs = std::filesystem;
namespace cont = spinscape::core::continuation;
namespace cyc = spinscape::core::cycles;
namespace study = spinscape::core::study;
using spinscape::app::MainWindow;
using spinscape::app::PointRef;
using namespace spinscape::testing;

void screenshot(MainWindow& w, const std::string& name) {
    QApplication::processEvents();
    const fs::path path = fs::path(SPINSCAPE_BINARY_DIR) / ("workstation-cycles-" + name + ".png");
    EXPECT_TRUE(w.grab().save(QString::fromStdString(path.string()))) << path;
}

// The converged HB nearest to delta_a = +2.163 deg (the rolling branch's, docs/cycles.md).
PointRef rollingHopfPoint(const study::Study& s, int id) {
    const auto& r = s.result(id);
    PointRef best;
    double best_d = 1e9;
    for (std::size_t b = 0; b < r.branches.size(); ++b)
        for (std::size_t k = 0; k < r.branches[b].special_points.size(); ++k) {
            const auto& sp = r.branches[b].special_points[k];
            if (sp.type != cont::SpecialPointType::HB || !sp.converged) continue;
            const double d =
                std::abs(sp.parameters[r.branches[b].free_parameter] * spinscape::core::kDegPerRad - 2.163);
            if (d < best_d) {
                best_d = d;
                best = {id, static_cast<int>(b), false, static_cast<int>(sp.bracket_indices[0]), static_cast<int>(k)};
            }
        }
    return best;
}

// `spinscape continue` + `spinscape cycles --from ...#HB,delta_a=2.163` with the same options.
nlohmann::json cliFamily(int max_steps) {
    const fs::path branch = spinscape::testing::scratchFile("wsc_branch.json");
    const fs::path cycles = spinscape::testing::scratchFile("wsc_cycles.json");
    auto r = runProcess({SPINSCAPE_EXE, "continue", "--model", "alflex", "--free", "delta_a=-20:20", "--set",
                         "delta_e=7", "--start", "trivial", "--both", "--discover", "--special", branch.string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    r = runProcess({SPINSCAPE_EXE, "cycles", "--from", branch.string() + "#HB,delta_a=2.163", "--free",
                    "delta_a=-20:20", "--ntst", "60", "--ncol", "4", "--ds", "0.5", "--ds-max", "5",
                    "--max-steps", std::to_string(max_steps), "--no-orbits", "--special", cycles.string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(cycles);
    nlohmann::json j = nlohmann::json::parse(in);
    fs::remove(branch);
    fs::remove(cycles);
    return j.at("families").at(0);
}

TEST(WorkstationCycles, ContinueLimitCycleFromTheHopfPointAsTheCli) {
    MainWindow w;
    w.resize(1500, 950);
    w.show();
    auto& controller = w.studyController();
    ASSERT_TRUE(setUpContinuation(w, "alflex", "delta_a", "-20", "20"));
    ASSERT_TRUE(setFixed(*w.continuationPanel(), "delta_e", "7"));
    const int id = runAndWait(w);
    ASSERT_GT(id, 0);
    ASSERT_TRUE(w.branchPlot()->setAxes("delta_a", "p"));
    const PointRef hb = rollingHopfPoint(controller.study(), id);
    ASSERT_GE(hb.special, 0);
    ASSERT_TRUE(clickPoint(w, hb));
    ASSERT_EQ(w.selection().current(), hb);
    auto* inspector = w.inspector();
    ASSERT_TRUE(inspector->cycleButton()->isEnabled());

    // The cycle dock's options, as typed; then the inspector's action.
    auto* dock = w.cycleDock();
    const int max_steps = 40;
    dock->ntst()->setValue(60);
    dock->ncol()->setValue(4);
    typeInto(dock->ds(), "0.5");
    typeInto(dock->dsMax(), "5");
    dock->maxSteps()->setValue(max_steps);
    const int series_before = w.branchPlot()->panel()->seriesCount();
    const std::vector<int> before = controller.study().ids();
    QTest::mouseClick(inspector->cycleButton(), Qt::LeftButton);
    const std::vector<int> after = controller.study().ids();
    ASSERT_EQ(after.size(), before.size() + 1) << "no computation submitted";
    const int cid = after.back();
    ASSERT_TRUE(waitUntil([&] {
        const auto st = controller.study().result(cid).status;
        return !controller.busy() && st != study::ResultStatus::Queued && st != study::ResultStatus::Running;
    }, 120000));
    QApplication::processEvents();
    const study::Result& r = controller.study().result(cid);
    ASSERT_EQ(r.status, study::ResultStatus::Finished) << r.message;
    ASSERT_EQ(r.cycle_families.size(), 1u);
    const cyc::CycleFamily& f = r.cycle_families[0];
    ASSERT_GE(f.orbits.size(), 10u);
    EXPECT_EQ(controller.study().find(cid)->provenance.special_label, "HB");
    EXPECT_GT(w.branchPlot()->panel()->seriesCount(), series_before + 2);  // max, min, markers
    screenshot(w, "1-family");

    // The same family from the command line, orbit by orbit (the GUI and the CLI share
    // core/study's executor; the start point comes from the CLI's JSON, 17 digits).
    const nlohmann::json cli = cliFamily(max_steps);
    const auto& orbits = cli.at("orbits");
    ASSERT_EQ(orbits.size(), f.orbits.size());
    const auto& p = f.orbits[1];
    const Eigen::Index ip = w.studyController().study().find(cid)->system->requireStateIndex("p");
    EXPECT_NEAR(orbits[1].at("period").get<double>(), p.period(), 1e-9);
    EXPECT_NEAR(orbits[1].at("amplitude_scaled").get<double>(), p.amplitude, 1e-9);
    const double pmax = orbits[1].at("state_max").at("p[deg/s]").get<double>();
    EXPECT_NEAR(pmax, p.state_max[ip] * spinscape::core::kDegPerRad, 1e-7);
    for (std::size_t i = 0; i < f.orbits.size(); ++i) {
        EXPECT_NEAR(orbits[i].at("period").get<double>(), f.orbits[i].period(), 1e-9) << "orbit " << i;
        EXPECT_NEAR(orbits[i].at("parameter").get<double>(), f.orbits[i].parameter(), 1e-9) << "orbit " << i;
        EXPECT_EQ(orbits[i].at("stability").at("label").get<std::string>(), f.orbits[i].stability.label);
    }
    int lpc = 0;
    for (const auto& sp : f.special_points) lpc += sp.type == cyc::CycleEventType::LPC;
    EXPECT_GE(lpc, 1) << "the family to its fold";

    // Click an orbit's max of p where it is drawn: the phase plane shows it.
    const std::size_t k = f.orbits.size() / 2;
    const auto& ok = f.orbits[k];
    const QPointF px = w.branchPlot()->panel()->pixelOf(ok.parameter() * spinscape::core::kDegPerRad,
                                                        ok.state_max[ip] * spinscape::core::kDegPerRad);
    QTest::mouseClick(w.branchPlot()->panel()->plot(), Qt::LeftButton, Qt::NoModifier, px.toPoint());
    QApplication::processEvents();
    EXPECT_TRUE(dock->info()->text().contains(QStringLiteral("orbit %1 of").arg(k)))
        << dock->info()->text().toStdString();
    EXPECT_GE(dock->panel()->seriesCount(), 1);  // the orbit (and the ring at the aircraft)
    screenshot(w, "2-orbit");

    // "Animate": one period of the orbit, looped, in the Playback dock (issue 12's controls).
    auto* playback = w.playback();
    ASSERT_TRUE(dock->animateButton()->isEnabled());
    QTest::mouseClick(dock->animateButton(), Qt::LeftButton);
    QApplication::processEvents();
    ASSERT_TRUE(playback->hasRun());
    EXPECT_EQ(playback->run(), -1);  // a history of its own, not a study run
    EXPECT_TRUE(playback->playing());
    const auto& history = playback->motion()->history();
    EXPECT_NEAR(history.startTime(), 0.0, 1e-12);
    EXPECT_NEAR(history.endTime(), ok.period(), 1e-9);
    // Its samples are the orbit: p at every 10th sample equals the collocation polynomial.
    const cyc::CollocationBasis basis(ok.orbit.ncol());
    const auto& samples = history.samples();
    ASSERT_GT(samples.size(), 30u);
    for (std::size_t i = 0; i < samples.size(); i += 10) {
        const double s = samples[i].t_s / ok.period();
        const spinscape::core::Vector u = ok.orbit.at(basis, i + 1 == samples.size() ? 0.0 : s);
        EXPECT_NEAR(samples[i].omega_body_radps[0], u[ip], 1e-12) << i;
    }
    // It closes: the last sample is the first.
    EXPECT_NEAR(samples.back().omega_body_radps[0], samples.front().omega_body_radps[0], 1e-12);
    // The orbit's p range is what the history goes through.
    double pmin = 1e9, pmax2 = -1e9;
    for (const auto& smp : samples) {
        pmin = std::min(pmin, smp.omega_body_radps[0]);
        pmax2 = std::max(pmax2, smp.omega_body_radps[0]);
    }
    EXPECT_NEAR(pmax2, ok.state_max[ip], 1e-3 * (ok.state_max[ip] - ok.state_min[ip]));
    EXPECT_NEAR(pmin, ok.state_min[ip], 1e-3 * (ok.state_max[ip] - ok.state_min[ip]));

    // Speed 10x and loop: the playback time wraps past T back to the start.
    // (Start just before the end: on a loaded machine a 3-D frame can take seconds.)
    playback->setSpeed(10.0);
    playback->setTime(ok.period() - 0.02);
    double last = playback->time(), highest = last;
    bool wrapped = false;
    const bool seen = waitUntil([&] {
        const double t = playback->time();
        wrapped = wrapped || t < last - 1e-9;
        last = t;
        highest = std::max(highest, t);
        return wrapped;
    }, 30000);
    EXPECT_TRUE(seen) << "no wrap at the period's end: t = " << last << ", highest " << highest << " of T "
                      << ok.period() << ", playing " << playback->playing();
    EXPECT_TRUE(playback->playing());
    // The time cursor: it follows playback, and dragging it moves playback (and the marker).
    playback->pause();
    playback->setTime(0.5 * ok.period());
    EXPECT_NEAR(playback->cursor()->time(), 0.5 * ok.period(), 1e-12);
    emit playback->cursor()->dragged(0.25 * ok.period());
    QApplication::processEvents();
    EXPECT_NEAR(playback->time(), 0.25 * ok.period(), 1e-12);
    EXPECT_FALSE(playback->playing());
    playback->setTime(2.0 * ok.period());  // clamped to the one period
    EXPECT_NEAR(playback->time(), ok.period(), 1e-9);
    screenshot(w, "3-animate");
}

}  // namespace
