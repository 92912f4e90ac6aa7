#include "spinscape/render/SurfaceFraming.h"

#include <algorithm>
#include <type_traits>

#include "spinscape/render/SurfaceScene.h"

namespace spinscape::render {

Vec3 labelHalfSize(const std::string& text, int font_px) {
    return {0.3 * font_px * static_cast<double>(text.size()), 0.6 * font_px, 0.0};
}

namespace {

/// A point that must be in the image, with the half size of what is drawn centred on it.
struct Extent {
    Vec3 at;
    double half_w = 0, half_h = 0;
};

std::vector<Extent> extents(const Scene& scene) {
    std::vector<Extent> out;
    for (const Layer& layer : scene.layers()) {
        if (!layer.visible) continue;
        std::visit(
            [&](const auto& c) {
                using T = std::decay_t<decltype(c)>;
                if constexpr (std::is_same_v<T, MeshLayer>) {
                    for (const Vec3& p : c.mesh.points) out.push_back({p});
                } else if constexpr (std::is_same_v<T, PolylineLayer>) {
                    for (const Vec3& p : c.points) out.push_back({p});
                } else if constexpr (std::is_same_v<T, LabelLayer>) {
                    for (const auto& l : c.labels) {
                        const Vec3 half = labelHalfSize(l.text, c.font_px);
                        out.push_back({l.at, half[0], half[1]});
                    }
                }
            },
            layer.content);
    }
    return out;
}

bool fits(const std::vector<Extent>& points, const Camera& camera, int w, int h, double margin) {
    const ImageProjection project(camera, w, h);
    for (const Extent& e : points) {
        const Vec3 s = project(e.at);
        if (!(s[2] > 0)) return false;
        if (s[0] - e.half_w < margin || s[0] + e.half_w > w - margin) return false;
        if (s[1] - e.half_h < margin || s[1] + e.half_h > h - margin) return false;
    }
    return true;
}

}  // namespace

bool sceneFitsImage(const Scene& scene, const Camera& camera, int w, int h, double margin_px) {
    return w > 0 && h > 0 && fits(extents(scene), camera, w, h, margin_px);
}

Camera fitCameraToScene(const Scene& scene, Camera camera, int w, int h, double margin_px) {
    if (w <= 0 || h <= 0) return camera;
    const std::vector<Extent> points = extents(scene);
    if (fits(points, camera, w, h, margin_px)) return camera;
    // Farther by factors of 1.25 until it fits, then bisect back towards the closest fit.
    Camera far = camera;
    double near_distance = camera.distance_m;
    for (int k = 0; k < 30 && !fits(points, far, w, h, margin_px); ++k) {
        near_distance = far.distance_m;
        far.distance_m = std::min(far.distance_m * 1.25, Camera::kMaxDistanceM);
    }
    for (int k = 0; k < 20; ++k) {
        Camera mid = far;
        mid.distance_m = 0.5 * (near_distance + far.distance_m);
        if (fits(points, mid, w, h, margin_px))
            far = mid;
        else
            near_distance = mid.distance_m;
    }
    return far;
}

}  // namespace spinscape::render
