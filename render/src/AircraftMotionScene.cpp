#include "spinscape/render/AircraftMotionScene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "spinscape/core/Error.h"
#include "spinscape/render/AircraftScene.h"
#include "spinscape/render/ArrowLabels.h"
#include "spinscape/render/Trail.h"

namespace spinscape::render {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// Sky above, haze at the horizon; the ground is green-brown, never the grey that a camera
// below a grey grid showed before (issue 12).
const Rgb kSkyTop{0.26, 0.47, 0.78};
const Rgb kSkyHaze{0.80, 0.87, 0.95};
// The ground planes are unlit (GridLayer::lit, the movie's speed); their colours are the
// shade the lit planes had, 0.82 of (0.40, 0.50, 0.27) and (0.47, 0.53, 0.34) as read off
// the golden images, so the view looks as before.
const Rgb kGroundNear{0.328, 0.41, 0.221};
const Rgb kGroundLines{0.31, 0.39, 0.21};
const Rgb kGroundFar{0.385, 0.435, 0.279};
const Rgb kControlSurface{0.50, 0.56, 0.64};  // a shade apart from the skin so deflections show
const Rgb kTrailLeft{0.90, 0.25, 0.20};        // port red, starboard green (navigation lights)
const Rgb kTrailRight{0.15, 0.70, 0.25};
const Rgb kPath{1.0, 1.0, 1.0};

constexpr double kGroundDepthM = 7.0;      // reference ground below the CG (AircraftScene's)
constexpr double kCameraClearanceM = 2.0;  // the camera never goes closer to the ground than this
constexpr double kGridSpacingM = 5.0;
constexpr double kHorizonHalfExtentM = 1500.0;
// The fixed camera (fixedCamera): where it stands relative to the start, and its lens.
constexpr double kFixedAzimuthRad = 35.0 / kRadToDeg;  // behind-left of the start heading
constexpr double kFixedRaiseDeg = 6.0;                 // eye this far above the aircraft's height
constexpr double kFixedMargin = 0.15;                  // horizon and aircraft this far inside the frame
constexpr double kFixedMaxViewDeg = 70.0;
constexpr double kFixedMaxOffDeg = 12.0;  // the aircraft's largest angle below or above the eye's horizontal

Camera lookFrom(const Vec3& eye, const Vec3& focal, const Vec3& up) {
    Camera c;
    const Vec3 d = focal - eye;
    const double dist = std::max(norm(d), Camera::kMinDistanceM);
    c.focal_point = focal;
    c.distance_m = dist;
    c.azimuth_deg = std::atan2(d[1], d[0]) * kRadToDeg;
    c.elevation_deg = std::asin(std::clamp(d[2] / dist, -1.0, 1.0)) * kRadToDeg;
    c.up_hint = up;
    return c;
}

double snap(double v, double step) { return step * std::round(v / step); }

}  // namespace

CameraMode parseCameraMode(const std::string& text) {
    if (text == "fixed") return CameraMode::Fixed;
    if (text == "chase") return CameraMode::Chase;
    if (text == "ride") return CameraMode::Ride;
    throw core::InputError("--camera: '" + text + "' is not a camera mode (fixed, chase, ride)");
}

std::string toString(CameraMode mode) {
    switch (mode) {
        case CameraMode::Fixed: return "fixed";
        case CameraMode::Chase: return "chase";
        case CameraMode::Ride: return "ride";
    }
    return "chase";
}

AircraftMotionView::AircraftMotionView(AircraftHistory history, AircraftMesh mesh, MotionViewOptions options)
    : history_(std::move(history)), mesh_(std::move(mesh)), options_(options),
      right_tip_(rightWingTip(mesh_.mesh)),
      // Camera distances and arrow lengths were chosen for the 20 m generic fighter; the
      // 6 m ALFLEX would otherwise be a speck.
      scale_(std::clamp(mesh_.mesh.bounds().diagonal() / 20.0, 0.2, 5.0)) {
    const std::vector<std::string> hinged = hingedParts(mesh_);
    airframe_ = selectParts(mesh_.mesh, hinged, false);
    for (const std::string& part : hinged) surfaces_.emplace_back(part, selectParts(mesh_.mesh, {part}, true));
}

Camera AircraftMotionView::cameraAt(double t) const {
    const AircraftSample s = history_.at(t);
    const Vec3 cg = s.position_ned_m;
    switch (options_.camera) {
        case CameraMode::Fixed: return fixedCamera(cg);
        case CameraMode::Chase: {
            Camera c;
            c.focal_point = cg;
            c.distance_m = 32 * scale_;
            c.azimuth_deg = s.attitude.psi_rad * kRadToDeg;
            // Raised 8 deg above the flight path's direction: a dive or a spin is seen from above,
            // and in level flight the horizon stays in the upper part of the picture.
            const Vec3 v = velocityDirectionWorld(s);
            c.elevation_deg = std::clamp(std::asin(std::clamp(v[2], -1.0, 1.0)) * kRadToDeg + 8.0, -70.0, 80.0);
            return c;
        }
        case CameraMode::Ride: {
            const Pose pose = bodyToWorld(s.attitude, cg);
            return lookFrom(pose.apply(scale_ * Vec3{-24, 0, -6}), pose.apply(scale_ * Vec3{4, 0, 0}), pose.rotate({0, 0, -1}));
        }
    }
    return Camera{};
}

