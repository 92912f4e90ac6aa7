// Movies written headless and decoded back with libavformat (issue 12, Tests): frame count,
// size, and a chosen frame against a still render of the same time. Tolerance: H.264 at CRF
// 20 and Theora at VTK's best quality are lossy; an RMS of <= 6 levels (H.264) or <= 10
// (Theora, measured 7.4) over the picture allows the codec's loss, while the frame of another
// time (0.5 s later in a 60 deg/s roll) must compare worse, so the comparison can fail.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "MotionTestSupport.h"
#include "RenderTestSupport.h"
#include "ScratchFolder.h"
#include "spinscape/core/Error.h"
#include "spinscape/render/MovieRender.h"
#include "spinscape/render/MovieWriter.h"

using namespace spinscape::render;
using namespace spinscape::render::testing;
namespace fs = std::filesystem;

namespace {

fs::path tempMovie(const std::string& name) {
    static const fs::path dir = spinscape::testing::scratchFolder("movie_test");
    return dir / name;
}

void checkRoundTrip(const std::string& file, const std::string& codec_prefix, double max_rms) {
    const AircraftMotionView view(steadyRoll(60, 8, 0), shippedMesh("f16"));
    MovieOptions o;
    o.width = 320;
    o.height = 240;
    o.fps = 10;
    o.speed = 1;
    o.end_s = 2.0;
    const fs::path path = tempMovie(file);
    const MovieResult r = renderMovie(view, o, path, sharedRenderer());
    EXPECT_EQ(r.frames, 21);
    EXPECT_EQ(r.codec.rfind(codec_prefix, 0), 0u) << r.codec;
    const int k = 13;  // t = 1.3 s
    const MovieInfo info = readMovie(path, k);
    EXPECT_EQ(info.frame_count, 21);
    EXPECT_EQ(info.width, 320);
    EXPECT_EQ(info.height, 240);
    ASSERT_FALSE(info.frame.empty());
    const double t = movieFrameTime(o, 0.0, k);
    const Camera c = view.cameraAt(t);
    const Image still = sharedRenderer().render(view.sceneAt(t, c, 320, 240), c, 320, 240);
    const double rms = rmsDifference(info.frame, still);
    EXPECT_LE(rms, max_rms) << file;
    const Camera c2 = view.cameraAt(t + 0.5);
    const Image other = sharedRenderer().render(view.sceneAt(t + 0.5, c2, 320, 240), c2, 320, 240);
    const double other_rms = rmsDifference(info.frame, other);
    EXPECT_GT(other_rms, max_rms) << "another time must compare worse than the tolerance";
    std::cout << file << ": frame " << k << " vs still RMS " << rms << " levels; vs t + 0.5 s " << other_rms << "\n";
    ::testing::Test::RecordProperty("rms_levels", std::to_string(rms));
    fs::remove(path);
}
}  // namespace

TEST(Movie, Mp4RoundTrip) { checkRoundTrip("roll.mp4", "h264", 6.0); }

TEST(Movie, OggTheoraRoundTrip) { checkRoundTrip("roll.ogv", "theora", 10.0); }

TEST(Movie, FrameTimesFollowSpeed) {
    MovieOptions o;
    o.fps = 30;
    o.speed = 2;
    EXPECT_EQ(movieFrameCount(o, 0, 10), 151);  // 10 s of run at 2x: 5 s of movie
    EXPECT_DOUBLE_EQ(movieFrameTime(o, 1.0, 30), 3.0);
}

TEST(Movie, CancelLeavesNoFile) {
    const AircraftMotionView view(steadyRoll(60, 8, 0), shippedMesh("f16"));
    MovieOptions o;
    o.width = 160;
    o.height = 120;
    o.fps = 10;
    const fs::path path = tempMovie("cancelled.mp4");
    const MovieResult r = renderMovie(view, o, path, sharedRenderer(), [](int done, int) { return done < 3; });
    EXPECT_TRUE(r.cancelled);
    EXPECT_EQ(r.frames, 3);
    EXPECT_FALSE(fs::exists(path));
}

TEST(Movie, BadOptionsAreRefusedBeforeRendering) {
    EXPECT_THROW(MovieWriter(tempMovie("odd.mp4"), 321, 240, 30), spinscape::core::InputError);
    EXPECT_THROW(MovieWriter(tempMovie("x.gif"), 320, 240, 30), spinscape::core::InputError);
    EXPECT_THROW(MovieWriter(tempMovie("x.mp4"), 320, 240, 0), spinscape::core::InputError);
    EXPECT_THROW(MovieWriter("/no/such/folder/x.mp4", 320, 240, 30), spinscape::core::InputError);
}
