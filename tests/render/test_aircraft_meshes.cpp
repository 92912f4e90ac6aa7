// Per-aircraft meshes: each shipped OBJ has its control surfaces as hinged parts, and a
// deflection moves the trailing edges the way the sign convention says (AircraftMesh.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "MotionTestSupport.h"
#include "spinscape/core/Error.h"
#include "ScratchFolder.h"

using namespace spinscape::render;
using namespace spinscape::render::testing;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

/// Centroid of the trailing-edge half of a part (the points aft of the part's mean x).
Vec3 aftCentroid(const TriangleMesh& mesh, const std::string& part) {
    const int k = mesh.partIndex(part);
    std::vector<int> ids;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        if (mesh.triangle_part[t] == k) ids.insert(ids.end(), mesh.triangles[t].begin(), mesh.triangles[t].end());
    double mean_x = 0;
    for (int i : ids) mean_x += mesh.points[i][0];
    mean_x /= static_cast<double>(ids.size());
    Vec3 c{0, 0, 0};
    int n = 0;
    for (int i : ids)
        if (mesh.points[i][0] < mean_x) {
            c = c + mesh.points[i];
            ++n;
        }
    return (1.0 / n) * c;
}
}  // namespace

TEST(AircraftMeshes, ShippedMeshesHaveHingedControlSurfaces) {
    for (const char* name : {"f111a", "f16", "alflex"}) {
        const AircraftMesh m = shippedMesh(name);
        bool e = false, a = false, r = false;
        for (const Hinge& h : m.hinges) {
            e |= h.control == "delta_e";
            a |= h.control == "delta_a";
            r |= h.control == "delta_r";
        }
        EXPECT_TRUE(e && a && r) << name;
        EXPECT_GT(m.mesh.triangles.size(), 200u) << name;
    }
}

TEST(AircraftMeshes, ElevatorDownAileronDifferentialRudderLeft) {
    const AircraftMesh m = shippedMesh("f16");
    ControlDeflections d;
    d.delta_e_rad = 10 * kDeg;
    const TriangleMesh pitched = deflectControlSurfaces(m, d);
    for (const char* part : {"htail_right", "htail_left"})
        EXPECT_GT(aftCentroid(pitched, part)[2], aftCentroid(m.mesh, part)[2] + 0.05) << part;  // z down
    d = {};
    d.delta_a_rad = 10 * kDeg;
    const TriangleMesh rolled = deflectControlSurfaces(m, d);
    EXPECT_GT(aftCentroid(rolled, "flaperon_right")[2], aftCentroid(m.mesh, "flaperon_right")[2] + 0.03);
    EXPECT_LT(aftCentroid(rolled, "flaperon_left")[2], aftCentroid(m.mesh, "flaperon_left")[2] - 0.03);
    d = {};
    d.delta_r_rad = 10 * kDeg;
    const TriangleMesh yawed = deflectControlSurfaces(m, d);
    EXPECT_LT(aftCentroid(yawed, "rudder")[1], aftCentroid(m.mesh, "rudder")[1] - 0.05);  // to port
    // Parts without a hinge stay put.
    EXPECT_NEAR(norm(aftCentroid(yawed, "fuselage") - aftCentroid(m.mesh, "fuselage")), 0.0, 1e-12);
}

TEST(AircraftMeshes, ElevonsTakeBothPitchAndRoll) {
    const AircraftMesh m = shippedMesh("alflex");
    ControlDeflections d;
    d.delta_e_rad = 5 * kDeg;
    d.delta_a_rad = 5 * kDeg;  // right: 10 deg down, left: 0
    const TriangleMesh both = deflectControlSurfaces(m, d);
    EXPECT_GT(aftCentroid(both, "elevon_right")[2], aftCentroid(m.mesh, "elevon_right")[2] + 0.02);
    EXPECT_NEAR(aftCentroid(both, "elevon_left")[2], aftCentroid(m.mesh, "elevon_left")[2], 1e-9);
}

TEST(AircraftMeshes, ModelNamesFindTheirMesh) {
    EXPECT_EQ(findAircraftMesh("f111a").filename(), "f111a.obj");
    EXPECT_EQ(findAircraftMesh("alflex").filename(), "alflex.obj");
    EXPECT_EQ(findAircraftMesh("no_such_model").filename(), "fighter.obj");
    EXPECT_EQ(findAircraftMesh("").filename(), "fighter.obj");
}

TEST(AircraftMeshes, BadHingeLineNamesFileAndLine) {
    const auto path = spinscape::testing::scratchFile("bad_hinge.obj");
    {
        std::ofstream out(path);
        out << "v 0 0 0\nv 1 0 0\nv 0 1 0\ng wing\nf 1 2 3\n# hinge aileron delta_a 1 0 0 0 0 1 0\n";
    }
    try {
        loadAircraftMesh(path);
        FAIL() << "no error";
    } catch (const spinscape::core::InputError& e) {
        EXPECT_NE(std::string(e.what()).find(":6: hinge names group 'aileron'"), std::string::npos) << e.what();
    }
    std::filesystem::remove(path);
}

TEST(AircraftMeshes, ControlSurfacePoseTurnsLikeTheDeflectedMesh) {
    // The renderer turns each hinged part by a pose; it must put every point where
    // deflectControlSurfaces does (elevons with two hinges included).
    for (const std::string name : {"f16", "f111a", "alflex"}) {
        const AircraftMesh aircraft = shippedMesh(name);
        ControlDeflections c;
        c.delta_e_rad = -0.21;
        c.delta_a_rad = 0.17;
        c.delta_r_rad = 0.3;
        const TriangleMesh deflected = deflectControlSurfaces(aircraft, c);
        const std::vector<std::string> parts = hingedParts(aircraft);
        ASSERT_FALSE(parts.empty()) << name;
        for (const std::string& part : parts) {
            const Pose pose = controlSurfacePose(aircraft, part, c);
            const TriangleMesh alone = selectParts(aircraft.mesh, {part}, true);
            const TriangleMesh moved = selectParts(deflected, {part}, true);
            ASSERT_EQ(alone.points.size(), moved.points.size()) << name << " " << part;
            ASSERT_GT(alone.points.size(), 2u) << name << " " << part;
            double worst = 0;
            for (std::size_t i = 0; i < alone.points.size(); ++i)
                worst = std::max(worst, norm(pose.apply(alone.points[i]) - moved.points[i]));
            EXPECT_LT(worst, 1e-12) << name << " " << part;
        }
        // The rest plus the parts is the whole mesh.
        EXPECT_EQ(selectParts(aircraft.mesh, parts, false).triangles.size() +
                      selectParts(aircraft.mesh, parts, true).triangles.size(),
                  aircraft.mesh.triangles.size());
    }
}
