// The animated aircraft view rendered off-screen: sky above and ground below in every camera
// mode (even where the old rear camera sat under the grid), control surfaces that visibly
// move, and golden images of the new scene (tolerance as test_baseline.cpp: RMS <= 2 levels,
// <= 1 % of pixels off by more than 32 levels).
#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "MotionTestSupport.h"
#include "RenderTestSupport.h"
#include "SpinscapeTestPaths.h"
#include "spinscape/render/AircraftMotionScene.h"
#include "spinscape/render/OffscreenRenderer.h"
#include "spinscape/render/Png.h"

using namespace spinscape::render;
using namespace spinscape::render::testing;
namespace fs = std::filesystem;

namespace {

struct MeanColor { double r = 0, g = 0, b = 0; };

MeanColor meanOfRows(const Image& im, int y0, int y1) {
    MeanColor m;
    double n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = 0; x < im.width; ++x) {
            const auto* p = im.pixel(x, y);
            m.r += p[0];
            m.g += p[1];
            m.b += p[2];
            ++n;
        }
    m.r /= n;
    m.g /= n;
    m.b /= n;
    return m;
}

void compareMotionBaseline(const std::string& name, const Image& candidate) {
    const fs::path baseline = fs::path(SPINSCAPE_BASELINE_DIR) / (name + ".png");
    fs::create_directories(SPINSCAPE_CANDIDATE_DIR);
    const fs::path candidate_path = fs::path(SPINSCAPE_CANDIDATE_DIR) / (name + ".png");
    writePng(candidate, candidate_path);  // always: a person looks at these
    if (!fs::exists(baseline)) FAIL() << "missing baseline " << baseline << "; candidate in " << candidate_path;
    const Image expected = readPng(baseline);
    ASSERT_EQ(expected.width, candidate.width);
    ASSERT_EQ(expected.height, candidate.height);
    EXPECT_LE(rmsDifference(candidate, expected), 2.0) << name << ": candidate in " << candidate_path;
    EXPECT_LE(fractionDifferent(candidate, expected, 32), 0.01) << name << ": candidate in " << candidate_path;
}

Image renderAt(const AircraftMotionView& view, double t, int w = 320, int h = 240) {
    const Camera c = view.cameraAt(t);
    return renderScene(view.sceneAt(t, c, w, h), c, w, h);
}

}  // namespace

TEST(MotionRender, SkyAboveGroundBelowInChaseAndRide) {
    for (CameraMode mode : {CameraMode::Chase, CameraMode::Ride}) {
        MotionViewOptions o;
        o.camera = mode;
        // Level flight (theta = 0, alpha = 1 deg), wings level at t = 0: the horizon runs across.
        const AircraftMotionView view(steadyRoll(60, 1, 0), shippedMesh("f16"), o);
        const Image im = renderAt(view, 0.0);
        const MeanColor top = meanOfRows(im, 0, 20), bottom = meanOfRows(im, im.height - 20, im.height);
        EXPECT_GT(top.b, top.r + 30) << toString(mode) << ": the top rows are sky blue";
        EXPECT_GT(bottom.g, bottom.b + 10) << toString(mode) << ": the bottom rows are green ground";
        EXPECT_GT(countDistinctColors(im), 40);
    }
}

TEST(MotionRender, FixedCameraKeepsTheAircraftInView) {
    // The fixed camera stays at the start and tracks the aircraft as it flies 460 m away.
    MotionViewOptions o;
    o.camera = CameraMode::Fixed;
    o.show_trail = false;
    o.vectors.velocity = o.vectors.omega = false;
    const AircraftMotionView view(steadyRoll(60, 8, 0), shippedMesh("f16"), o);
    for (double t : {0.0, 1.5, 3.0}) {
        const Camera c = view.cameraAt(t);
        const Mask m = aircraftMask(view.sceneAt(t, c), c, 320, 240);
        ASSERT_GT(m.count(), 150) << "t = " << t;
        const auto centre = m.centroid();
        EXPECT_NEAR(centre[0], 160, 40) << "t = " << t;
        EXPECT_NEAR(centre[1], 120, 40) << "t = " << t;
        if (t > 0) {
            EXPECT_NEAR(norm(c.position() - view.cameraAt(0).position()), 0.0, 1e-9);
        }
    }
}

TEST(MotionRender, CameraNeverBelowTheGround) {
    // A steep climb: the chase camera (behind and raised from the flight path) would sit far
    // below a ground 7 m under the CG; the ground must drop below it.
    const std::string csv = "t,alpha[deg],beta[deg],phi[deg],theta[deg],psi[deg]\n0,5,0,0,80,0\n";
    const AircraftMotionView view(AircraftHistory::fromCsv(spinscape::core::parseCsv(csv, "climb.csv")),
                                  shippedMesh("f16"));
    const Camera c = view.cameraAt(0);
    const Scene scene = view.sceneAt(0, c);
    const auto* ground = std::get_if<GridLayer>(&scene.find(layer_names::kGround)->content);
    ASSERT_TRUE(ground);
    EXPECT_GT(ground->center[2], c.position()[2] + 1.9);  // NED: larger z is lower
    // The camera looks up past the climbing aircraft: sky, not the ground's underside.
    const Image im = renderScene(scene, c, 320, 240);
    const MeanColor top = meanOfRows(im, 0, 20);
    EXPECT_GT(top.b, top.r + 30);
}

