// The CPU edge blend that replaced VTK's FXAA pass in the motion view (EdgeAntialiasing.h):
// flat areas and soft gradients stay bit for bit, a hard staircase edge gets intermediate
// shades along it, and no pixel leaves the range of the colours around it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "spinscape/render/EdgeAntialiasing.h"
#include "spinscape/render/ImageMetrics.h"

using namespace spinscape::render;

namespace {

/// White above the line y = 0.3 x + 10, black below: a staircase edge at one pixel a step.
Image staircase(int w, int h) {
    Image im(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::uint8_t v = y < 0.3 * x + 10 ? 255 : 0;
            std::uint8_t* p = im.pixel(x, y);
            p[0] = p[1] = p[2] = v;
        }
    return im;
}

}  // namespace

TEST(EdgeAntialiasing, FlatAndGentleGradientsStayExactly) {
    Image im(64, 48);
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) {
            std::uint8_t* p = im.pixel(x, y);
            p[0] = static_cast<std::uint8_t>(60 + y);  // a sky-like gradient, 1 level a row
            p[1] = static_cast<std::uint8_t>(90 + y);
            p[2] = 200;
        }
    const Image before = im;
    antialiasEdges(im);
    EXPECT_EQ(im.rgba, before.rgba);
}

TEST(EdgeAntialiasing, AStaircaseEdgeGetsIntermediateShades) {
    Image im = staircase(96, 64);
    const Image before = im;
    EXPECT_EQ(countDistinctColors(before), 2);
    antialiasEdges(im);
    int intermediate = 0;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) {
            const int v = im.pixel(x, y)[0];
            if (v > 20 && v < 235) ++intermediate;
            // Only pixels next to the edge may change: one row away from the line or more stays.
            if (std::abs(y - (0.3 * x + 10)) > 2.5) {
                EXPECT_EQ(v, before.pixel(x, y)[0]) << x << "," << y;
            }
        }
    // About one blended pixel per column along the 96-pixel edge.
    EXPECT_GT(intermediate, 60);
    EXPECT_GT(countDistinctColors(im), 8);
    for (std::size_t i = 3; i < im.rgba.size(); i += 4) ASSERT_EQ(im.rgba[i], 255);  // alpha untouched
}
