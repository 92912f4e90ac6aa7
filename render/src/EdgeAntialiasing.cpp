#include "spinscape/render/EdgeAntialiasing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace spinscape::render {

namespace {

// FXAA's constants (Lottes 2009). A pixel is on an edge when the luma range of it and its
// four neighbours is at least max(1/16, 1/8 of their maximum) (the test in bytes below).
constexpr float kReduceMul = 1.0f / 8.0f;
constexpr float kReduceMin = 1.0f / 128.0f;
constexpr float kSpanMax = 8.0f;  // pixels: the longest blend along an edge

using Rgb = std::array<float, 3>;

/// Bilinear sample of source at pixel coordinates (x, y) (pixel centres at integers), clamped to the edge.
Rgb sample(const Image& source, float x, float y) {
    x = std::clamp(x, 0.0f, static_cast<float>(source.width - 1));
    y = std::clamp(y, 0.0f, static_cast<float>(source.height - 1));
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const int x1 = std::min(x0 + 1, source.width - 1), y1 = std::min(y0 + 1, source.height - 1);
    const float fx = x - x0, fy = y - y0;
    const std::uint8_t *a = source.pixel(x0, y0), *b = source.pixel(x1, y0), *c = source.pixel(x0, y1),
                       *d = source.pixel(x1, y1);
    Rgb out{};
    for (int k = 0; k < 3; ++k) {
        const float top = a[k] + fx * (b[k] - a[k]), bottom = c[k] + fx * (d[k] - c[k]);
        out[k] = top + fy * (bottom - top);
    }
    return out;
}

float lumaOf(const Rgb& c) { return (0.299f * c[0] + 0.587f * c[1] + 0.114f * c[2]) * (1.0f / 255.0f); }

}  // namespace

void antialiasEdges(Image& image) {
    const int w = image.width, h = image.height;
    if (w < 3 || h < 3) return;
    // Luma in 0..255 as bytes (integer weights 77/150/29 of 256): the contrast test of every
    // pixel reads only these. Buffers kept per thread: a frame allocates nothing.
    thread_local std::vector<std::uint8_t> luma_bytes;
    thread_local std::vector<std::pair<std::size_t, std::array<std::uint8_t, 3>>> blended;
    luma_bytes.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    blended.clear();
    const std::uint8_t* px = image.rgba.data();
    for (std::size_t i = 0, n = luma_bytes.size(); i < n; ++i, px += 4)
        luma_bytes[i] = static_cast<std::uint8_t>((77u * px[0] + 150u * px[1] + 29u * px[2]) >> 8);
    const std::uint8_t* lb = luma_bytes.data();
    const auto L = [&](int x, int y) { return lb[static_cast<std::size_t>(y) * w + x] * (1.0f / 255.0f); };
    constexpr int kEdgeMinByte = 16;  // kEdgeMin in bytes
    for (int y = 1; y + 1 < h; ++y) {
        const std::uint8_t* row = lb + static_cast<std::size_t>(y) * w;
        for (int x = 1; x + 1 < w; ++x) {
            const int bm = row[x], bn = row[x - w], bs = row[x + w], be = row[x + 1], bw = row[x - 1];
            const int blo = std::min({bm, bn, bs, be, bw}), bhi = std::max({bm, bn, bs, be, bw});
            if (8 * (bhi - blo) < std::max(8 * kEdgeMinByte, bhi)) continue;  // flat: most pixels stop here
            const float m = bm * (1.0f / 255.0f), n = bn * (1.0f / 255.0f), s = bs * (1.0f / 255.0f),
                        e = be * (1.0f / 255.0f), wst = bw * (1.0f / 255.0f);
            const float lo = blo * (1.0f / 255.0f), hi = bhi * (1.0f / 255.0f);
            // Lumas at the four corners (the average of each 2x2 block), as FXAA's half-pixel taps.
            const float nw = 0.25f * (m + n + wst + L(x - 1, y - 1)), ne = 0.25f * (m + n + e + L(x + 1, y - 1));
            const float sw = 0.25f * (m + s + wst + L(x - 1, y + 1)), se = 0.25f * (m + s + e + L(x + 1, y + 1));
            // Direction along the edge (perpendicular to the luma gradient; y runs down, as
            // in FXAA's texture space), scaled so its shorter component is about one pixel,
            // clamped to kSpanMax.
            float dx = -((nw + ne) - (sw + se));
            float dy = (nw + sw) - (ne + se);
            const float reduce = std::max((nw + ne + sw + se) * 0.25f * kReduceMul, kReduceMin);
            const float scale = 1.0f / (std::min(std::abs(dx), std::abs(dy)) + reduce);
            dx = std::clamp(dx * scale, -kSpanMax, kSpanMax);
            dy = std::clamp(dy * scale, -kSpanMax, kSpanMax);
            const float fx = static_cast<float>(x), fy = static_cast<float>(y);
            const Rgb a1 = sample(image, fx + dx * (1.0f / 3.0f - 0.5f), fy + dy * (1.0f / 3.0f - 0.5f));
            const Rgb a2 = sample(image, fx + dx * (2.0f / 3.0f - 0.5f), fy + dy * (2.0f / 3.0f - 0.5f));
            const Rgb b1 = sample(image, fx - 0.5f * dx, fy - 0.5f * dy);
            const Rgb b2 = sample(image, fx + 0.5f * dx, fy + 0.5f * dy);
            Rgb two{}, four{};
            for (int k = 0; k < 3; ++k) {
                two[k] = 0.5f * (a1[k] + a2[k]);
                four[k] = 0.5f * two[k] + 0.25f * (b1[k] + b2[k]);
            }
            // The four-tap blend reaches further along the edge; where it strays outside the
            // local luma range it crossed another edge, and the two-tap blend is used.
            const float lf = lumaOf(four);
            const Rgb& c = (lf < lo || lf > hi) ? two : four;
            std::array<std::uint8_t, 3> out{};
            for (int k = 0; k < 3; ++k) out[k] = static_cast<std::uint8_t>(std::lround(std::clamp(c[k], 0.0f, 255.0f)));
            blended.push_back({image.offset(x, y), out});
        }
    }
    // Written after the pass, so every blend read the unfiltered frame.
    for (const auto& [at, rgb] : blended) std::copy(rgb.begin(), rgb.end(), image.rgba.begin() + static_cast<std::ptrdiff_t>(at));
}

}  // namespace spinscape::render
