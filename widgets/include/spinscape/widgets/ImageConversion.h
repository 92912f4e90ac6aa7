#pragma once
// render::Image -> QImage for display and saving.

#include <QImage>

#include "spinscape/render/Image.h"

namespace spinscape::widgets {

/// A deep copy of image as an opaque QImage (RGBX8888). Alpha is forced to 255 because the
/// renderer's background alpha is not meaningful (docs/headless-rendering.md, fact 7) and
/// a translucent pixel would let the widget's own background show through.
QImage toQImage(const render::Image& image);

/// The reverse, for tests and for saving grabbed widgets through render::writePng.
render::Image fromQImage(const QImage& image);

}  // namespace spinscape::widgets
