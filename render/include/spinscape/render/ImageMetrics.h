#pragma once
// Image measures used by render tests, baseline comparison and `render --reference`.

#include <array>
#include <cstdint>
#include <vector>

#include "spinscape/render/Image.h"

namespace spinscape::render {

/// A per-pixel boolean mask (row-major, top row first) with the image's size.
struct Mask {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> on;  ///< 0 or 1

    int count() const;
    /// Mirror image about the vertical centre line (left <-> right).
    Mask mirroredLeftRight() const;
    /// Centroid (x, y) in pixels of the set pixels; (-1, -1) when none are set.
    std::array<double, 2> centroid() const;
};

/// Number of distinct RGB colours, saturating at limit (cheap "is it blank?" test).
int countDistinctColors(const Image& image, int limit = 64);
/// Pixels whose RGB differs from `reference` (same size) by more than tolerance in any channel.
/// Precondition: sizes equal.
Mask differenceMask(const Image& image, const Image& reference, int tolerance = 8);
/// Intersection over union of two masks of equal size; 1 when both are empty.
double intersectionOverUnion(const Mask& a, const Mask& b);

/// Baseline similarity: root-mean-square difference of the RGB channels over all pixels,
/// in 8-bit levels (0 = identical, 255 = opposite). Precondition: sizes equal.
double rmsDifference(const Image& a, const Image& b);
/// Fraction of pixels whose largest channel difference exceeds tolerance. Precondition: sizes equal.
double fractionDifferent(const Image& a, const Image& b, int tolerance = 16);

}  // namespace spinscape::render
