// The surface box's axes: the floor's two near edges and a vertical edge, tick marks with
// their values (data units) and the axis titles. Values and titles are overlay labels
// (LabelLayer) placed outside the box, so the sheet never hides them.
#include <cmath>
#include <iomanip>
#include <sstream>

#include "spinscape/render/SurfaceScene.h"

namespace spinscape::render {

std::vector<double> niceTicks(double lo, double hi, int count) {
    if (!(hi > lo) || count < 1) return {lo};
    const double raw = (hi - lo) / count;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double step = magnitude;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * magnitude >= raw) {
            step = m * magnitude;
            break;
        }
    std::vector<double> ticks;
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
        ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
    return ticks;
}

namespace {

std::string tickText(double v, double step) {
    std::ostringstream o;
    const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
    o << std::fixed << std::setprecision(decimals) << v;
    return o.str();
}

}  // namespace

void addSurfaceAxes(Scene& scene, const SurfaceBox& box, const std::array<std::string, 3>& titles, int font_px) {
    constexpr double W = SurfaceBox::kHalfWidth, H = SurfaceBox::kHalfHeight;
    const double floor_z = H, tick = 0.5;
    PolylineLayer edges;  // floor rectangle and the vertical edge at the (-W, +W) corner
    edges.segments = true;
    edges.color = {0.2, 0.2, 0.2};
    edges.width_px = 1.5;
    const Vec3 c00{-W, -W, floor_z}, c10{W, -W, floor_z}, c11{W, W, floor_z}, c01{-W, W, floor_z};
    for (const auto& [a, b] : {std::pair{c00, c10}, {c10, c11}, {c11, c01}, {c01, c00}}) {
        edges.points.push_back(a);
        edges.points.push_back(b);
    }
    const Vec3 vertical_foot{-W, W, floor_z};
    edges.points.push_back(vertical_foot);
    edges.points.push_back({-W, W, -H});
    PolylineLayer ticks = edges;
    ticks.points.clear();
    LabelLayer values;
    values.font_px = font_px - 2;
    values.color = {0.1, 0.1, 0.1};
    // Axis i: where its ticks sit (a point on the edge for data value v) and which way
    // (outwards) the tick marks and values go.
    for (int axis = 0; axis < 3; ++axis) {
        const auto t = niceTicks(box.lo[static_cast<std::size_t>(axis)], box.hi[static_cast<std::size_t>(axis)]);
        const double step = t.size() > 1 ? t[1] - t[0] : 1.0;
        for (double v : t) {
            Vec3 data = box.lo;
            data[static_cast<std::size_t>(axis)] = v;
            const Vec3 w = box.toWorld(data);
            Vec3 at{}, out{};
            if (axis == 0) at = {w[0], -W, floor_z}, out = {0, -1, 0};
            if (axis == 1) at = {-W, w[1], floor_z}, out = {-1, 0, 0};
            if (axis == 2) at = {-W, W, w[2]}, out = {0, 1, 0};
            ticks.points.push_back(at);
            ticks.points.push_back(at + tick * out);
            values.labels.push_back({at + 1.6 * out, tickText(v, step)});
        }
    }
    LabelLayer axis_titles;
    axis_titles.font_px = font_px;
    axis_titles.bold = true;
    axis_titles.labels = {{{0, -W - 4.0, floor_z}, titles[0]},
                          {{-W - 4.0, 0, floor_z}, titles[1]},
                          {{-W, W + 1.0, -H - 1.6}, titles[2]}};
    scene.set("axes", edges);
    scene.set("ticks", ticks);
    scene.set("tick-values", values);
    scene.set("titles", axis_titles);
}

ImageProjection::ImageProjection(const Camera& camera, int w, int h)
    : position_(camera.position()), view_(camera.viewDirection()), right_(camera.screenRight()),
      up_(camera.screenUp()), half_(std::tan(camera.view_angle_deg * 3.14159265358979323846 / 360.0)),
      aspect_(static_cast<double>(w) / static_cast<double>(h)), w_(w), h_(h) {}

Vec3 ImageProjection::operator()(const Vec3& world) const {
    const Vec3 d = world - position_;
    const double depth = dot(d, view_);
    const double x = dot(d, right_) / (depth * half_ * aspect_);
    const double y = dot(d, up_) / (depth * half_);
    return {(x + 1.0) / 2.0 * w_, (1.0 - y) / 2.0 * h_, depth};
}

Vec3 projectToImage(const Camera& camera, const Vec3& world, int w, int h) {
    return ImageProjection(camera, w, h)(world);
}

int pickVertex(const SurfaceSceneData& data, const Camera& camera, int w, int h, double px, double py,
               double radius_px) {
    const SurfaceBox box = fitSurfaceBox(data);
    int best = -1;
    double best_depth = 0, best_distance = 0;
    const ImageProjection project(camera, w, h);
    for (std::size_t i = 0; i < data.vertices.size(); ++i) {
        const Vec3 s = project(box.toWorld(data.vertices[i]));
        const double distance = std::hypot(s[0] - px, s[1] - py);
        if (!(s[2] > 0) || distance > radius_px) continue;
        // Nearest the camera among the candidates; by a depth margin of one unit (the
        // sheet's other layers are farther), then by the distance to the click.
        if (best < 0 || s[2] < best_depth - 1.0 || (std::abs(s[2] - best_depth) <= 1.0 && distance < best_distance)) {
            best = static_cast<int>(i);
            best_depth = s[2];
            best_distance = distance;
        }
    }
    return best;
}

}  // namespace spinscape::render
