// Attitude, camera, mesh and scene types: exact statements about plain numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "RenderTestSupport.h"
#include "spinscape/core/Error.h"
#include "spinscape/render/TriangleMesh.h"
#include "ScratchFolder.h"

using namespace spinscape::render;
using spinscape::render::testing::kDeg;

namespace {
constexpr double kTight = 1e-12;
Vec3 column(const Pose& p, int c) { return {p.rotation[c], p.rotation[3 + c], p.rotation[6 + c]}; }
}  // namespace

TEST(Attitude, PositiveBankPutsRightWingDown) {
    const Pose p = bodyToWorld({30 * kDeg, 0, 0});
    const Vec3 y_body = column(p, 1);  // body y (right wing) in NED
    EXPECT_NEAR(y_body[2], std::sin(30 * kDeg), kTight);  // z down > 0: right wing down
    EXPECT_NEAR(y_body[1], std::cos(30 * kDeg), kTight);
}

TEST(Attitude, PositivePitchRaisesNoseAndHeadingTurnsEast) {
    const Vec3 x_pitch = column(bodyToWorld({0, 10 * kDeg, 0}), 0);
    EXPECT_NEAR(x_pitch[2], -std::sin(10 * kDeg), kTight);  // nose up: -z
    const Vec3 x_east = column(bodyToWorld({0, 0, 90 * kDeg}), 0);
    EXPECT_NEAR(x_east[1], 1.0, kTight);
}

TEST(Attitude, RotationIsOrthonormalAndMatchesSequence321) {
    const Attitude a{0.3, -0.4, 1.1};
    const Pose p = bodyToWorld(a);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            EXPECT_NEAR(dot(column(p, i), column(p, j)), i == j ? 1.0 : 0.0, 1e-12);
    // Independent composition Rz(psi) * Ry(theta) * Rx(phi) applied to a vector.
    const Vec3 v{0.2, -0.7, 0.5};
    const double cf = std::cos(a.phi_rad), sf = std::sin(a.phi_rad);
    const Vec3 r1{v[0], cf * v[1] - sf * v[2], sf * v[1] + cf * v[2]};
    const double ct = std::cos(a.theta_rad), st = std::sin(a.theta_rad);
    const Vec3 r2{ct * r1[0] + st * r1[2], r1[1], -st * r1[0] + ct * r1[2]};
    const double cp = std::cos(a.psi_rad), sp = std::sin(a.psi_rad);
    const Vec3 r3{cp * r2[0] - sp * r2[1], sp * r2[0] + cp * r2[1], r2[2]};
    const Vec3 got = p.rotate(v);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], r3[i], 1e-12);
}

TEST(Camera, OrbitClampsElevationAndWrapsAzimuth) {
    Camera c;
    c.orbit(370, 200);
    EXPECT_NEAR(c.azimuth_deg, 10.0, 1e-9);
    EXPECT_DOUBLE_EQ(c.elevation_deg, Camera::kMaxElevationDeg);
    const Vec3 up = c.screenUp();
    EXPECT_NEAR(norm(up), 1.0, 1e-12);
    EXPECT_NEAR(dot(up, c.viewDirection()), 0.0, 1e-12);
}

TEST(Camera, ScreenAxesAreRightHandedWithUpTowardsMinusZ) {
    Camera c;  // looking north, slightly down
    c.elevation_deg = 0;
    const Vec3 right = c.screenRight();
    EXPECT_NEAR(right[1], 1.0, 1e-12);  // looking north, east is on the right
    EXPECT_NEAR(c.screenUp()[2], -1.0, 1e-12);
}

TEST(Camera, ZoomAndPanMoveAsDocumented) {
    Camera c;
    c.distance_m = 30;
    c.zoom(2.0);
    EXPECT_DOUBLE_EQ(c.distance_m, 15.0);
    c.zoom(-1.0);  // ignored
    EXPECT_DOUBLE_EQ(c.distance_m, 15.0);
    c.zoom(1e9);
    EXPECT_DOUBLE_EQ(c.distance_m, Camera::kMinDistanceM);
    Camera p;
    const Vec3 before = p.focal_point;
    p.pan(0.5, 0);
    const Vec3 moved = p.focal_point - before;
    const double visible_height = 2 * p.distance_m * std::tan(0.5 * p.view_angle_deg * kDeg);
    EXPECT_NEAR(norm(moved), 0.5 * visible_height, 1e-9);
    EXPECT_NEAR(dot(moved, p.viewDirection()), 0.0, 1e-9);
}

TEST(Camera, RearViewLooksAlongBodyXRaisedInThePlaneOfSymmetry) {
    const Attitude a{25 * kDeg, 10 * kDeg, 40 * kDeg};
    const Camera c = cameraForView(ViewPreset::Rear, a);
    const Pose p = bodyToWorld({0, a.theta_rad, a.psi_rad});  // plane of symmetry at phi = 0
    EXPECT_NEAR(dot(c.viewDirection(), column(p, 0)), std::cos(kRearRaiseDeg * kDeg), 1e-12);
    EXPECT_NEAR(dot(c.viewDirection(), column(p, 1)), 0.0, 1e-12);  // no sideways component
    EXPECT_THROW(parseViewPreset("side"), spinscape::core::InputError);
}

TEST(TriangleMesh, FighterMeshHasTheExpectedParts) {
    const TriangleMesh m = loadObjMesh(AircraftSceneOptions::defaultAircraftMeshPath());
    for (const char* part : {"fuselage", "canopy", "wing", "htail", "vfin"})
        EXPECT_GE(m.partIndex(part), 0) << part;
    const Bounds b = m.bounds();
    EXPECT_GT(b.max[0] - b.min[0], 14.0);  // about 16 m long
    EXPECT_NEAR(b.max[1], -b.min[1], 1e-9);  // symmetric span
    EXPECT_LT(b.min[2], -3.5);              // fin reaches well above (-z) the fuselage
    EXPECT_EQ(m.triangle_part.size(), m.triangles.size());
}

TEST(TriangleMesh, MalformedObjNamesFileAndLine) {
    const auto path = spinscape::testing::scratchFile("bad.obj");
    std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n";
    try {
        loadObjMesh(path);
        FAIL() << "expected InputError";
    } catch (const spinscape::core::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("bad.obj:4"), std::string::npos) << e.what();
    }
    std::ofstream(path) << "v 0 zero 0\n";
    EXPECT_THROW(loadObjMesh(path), spinscape::core::InputError);
    std::filesystem::remove(path);
    EXPECT_THROW(loadObjMesh(path), spinscape::core::InputError);
}

TEST(Scene, SetReplacesByNameAndBoundsFollowVisibility) {
    Scene s;
    s.set("trail", PolylineLayer{{{0, 0, 0}, {10, 0, 0}}});
    s.set("vector", ArrowLayer{{0, 0, 0}, {0, 0, -5}});
    s.set("trail", PolylineLayer{{{0, 0, 0}, {20, 0, 0}}});
    ASSERT_EQ(s.layers().size(), 2u);
    EXPECT_DOUBLE_EQ(s.bounds().max[0], 20.0);
    EXPECT_TRUE(s.setVisible("trail", false));
    EXPECT_DOUBLE_EQ(s.bounds().max[0], 0.0);
    EXPECT_FALSE(s.setVisible("nothing", false));
    EXPECT_TRUE(s.remove("vector"));
    EXPECT_TRUE(s.bounds().empty());
}
