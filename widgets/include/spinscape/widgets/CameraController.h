#pragma once
// Mouse gestures -> camera moves, separate from the widget so the mapping is testable
// without events and reusable by any view.
//
//   left drag             orbit (azimuth with x, elevation with y)
//   shift+left / middle   pan
//   ctrl+left / right     zoom (drag up = closer)
//   wheel                 zoom (one notch = 1.2x)

#include "spinscape/render/Camera.h"

namespace spinscape::widgets {

enum class DragMode { None, Orbit, Pan, Zoom };

struct CameraController {
    double degrees_per_pixel = 0.4;
    double zoom_per_pixel = 1.01;        ///< factor per pixel of vertical drag
    double zoom_per_wheel_notch = 1.2;   ///< factor per 120 units of angle delta

    /// Applies a drag of (dx, dy) pixels (y downwards, as Qt reports) in a view of
    /// view_height pixels. Returns whether the camera changed.
    bool drag(render::Camera& camera, DragMode mode, double dx, double dy, int view_height) const;
    /// Applies a wheel turn of angle_delta (Qt units, 120 per notch, > 0 away from the user).
    bool wheel(render::Camera& camera, double angle_delta) const;
};

}  // namespace spinscape::widgets
