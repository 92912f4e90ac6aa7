// Headless renders of the aircraft scene, asserting properties that do not depend on exact
// pixels: not blank, aircraft at the centre, rear-view mirror symmetry at zero bank and its
// loss (with the right sign) when banked.
#include <gtest/gtest.h>

#include <cstdlib>

#include "RenderTestSupport.h"

using namespace spinscape::render;
using namespace spinscape::render::testing;

namespace {
constexpr int kW = 400;
constexpr int kH = 300;
// Mirror IoU of the rear silhouette (aircraft alone against the sky). At phi = 0 the scene
// is symmetric up to rasterisation and anti-aliasing at the edges: measured 0.992 on
// llvmpipe (Mesa 22.3) at 400x300; 0.97 leaves room for another rasteriser. At phi = +-30
// the wings tilt and the mirror overlaps mostly the fuselage: measured 0.29; 0.85 is far
// from both.
constexpr double kSymmetricIoU = 0.97;
constexpr double kBankedIoUMax = 0.85;
}  // namespace

TEST(AircraftRender, RunsWithoutADisplay) {
    const char* display = std::getenv("DISPLAY");
    EXPECT_TRUE(display == nullptr || *display == '\0')
        << "render tests must run headless; ctest unsets DISPLAY";
    const Image image = renderScene(makeAircraftScene(aircraftOptions(30, 10, 0)),
                                    cameraForView(ViewPreset::ThreeQuarter, {}), kW, kH);
    EXPECT_EQ(image.width, kW);
    EXPECT_EQ(image.height, kH);
    EXPECT_GE(countDistinctColors(image, 200), 200) << "image is (nearly) uniform";
}

TEST(AircraftRender, AircraftOccupiesTheCentre) {
    for (ViewPreset view : {ViewPreset::ThreeQuarter, ViewPreset::Rear}) {
        const AircraftSceneOptions o = aircraftOptions(20, 5, 0);
        const Mask mask = aircraftMask(makeAircraftScene(o), cameraForView(view, o.attitude), kW, kH);
        const double fraction = static_cast<double>(mask.count()) / (kW * kH);
        EXPECT_GT(fraction, 0.02) << toString(view);
        EXPECT_LT(fraction, 0.6) << toString(view);
        EXPECT_TRUE(mask.on[static_cast<size_t>(kH / 2) * kW + kW / 2]) << "centre pixel, " << toString(view);
        const auto c = mask.centroid();
        EXPECT_NEAR(c[0], kW / 2.0, 0.12 * kW) << toString(view);
        EXPECT_NEAR(c[1], kH / 2.0, 0.12 * kH) << toString(view);
    }
}

TEST(AircraftRender, RearSilhouetteIsMirrorSymmetricAtZeroBank) {
    for (double theta : {0.0, 10.0}) {
        const Scene scene = aircraftOnlyScene(0, theta, 20);
        const Mask mask = aircraftMask(scene, cameraForView(ViewPreset::Rear, {0, theta * kDeg, 20 * kDeg}), kW, kH);
        const double iou = intersectionOverUnion(mask, mask.mirroredLeftRight());
        EXPECT_GT(iou, kSymmetricIoU) << "theta " << theta;
        RecordProperty("iou_theta_" + std::to_string(static_cast<int>(theta)), std::to_string(iou));
    }
}

TEST(AircraftRender, RearSilhouetteIsAsymmetricWhenBankedAndTiltsTheRightWay) {
    auto halves = [](const Mask& m) {
        // Mean image row of the silhouette in the left and right halves (rows grow downwards).
        double sum[2] = {0, 0}, n[2] = {0, 0};
        for (int y = 0; y < m.height; ++y)
            for (int x = 0; x < m.width; ++x)
                if (m.on[static_cast<size_t>(y) * m.width + x]) {
                    const int side = x < m.width / 2 ? 0 : 1;
                    sum[side] += y;
                    n[side] += 1;
                }
        return std::pair{sum[0] / n[0], sum[1] / n[1]};
    };
    for (double phi : {30.0, -30.0}) {
        const Attitude a{phi * kDeg, 10 * kDeg, 0};
        const Mask mask = aircraftMask(aircraftOnlyScene(phi, 10, 0), cameraForView(ViewPreset::Rear, a), kW, kH);
        const double iou = intersectionOverUnion(mask, mask.mirroredLeftRight());
        EXPECT_LT(iou, kBankedIoUMax) << phi;
        RecordProperty("iou_phi_" + std::to_string(static_cast<int>(phi)), std::to_string(iou));
        const auto [left_row, right_row] = halves(mask);
        // From behind, the right wing is on the image's right; phi > 0 puts it down.
        if (phi > 0)
            EXPECT_GT(right_row, left_row + 3);
        else
            EXPECT_LT(right_row, left_row - 3);
    }
}

TEST(AircraftRender, RendererReusesItsWindowAcrossSizes) {
    OffscreenRenderer& r = sharedRenderer();
    r.setScene(makeAircraftScene(aircraftOptions(0, 0, 0)));
    const Camera c = cameraForView(ViewPreset::ThreeQuarter, {});
    const Image small = r.render(c, 200, 150);
    const Image large = r.render(c, 640, 480);
    const Image again = r.render(c, 200, 150);
    EXPECT_EQ(large.width, 640);
    EXPECT_EQ(large.height, 480);
    EXPECT_LT(rmsDifference(small, again), 0.5) << "same camera and size must give the same image";
    EXPECT_THROW(r.render(c, 0, 10), std::invalid_argument);
}

TEST(AircraftRender, TwoRenderersCoexist) {
    OffscreenRenderer second;
    const Scene scene = makeAircraftScene(aircraftOptions(0, 0, 0));
    const Camera c = cameraForView(ViewPreset::Rear, {});
    const Image a = second.render(scene, c, 160, 120);
    const Image b = sharedRenderer().render(scene, c, 160, 120);
    EXPECT_LT(rmsDifference(a, b), 0.5);
}
