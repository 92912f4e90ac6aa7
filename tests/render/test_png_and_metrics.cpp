#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>
#include <fstream>

#include "spinscape/core/Error.h"
#include "spinscape/render/ImageMetrics.h"
#include "spinscape/render/Png.h"
#include "ScratchFolder.h"

using namespace spinscape::render;
namespace fs = std::filesystem;

namespace {
Image gradient(int w, int h) {
    Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            auto* p = img.pixel(x, y);
            p[0] = static_cast<std::uint8_t>(x * 255 / (w - 1));
            p[1] = static_cast<std::uint8_t>(y * 255 / (h - 1));
            p[2] = 40;
            p[3] = static_cast<std::uint8_t>(x == 0 ? 10 : 255);
        }
    return img;
}
}  // namespace

TEST(Png, RoundTripKeepsPixelsAndRowOrder) {
    const fs::path path = spinscape::testing::scratchFile("roundtrip.png");
    const Image img = gradient(37, 21);
    writePng(img, path);
    const Image back = readPng(path);
    ASSERT_EQ(back.width, 37);
    ASSERT_EQ(back.height, 21);
    EXPECT_EQ(back.rgba, img.rgba);
    EXPECT_EQ(back.pixel(0, 20)[1], 255);  // bottom row is the last row, not the first
    fs::remove(path);
}

TEST(Png, UnwritablePathThrowsAndLeavesNoFile) {
    EXPECT_THROW(writePng(gradient(4, 4), "/nonexistent/x.png"), spinscape::core::InputError);
    EXPECT_FALSE(fs::exists("/nonexistent/x.png"));
}

TEST(Png, UnreadableFilesAreInputErrors) {
    const fs::path path = spinscape::testing::scratchFile("not_a.png");
    std::ofstream(path) << "hello";
    EXPECT_THROW(readPng(path), spinscape::core::InputError);
    fs::remove(path);
    EXPECT_THROW(readPng(path), spinscape::core::InputError);
}

TEST(ImageMetrics, MeasuresAreZeroForEqualImagesAndSeeDifferences) {
    const Image a = gradient(20, 10);
    Image b = a;
    EXPECT_DOUBLE_EQ(rmsDifference(a, b), 0.0);
    b.pixel(3, 4)[0] = static_cast<std::uint8_t>(b.pixel(3, 4)[0] + 100);
    EXPECT_NEAR(rmsDifference(a, b), std::sqrt(100.0 * 100.0 / (3 * 200)), 1e-9);
    EXPECT_DOUBLE_EQ(fractionDifferent(a, b, 16), 1.0 / 200);
    const Mask m = differenceMask(a, b);
    EXPECT_EQ(m.count(), 1);
    EXPECT_EQ(m.mirroredLeftRight().on[4 * 20 + 16], 1);
    EXPECT_DOUBLE_EQ(intersectionOverUnion(m, m), 1.0);
    EXPECT_DOUBLE_EQ(intersectionOverUnion(m, m.mirroredLeftRight()), 0.0);
    EXPECT_EQ(countDistinctColors(Image(8, 8)), 1);
}
