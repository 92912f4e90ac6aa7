#pragma once
// A plain RGBA picture: what the off-screen renderer produces and what the PNG reader and
// writer exchange. No VTK or Qt type crosses render's public interface (house style, F3D).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace spinscape::render {

/// 8-bit RGBA pixels, rows stored top to bottom, 4 bytes per pixel (r, g, b, a).
/// Invariant: rgba.size() == 4 * width * height.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;

    Image() = default;
    /// A width x height image filled with opaque black. Precondition: width, height >= 0.
    Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {
        for (std::size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 255;
    }

    bool empty() const { return width <= 0 || height <= 0; }
    /// Byte offset of pixel (x, y), y counted from the top row. Precondition: inside.
    std::size_t offset(int x, int y) const {
        return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                static_cast<std::size_t>(x)) * 4;
    }
    const std::uint8_t* pixel(int x, int y) const { return rgba.data() + offset(x, y); }
    std::uint8_t* pixel(int x, int y) { return rgba.data() + offset(x, y); }
};

}  // namespace spinscape::render