Camera AircraftMotionView::fixedCamera(const Vec3& cg) const {
    // An observer near where the aircraft started: behind and to its left, a little above its
    // height (kFixedRaiseDeg), so the horizon runs through the picture with sky above and
    // ground below (issue 12: the old three-quarter eye, 22 deg up, showed only ground or
    // only sky). The lens narrows as the aircraft flies away so it keeps about its size, and
    // widens (to kFixedMaxViewDeg) as the aircraft climbs or falls from the eye's height,
    // so the horizon stays in the frame.
    const AircraftSample s0 = history_.samples().front();
    const double az = s0.attitude.psi_rad + kFixedAzimuthRad;
    const double elev = kFixedRaiseDeg / kRadToDeg;
    const double dist0 = 34.0 * scale_;
    const Vec3 look{std::cos(elev) * std::cos(az), std::cos(elev) * std::sin(az), std::sin(elev)};
    Vec3 eye = s0.position_ned_m - dist0 * look;
    // The observer stays put over the ground but re-anchors its height when the aircraft
    // falls (or climbs) more than kFixedMaxOffDeg from its horizontal: it rides down with a
    // spin instead of standing back far enough to see all of it, where the aircraft had
    // shrunk to a few pixels (issue 12: about 1 km back for a long spin). Within that band
    // the eye does not move at all; beyond it the aircraft stays on the band's edge.
    const double horizontal = std::max(std::hypot(cg[0] - eye[0], cg[1] - eye[1]), dist0 * std::cos(elev));
    const double band = std::tan(kFixedMaxOffDeg / kRadToDeg) * horizontal;
    const double below = cg[2] - eye[2];  // NED: > 0 when the aircraft is below the eye
    eye[2] += below - std::clamp(below, -band, band);

    const Vec3 d = cg - eye;
    const double dist = std::max(norm(d), Camera::kMinDistanceM);
    const double below_deg = std::asin(std::clamp(d[2] / dist, -1.0, 1.0)) * kRadToDeg;  // > 0: aircraft below the eye
    const double size_view = std::clamp(2 * std::atan(10.0 * scale_ / dist) * kRadToDeg, 1.0, 32.0);
    // The horizon (0 deg) and the aircraft (below_deg) both inside the frame, each at least
    // kFixedMargin of the frame height from its edge.
    const double view = std::clamp(std::abs(below_deg) / (1 - 2 * kFixedMargin), size_view, kFixedMaxViewDeg);
    const double half_in = view * (0.5 - kFixedMargin);  // the usable half-height
    // Aim at the aircraft when the horizon is in view so; else tilt towards the horizon just
    // enough to keep it at the margin (the aircraft then sits off centre, still in view).
    double aim = below_deg;
    if (std::abs(below_deg) > half_in) aim = below_deg > 0 ? half_in : -half_in;
    const double aim_rad = std::clamp(aim, -80.0, 80.0) / kRadToDeg;
    const double heading = std::atan2(d[1], d[0]);
    const Vec3 dir{std::cos(aim_rad) * std::cos(heading), std::cos(aim_rad) * std::sin(heading), std::sin(aim_rad)};
    Camera c = lookFrom(eye, eye + dist * dir, {0, 0, -1});
    c.view_angle_deg = view;
    return c;
}