TEST(MotionRender, DeflectedSurfacesChangeThePicture) {
    // The same instant with and without moving surfaces: the rudder and flaperons at the
    // end of the ramp (delta_a 10 deg, delta_e -5 deg) must show.
    MotionViewOptions still, moving;
    still.move_surfaces = false;
    still.camera = moving.camera = CameraMode::Ride;
    still.show_trail = moving.show_trail = false;
    const AircraftMotionView a(steadyRoll(0, 5, 0), shippedMesh("f16"), still);
    const AircraftMotionView b(steadyRoll(0, 5, 0), shippedMesh("f16"), moving);
    const Image ia = renderAt(a, 4.0), ib = renderAt(b, 4.0);
    EXPECT_GT(differenceMask(ia, ib, 24).count(), 150);
}

TEST(MotionRender, GoldenF16ChaseRoll) {
    const AircraftMotionView view(steadyRoll(60, 8, 0), shippedMesh("f16"));
    compareMotionBaseline("motion_f16_chase_roll60_t2_320x240", renderAt(view, 2.0));
}

TEST(MotionRender, GoldenF111aFixedGravity) {
    MotionViewOptions o;
    o.camera = CameraMode::Fixed;
    o.vectors.gravity = true;
    const AircraftMotionView view(steadyRoll(-40, 12, 4), shippedMesh("f111a"), o);
    compareMotionBaseline("motion_f111a_fixed_t1_320x240", renderAt(view, 1.0));
}

TEST(MotionRender, GoldenAlflexRide) {
    MotionViewOptions o;
    o.camera = CameraMode::Ride;
    const AircraftMotionView view(steadyRoll(100, 8, 0), shippedMesh("alflex"), o);
    compareMotionBaseline("motion_alflex_ride_t3_320x240", renderAt(view, 3.0));
}

TEST(MotionRender, FramesUpdatedInPlaceMatchFreshlyBuiltOnes) {
    // The renderer moves the previous frame's actors (aircraft and surface poses, arrows,
    // trails, ground); each frame must look as if its scene had been built from nothing.
    MotionViewOptions o;
    o.vectors.gravity = true;
    const AircraftMotionView view(steadyRoll(90, 10, 3), shippedMesh("f16"), o);
    OffscreenRenderer moving, fresh;
    for (double t : {0.5, 1.3, 2.2, 3.9}) {
        const Camera c = view.cameraAt(t);
        const Scene scene = view.sceneAt(t, c);
        const Image a = moving.render(scene, c, 240, 180);
        fresh.setScene(Scene{});  // forget every actor
        const Image b = fresh.render(scene, c, 240, 180);
        // Not bit-equal: a moved actor's vertices come out of a user matrix, a fresh one's were
        // transformed on the CPU, and FXAA's edge blend turns those sub-pixel differences
        // into up to ~1 level of RMS; a wrong pose or a stale actor gives tens.
        EXPECT_LE(rmsDifference(a, b), 1.5) << "t = " << t;
        EXPECT_LE(fractionDifferent(a, b, 32), 0.001) << "t = " << t;
    }
}

namespace {
/// A spinning descent, as the F-111A's: 120 ft/s down, yawing 50 deg/s, nose 30 deg down.
AircraftHistory spinningDescent(double duration_s = 8.0) {
    std::ostringstream csv;
    csv << "t[s],V[ft/s],alpha[deg],beta[deg],p[deg/s],q[deg/s],r[deg/s],phi[deg],theta[deg],psi[deg],"
           "x[ft],y[ft],h[ft],delta_e[deg],delta_a[deg],delta_r[deg]\n";
    for (int i = 0; i <= static_cast<int>(std::lround(10 * duration_s)); ++i) {
        const double t = 0.1 * i;
        csv << t << ",200,50,2,-20,0,-50,10,-30," << std::remainder(-50 * t, 360.0) << "," << 30 * std::sin(0.9 * t)
            << "," << 30 * std::cos(0.9 * t) << "," << 10000 - 120 * t << ",-20,5,25\n";
    }
    return AircraftHistory::fromCsv(spinscape::core::parseCsv(csv.str(), "spin.csv"));
}
}  // namespace

