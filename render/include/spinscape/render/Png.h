#pragma once
// PNG files for Images. Writes go through core::writeFileAtomically: a failed or interrupted
// write never leaves a partial file at the target path.

#include <filesystem>
#include <string>

#include "spinscape/render/Image.h"

namespace spinscape::render {

/// PNG bytes of image (RGBA, 8 bit). Precondition: !image.empty().
std::string encodePng(const Image& image);
/// Writes image as PNG to path atomically; throws core::InputError naming path on failure.
void writePng(const Image& image, const std::filesystem::path& path);
/// Reads a PNG (grey, grey+alpha, RGB or RGBA; 8 bit) into RGBA; throws core::InputError
/// naming path when the file is missing or not a readable PNG.
Image readPng(const std::filesystem::path& path);

}  // namespace spinscape::render