void AircraftMotionView::placeLabels(Scene& scene, const Pose& body, const Camera& camera, int width, int height) const {
    // The arrows' labels leave the arrows (whose billboards are placed blindly) for overlay
    // labels that placeArrowLabels keeps apart and, where it can, off the aircraft.
    struct Arrow { std::string layer; Rgb color; ArrowLabelRequest request; };
    std::vector<Arrow> arrows;  // by value: adding label layers below moves the scene's layers
    for (const char* name : {layer_names::kVelocity, layer_names::kOmega, layer_names::kGravity}) {
        Layer* layer = scene.find(name);
        auto* arrow = layer ? std::get_if<ArrowLayer>(&layer->content) : nullptr;
        if (!arrow || arrow->label.empty()) continue;
        const double length = norm(arrow->vector);
        if (layer->visible && length > 0)
            arrows.push_back({name, arrow->color, {arrow->origin + (1.0 + 0.9 / length) * arrow->vector, arrow->label}});
        arrow->label.clear();
    }
    std::vector<LabelBox> avoid;
    const Bounds b = airframe_.bounds();
    if (!b.empty()) {
        double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
        bool seen = false;
        for (int k = 0; k < 8; ++k) {
            const Vec3 corner{(k & 1) ? b.max[0] : b.min[0], (k & 2) ? b.max[1] : b.min[1], (k & 4) ? b.max[2] : b.min[2]};
            if (const auto p = projectToPixels(camera, width, height, body.apply(corner))) {
                x0 = std::min(x0, (*p)[0]), x1 = std::max(x1, (*p)[0]);
                y0 = std::min(y0, (*p)[1]), y1 = std::max(y1, (*p)[1]);
                seen = true;
            }
        }
        if (seen) avoid.push_back({0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (x1 - x0), 0.5 * (y1 - y0)});
    }
    std::vector<ArrowLabelRequest> requests;
    for (const Arrow& a : arrows) requests.push_back(a.request);
    const auto placed = placeArrowLabels(requests, camera, width, height, avoid);
    const int font = arrowLabelFontPx(height);
    for (std::size_t i = 0; i < arrows.size(); ++i) {
        if (!placed[i]) continue;  // no free place: dropped
        LabelLayer label;
        label.labels.push_back({*placed[i], arrows[i].request.text});
        label.color = arrows[i].color;
        label.font_px = font;
        label.bold = true;
        scene.set(layer_names::kArrowLabelPrefix + arrows[i].layer, std::move(label));
    }
}

Scene AircraftMotionView::sceneAt(double t, const Camera& camera, int width, int height) const {
    const AircraftSample s = history_.at(t);
    AircraftSceneOptions base;
    base.attitude = s.attitude;
    base.position_ned_m = s.position_ned_m;
    base.show_body_axes = options_.show_body_axes;
    base.show_ground = false;
    // The airframe without its control surfaces, then each surface as its own layer turned
    // by its hinge pose: from frame to frame only poses change, so the renderer moves the
    // same actors instead of rebuilding a deflected mesh (issue 12's frame rate).
    Scene scene = makeAircraftScene(base, airframe_);
    scene.background_top = kSkyTop;
    scene.background_bottom = kSkyHaze;
    scene.fast_antialiasing = true;  // an animation: 30 frames/s at 800x600 on llvmpipe
    const Pose body = bodyToWorld(s.attitude, s.position_ned_m);
    for (const auto& [part, part_mesh] : surfaces_) {
        MeshLayer layer;
        layer.mesh = part_mesh;
        layer.pose = options_.move_surfaces ? compose(body, controlSurfacePose(mesh_, part, s.controls)) : body;
        layer.color = kControlSurface;
        layer.part_colors.assign(part_mesh.part_names.size(), kControlSurface);
        scene.set(layer_names::kControlSurfacePrefix + part, std::move(layer));
    }

    VectorOptions vectors = options_.vectors;
    vectors.velocity_length_m *= scale_;
    vectors.omega_max_m *= scale_;
    vectors.gravity_length_m *= scale_;
    setMotionVectors(scene, s, vectors);
    placeLabels(scene, body, camera, width, height);

    if (options_.show_trail && options_.trail_s > 0) {
        const Vec3 left_tip{right_tip_[0], -right_tip_[1], right_tip_[2]};
        scene.set(layer_names::kTrailLeft,
                  PolylineLayer{bodyPointTrail(history_, t, options_.trail_s, left_tip), kTrailLeft, 2.5});
        scene.set(layer_names::kTrailRight,
                  PolylineLayer{bodyPointTrail(history_, t, options_.trail_s, right_tip_), kTrailRight, 2.5});
    }
    if (options_.show_flight_path && history_.hasPosition())
        scene.set(layer_names::kFlightPath, PolylineLayer{flightPath(history_, t), kPath, 2.0});

    if (options_.show_ground) {
        // The ground is a reference plane below the CG; it drops further when the camera would
        // be under it, so the view always shows sky above and ground below (issue 12).
        const double ground_z = std::max(s.position_ned_m[2] + kGroundDepthM * scale_, camera.position()[2] + kCameraClearanceM);
        GridLayer near;
        // Grid lines fixed in the world (centre snapped to the spacing) so motion over the
        // ground shows as the lines slide by.
        near.center = {snap(s.position_ned_m[0], kGridSpacingM), snap(s.position_ned_m[1], kGridSpacingM), ground_z};
        near.half_extent_m = 60;
        near.spacing_m = kGridSpacingM;
        near.plane_color = kGroundNear;
        near.line_color = kGroundLines;
        near.lit = false;
        scene.set(layer_names::kGround, near);
        GridLayer far;
        far.center = {s.position_ned_m[0], s.position_ned_m[1], ground_z + 0.3};
        far.half_extent_m = kHorizonHalfExtentM;
        far.spacing_m = kHorizonHalfExtentM;
        far.plane_color = kGroundFar;
        far.line_color = kGroundFar;
        far.lit = false;
        scene.set(layer_names::kHorizon, far);
    }
    return scene;
}

}  // namespace spinscape::render
