#include "gui/AircraftFraming.h"

#include <QEvent>
#include <QObject>
#include <algorithm>
#include <cmath>
#include <utility>
#include <type_traits>
#include <variant>

#include "spinscape/render/AircraftScene.h"
#include "spinscape/render/ArrowLabels.h"
#include "spinscape/render/SurfaceFraming.h"
#include "spinscape/widgets/RenderView.h"

namespace spinscape::app {

namespace {

bool isAircraftPart(const std::string& name) {
    namespace n = render::layer_names;
    return name == n::kAircraft || name == n::kBodyX || name == n::kBodyY || name == n::kBodyZ;
}

render::Vec3 tip(const render::ArrowLayer& a) {
    return {a.origin[0] + a.vector[0], a.origin[1] + a.vector[1], a.origin[2] + a.vector[2]};
}

}  // namespace

void fitAxisArrowsToMesh(render::Scene& scene, const render::TriangleMesh& mesh) {
    if (mesh.points.empty()) return;
    double nose = 0, tip = 0, keel = 0;
    for (const auto& p : mesh.points) {
        nose = std::max(nose, p[0]);
        tip = std::max(tip, std::abs(p[1]));
        keel = std::max(keel, p[2]);
    }
    // The fighter's own ratios (AircraftScene.cpp): 11.5 / 8.3, 7.5 / 4.8, 5.0 / 11.5.
    const double x = 1.39 * nose, y = 1.56 * tip, z = std::max(1.5 * keel, 0.43 * x);
    if (!(x > 0)) return;
    const double thickness = x / 11.5;
    namespace n = render::layer_names;
    for (const auto& [name, length] : {std::pair{n::kBodyX, x}, std::pair{n::kBodyY, y}, std::pair{n::kBodyZ, z}}) {
        render::Layer* layer = scene.find(name);
        auto* a = layer ? std::get_if<render::ArrowLayer>(&layer->content) : nullptr;
        if (!a) continue;
        const double now = std::sqrt(a->vector[0] * a->vector[0] + a->vector[1] * a->vector[1] + a->vector[2] * a->vector[2]);
        if (!(now > 0)) continue;
        for (double& c : a->vector) c *= length / now;
        a->shaft_radius_m *= thickness;
        a->tip_length_m *= thickness;
        a->tip_radius_m *= thickness;
    }
}

std::vector<render::Vec3> aircraftExtent(const render::Scene& scene) {
    std::vector<render::Vec3> points;
    for (const render::Layer& layer : scene.layers()) {
        if (!layer.visible || !isAircraftPart(layer.name)) continue;
        std::visit(
            [&](const auto& c) {
                using T = std::decay_t<decltype(c)>;
                if constexpr (std::is_same_v<T, render::MeshLayer>) {
                    for (const render::Vec3& p : c.mesh.points) points.push_back(c.pose.apply(p));
                } else if constexpr (std::is_same_v<T, render::ArrowLayer>) {
                    points.push_back(c.origin);
                    points.push_back(tip(c));
                }
            },
            layer.content);
    }
    return points;
}

render::Camera frameAircraft(const render::Scene& scene, render::Camera camera, int w, int h) {
    const std::vector<render::Vec3> points = aircraftExtent(scene);
    if (points.empty()) return camera;
    if (w < 64 || h < 64) w = 800, h = 600;
    render::Bounds bounds;
    for (const auto& p : points) bounds.include(p);
    // fitCameraToScene measures meshes unposed and skips arrows: give it the posed points as
    // a polyline and each arrow's label as a label at its tip (as large as the view draws it).
    render::Scene proxy;
    proxy.set("extent", render::PolylineLayer{points});
    render::LabelLayer labels;
    labels.font_px = render::arrowLabelFontPx(h);
    for (const render::Layer& layer : scene.layers())
        if (layer.visible && isAircraftPart(layer.name))
            if (const auto* a = std::get_if<render::ArrowLayer>(&layer.content); a && !a->label.empty())
                labels.labels.push_back({tip(*a), a->label});
    proxy.set("labels", labels);
    camera.focal_point = bounds.center();
    camera.distance_m = render::Camera::kMinDistanceM;
    return render::fitCameraToScene(proxy, camera, w, h, 0.06 * std::min(w, h));
}

namespace {

bool sameCamera(const render::Camera& a, const render::Camera& b) {
    return a.focal_point == b.focal_point && a.azimuth_deg == b.azimuth_deg && a.elevation_deg == b.elevation_deg &&
           a.distance_m == b.distance_m && a.view_angle_deg == b.view_angle_deg;
}

// A child of the view: the preset it frames from and the camera it last set, so a camera
// the user has orbited, zoomed or panned since is left alone.
class AircraftFramer : public QObject {
public:
    explicit AircraftFramer(widgets::RenderView& view) : QObject(&view), view_(view) {
        setObjectName(QStringLiteral("aircraftFramer"));
        view.installEventFilter(this);
    }
    void frame(const render::Camera& preset) {
        preset_ = preset;
        apply();
    }
    void refit() {
        if (active_ && sameCamera(view_.camera(), framed_)) apply();
    }
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (watched == &view_ && event->type() == QEvent::Resize) refit();
        return false;
    }

private:
    void apply() {
        framed_ = frameAircraft(view_.scene(), preset_, view_.width(), view_.height());
        active_ = true;
        view_.setCamera(framed_);
    }
    widgets::RenderView& view_;
    render::Camera preset_, framed_;
    bool active_ = false;
};

AircraftFramer* framerOf(widgets::RenderView& view, bool create) {
    auto* f = view.findChild<AircraftFramer*>(QStringLiteral("aircraftFramer"), Qt::FindDirectChildrenOnly);
    return f || !create ? f : new AircraftFramer(view);
}

}  // namespace

void frameAircraftView(widgets::RenderView& view, const render::Camera& preset) { framerOf(view, true)->frame(preset); }

void refitAircraftView(widgets::RenderView& view) {
    if (auto* f = framerOf(view, false)) f->refit();
}

}  // namespace spinscape::app
