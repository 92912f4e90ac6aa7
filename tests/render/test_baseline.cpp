// Comparison against committed baselines (tests/baselines/*.png).
//
// Similarity measure: RMS difference of the RGB channels over all pixels, in 8-bit levels,
// plus the fraction of pixels differing by more than 32 levels in any channel. llvmpipe is
// deterministic for one Mesa build; the tolerances (RMS <= 2, <= 1 % of pixels off) allow
// for another Mesa/LLVM version's rasterisation and anti-aliasing at edges, while a moved
// aircraft, a wrong attitude sign or a lost layer changes far more (a 5 deg roll gives ~8).
//
// A missing baseline fails the test and writes the candidate to
// <build>/render-candidates/<name>.png for a person to inspect and copy into
// tests/baselines/. A mismatch writes the candidate there too.
#include <gtest/gtest.h>

#include <filesystem>

#include "RenderTestSupport.h"
#include "spinscape/render/Png.h"
#include "SpinscapeTestPaths.h"

using namespace spinscape::render;
using namespace spinscape::render::testing;
namespace fs = std::filesystem;

namespace {

constexpr double kMaxRms = 2.0;
constexpr double kMaxFractionOff = 0.01;
constexpr int kOffLevels = 32;

void compareWithBaseline(const std::string& name, const Image& candidate) {
    const fs::path baseline = fs::path(SPINSCAPE_BASELINE_DIR) / (name + ".png");
    const fs::path out_dir = SPINSCAPE_CANDIDATE_DIR;
    fs::create_directories(out_dir);
    const fs::path candidate_path = out_dir / (name + ".png");
    if (!fs::exists(baseline)) {
        writePng(candidate, candidate_path);
        FAIL() << "missing baseline " << baseline << "; candidate written to " << candidate_path;
    }
    const Image expected = readPng(baseline);
    ASSERT_EQ(expected.width, candidate.width);
    ASSERT_EQ(expected.height, candidate.height);
    const double rms = rmsDifference(candidate, expected);
    const double off = fractionDifferent(candidate, expected, kOffLevels);
    ::testing::Test::RecordProperty("rms_levels", std::to_string(rms));
    if (rms > kMaxRms || off > kMaxFractionOff) writePng(candidate, candidate_path);
    EXPECT_LE(rms, kMaxRms) << name << ": candidate in " << candidate_path;
    EXPECT_LE(off, kMaxFractionOff) << name << ": candidate in " << candidate_path;
}

}  // namespace

TEST(Baseline, RearViewBanked30) {
    const AircraftSceneOptions o = aircraftOptions(30, 10, 0);
    compareWithBaseline("aircraft_rear_phi30_theta10_320x240",
                        renderScene(makeAircraftScene(o), cameraForView(ViewPreset::Rear, o.attitude), 320, 240));
}

TEST(Baseline, ThreeQuarterView) {
    const AircraftSceneOptions o = aircraftOptions(30, 10, 0);
    compareWithBaseline("aircraft_threequarter_phi30_theta10_320x240",
                        renderScene(makeAircraftScene(o), cameraForView(ViewPreset::ThreeQuarter, o.attitude), 320, 240));
}

TEST(Baseline, SmallRollIsDetected) {
    // The measure must be able to fail: a 5 deg change of bank exceeds the tolerance.
    const AircraftSceneOptions a = aircraftOptions(30, 10, 0), b = aircraftOptions(35, 10, 0);
    const Camera c = cameraForView(ViewPreset::Rear, a.attitude);
    const Image ia = renderScene(makeAircraftScene(a), c, 320, 240);
    const Image ib = renderScene(makeAircraftScene(b), c, 320, 240);
    EXPECT_GT(rmsDifference(ia, ib), kMaxRms);
}
