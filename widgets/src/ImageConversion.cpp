#include "spinscape/widgets/ImageConversion.h"

#include <cstring>

namespace spinscape::widgets {

QImage toQImage(const render::Image& image) {
    if (image.empty()) return {};
    QImage out(image.width, image.height, QImage::Format_RGBX8888);
    const size_t row = static_cast<size_t>(image.width) * 4;
    for (int y = 0; y < image.height; ++y) {
        auto* dst = out.scanLine(y);  // scan lines may be padded: copy row by row
        std::memcpy(dst, image.rgba.data() + static_cast<size_t>(y) * row, row);
        for (size_t i = 3; i < row; i += 4) dst[i] = 255;
    }
    return out;
}

render::Image fromQImage(const QImage& image) {
    if (image.isNull()) return {};
    const QImage rgba = image.convertToFormat(QImage::Format_RGBA8888);
    render::Image out(rgba.width(), rgba.height());
    const size_t row = static_cast<size_t>(out.width) * 4;
    for (int y = 0; y < out.height; ++y)
        std::memcpy(out.rgba.data() + static_cast<size_t>(y) * row, rgba.constScanLine(y), row);
    return out;
}

}  // namespace spinscape::widgets