TEST(MotionRender, FixedCameraShowsTheHorizon) {
    // The fixed camera stands still over the ground and tracks the aircraft; in level flight
    // and while the aircraft spins down 290 m, the picture keeps sky above and ground below.
    MotionViewOptions o;
    o.camera = CameraMode::Fixed;
    struct Case { const char* name; AircraftHistory history; std::vector<double> times; };
    const Case cases[] = {{"level roll", steadyRoll(60, 5, 0), {0.0, 2.0, 4.0}},
                          {"spinning descent", spinningDescent(), {0.0, 3.0, 8.0}}};
    for (const Case& k : cases) {
        const AircraftMotionView view(k.history, shippedMesh("f111a"), o);
        for (double t : k.times) {
            const Camera c = view.cameraAt(t);
            const Image im = renderAt(view, t);
            const MeanColor top = meanOfRows(im, 0, 12), bottom = meanOfRows(im, im.height - 12, im.height);
            EXPECT_GT(top.b, top.r + 30) << k.name << " t = " << t << ": sky in the top rows";
            EXPECT_GT(bottom.g, bottom.b + 10) << k.name << " t = " << t << ": ground in the bottom rows";
            const Mask m = aircraftMask(view.sceneAt(t, c), c, 320, 240);
            EXPECT_GT(m.count(), 15) << k.name << " t = " << t << ": the aircraft is in the picture";
            if (t > 0) {
                // Fixed over the ground; its height re-anchors only in the descent.
                const Vec3 moved = c.position() - view.cameraAt(0).position();
                EXPECT_NEAR(std::hypot(moved[0], moved[1]), 0.0, 1e-9) << k.name << " t = " << t;
                if (std::string(k.name) == "level roll") {
                    EXPECT_NEAR(moved[2], 0.0, 1e-9);
                }
            }
        }
    }
    const AircraftMotionView view(spinningDescent(), shippedMesh("f111a"), o);
    const Camera c = view.cameraAt(8.0);
    const auto centre = aircraftMask(view.sceneAt(8.0, c), c, 320, 240).centroid();
    // The eye has re-anchored its height: the aircraft, 290 m below the start, is near the
    // middle of the frame (before, the eye stayed up and the aircraft sat near the bottom).
    EXPECT_NEAR(centre[0], 160, 60);
    EXPECT_NEAR(centre[1], 120, 50);
    writePng(renderAt(view, 8.0), fs::path(SPINSCAPE_CANDIDATE_DIR) / "motion_fixed_spin_t8_320x240.png");
}

namespace {
/// Width and height in pixels of the mask's set pixels (0, 0 when none).
std::array<int, 2> extent(const Mask& m) {
    int x0 = m.width, x1 = -1, y0 = m.height, y1 = -1;
    for (int y = 0; y < m.height; ++y)
        for (int x = 0; x < m.width; ++x)
            if (m.on[static_cast<std::size_t>(y) * m.width + x]) {
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
            }
    return x1 < 0 ? std::array<int, 2>{0, 0} : std::array<int, 2>{x1 - x0 + 1, y1 - y0 + 1};
}
}  // namespace

TEST(MotionRender, FixedCameraKeepsTheAircraftReadableInALongSpin) {
    // At the end of the 290 m spinning descent and of a 1,450 m one (40 s), the fixed camera
    // must show the aircraft at a readable size: it stood ~1 km back before (issue 12), where
    // the F-111A was a few pixels across. Readable here: wider than a tenth of the 640 px
    // frame, and about the same extent at the end of both descents (the camera re-anchors its
    // height, so the length of the fall does not matter); the horizon stays in the picture.
    MotionViewOptions o;
    o.camera = CameraMode::Fixed;
    o.show_trail = false;
    o.vectors.velocity = o.vectors.omega = false;
    std::array<int, 2> sizes{};
    int k = 0;
    for (double duration : {8.0, 40.0}) {
        const AircraftMotionView view(spinningDescent(duration), shippedMesh("f111a"), o);
        const double t = duration;
        const Camera c = view.cameraAt(t);
        const double fall_m = view.history().at(t).position_ned_m[2] - view.history().at(0).position_ned_m[2];
        EXPECT_GT(fall_m, duration * 36.0) << "a descent of " << fall_m << " m";
        const Mask m = aircraftMask(view.sceneAt(t, c, 640, 480), c, 640, 480);
        const auto [w, h] = extent(m);
        std::cout << "fixed camera, " << fall_m << " m descent: aircraft " << w << " x " << h << " px, "
                  << m.count() << " px, camera " << norm(c.position() - view.history().at(t).position_ned_m)
                  << " m away, lens " << c.view_angle_deg << " deg\n";
        EXPECT_GT(std::max(w, h), 64) << fall_m << " m descent: the aircraft is " << w << " x " << h << " px";
        EXPECT_GT(m.count(), 1500) << fall_m << " m descent";
        const Image im = renderScene(view.sceneAt(t, c, 640, 480), c, 640, 480);
        EXPECT_GT(meanOfRows(im, 0, 20).b, meanOfRows(im, 0, 20).r + 30) << fall_m << " m: sky in the top rows";
        EXPECT_GT(meanOfRows(im, 460, 480).g, meanOfRows(im, 460, 480).b + 10) << fall_m << " m: ground at the bottom";
        writePng(im, fs::path(SPINSCAPE_CANDIDATE_DIR) /
                         ("motion_fixed_spin_end_" + std::to_string(static_cast<int>(duration)) + "s_640x480.png"));
        sizes[static_cast<std::size_t>(k++)] = std::max(w, h);
    }
    // The attitude at the two ends differs, so the silhouettes do; their extents stay alike.
    EXPECT_NEAR(static_cast<double>(sizes[1]) / sizes[0], 1.0, 0.4) << "the longer fall shows it as large";
}
