#include "spinscape/render/ImageMetrics.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <unordered_set>

namespace spinscape::render {

namespace {
void requireSameSize(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height)
        throw std::invalid_argument("image sizes differ");
}
int maxChannelDifference(const std::uint8_t* p, const std::uint8_t* q) {
    return std::max({std::abs(p[0] - q[0]), std::abs(p[1] - q[1]), std::abs(p[2] - q[2])});
}
}  // namespace

int Mask::count() const {
    return static_cast<int>(std::count(on.begin(), on.end(), std::uint8_t{1}));
}

Mask Mask::mirroredLeftRight() const {
    Mask m = *this;
    for (int y = 0; y < height; ++y)
        std::reverse(m.on.begin() + static_cast<long>(y) * width,
                     m.on.begin() + static_cast<long>(y + 1) * width);
    return m;
}

std::array<double, 2> Mask::centroid() const {
    double sx = 0, sy = 0;
    long n = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            if (on[static_cast<size_t>(y) * width + x]) {
                sx += x;
                sy += y;
                ++n;
            }
    if (n == 0) return {-1, -1};
    return {sx / n, sy / n};
}

int countDistinctColors(const Image& image, int limit) {
    std::unordered_set<std::uint32_t> seen;
    for (size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
        seen.insert(static_cast<std::uint32_t>(image.rgba[i]) << 16 |
                    static_cast<std::uint32_t>(image.rgba[i + 1]) << 8 | image.rgba[i + 2]);
        if (static_cast<int>(seen.size()) >= limit) break;
    }
    return static_cast<int>(seen.size());
}

Mask differenceMask(const Image& image, const Image& reference, int tolerance) {
    requireSameSize(image, reference);
    Mask m{image.width, image.height,
           std::vector<std::uint8_t>(static_cast<size_t>(image.width) * image.height, 0)};
    for (size_t i = 0; i < m.on.size(); ++i)
        m.on[i] = maxChannelDifference(&image.rgba[4 * i], &reference.rgba[4 * i]) > tolerance;
    return m;
}

double intersectionOverUnion(const Mask& a, const Mask& b) {
    if (a.width != b.width || a.height != b.height) throw std::invalid_argument("mask sizes differ");
    long inter = 0, uni = 0;
    for (size_t i = 0; i < a.on.size(); ++i) {
        inter += a.on[i] && b.on[i];
        uni += a.on[i] || b.on[i];
    }
    return uni == 0 ? 1.0 : static_cast<double>(inter) / static_cast<double>(uni);
}

double rmsDifference(const Image& a, const Image& b) {
    requireSameSize(a, b);
    double sum = 0;
    const size_t n = static_cast<size_t>(a.width) * a.height;
    for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) {
            const double d = static_cast<double>(a.rgba[4 * i + c]) - b.rgba[4 * i + c];
            sum += d * d;
        }
    return n == 0 ? 0.0 : std::sqrt(sum / (3.0 * static_cast<double>(n)));
}

double fractionDifferent(const Image& a, const Image& b, int tolerance) {
    requireSameSize(a, b);
    const size_t n = static_cast<size_t>(a.width) * a.height;
    size_t different = 0;
    for (size_t i = 0; i < n; ++i)
        different += maxChannelDifference(&a.rgba[4 * i], &b.rgba[4 * i]) > tolerance;
    return n == 0 ? 0.0 : static_cast<double>(different) / static_cast<double>(n);
}

}  // namespace spinscape::render
