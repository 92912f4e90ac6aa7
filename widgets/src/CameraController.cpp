#include "spinscape/widgets/CameraController.h"

#include <cmath>

namespace spinscape::widgets {

bool CameraController::drag(render::Camera& camera, DragMode mode, double dx, double dy,
                            int view_height) const {
    if ((dx == 0 && dy == 0) || view_height <= 0) return false;
    switch (mode) {
        case DragMode::Orbit:
            // Grab-the-scene feel: dragging right turns the scene right (eye moves left),
            // dragging up raises the eye.
            camera.orbit(-dx * degrees_per_pixel, -dy * degrees_per_pixel);
            return true;
        case DragMode::Pan:
            // The scene follows the pointer: the focal point moves the opposite way.
            camera.pan(-dx / view_height, dy / view_height);
            return true;
        case DragMode::Zoom:
            camera.zoom(std::pow(zoom_per_pixel, -dy));
            return true;
        case DragMode::None:
            break;
    }
    return false;
}

bool CameraController::wheel(render::Camera& camera, double angle_delta) const {
    if (angle_delta == 0) return false;
    camera.zoom(std::pow(zoom_per_wheel_notch, angle_delta / 120.0));
    return true;
}

}  // namespace spinscape::widgets
