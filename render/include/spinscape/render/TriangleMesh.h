#pragma once
// A triangle mesh in plain arrays, with named parts (OBJ groups) so scenes can colour them.

#include <filesystem>
#include <string>
#include <vector>

#include "spinscape/render/Geometry.h"

namespace spinscape::render {

struct TriangleMesh {
    std::vector<Vec3> points;
    std::vector<std::array<int, 3>> triangles;  ///< indices into points, outward winding
    std::vector<int> triangle_part;             ///< per triangle, index into part_names
    std::vector<std::string> part_names;

    Bounds bounds() const;
    /// Index of the part called name, or -1.
    int partIndex(const std::string& name) const;
};

/// Reads a Wavefront OBJ file (v, f, g/o lines; polygons are fan-triangulated; texture and
/// normal indices ignored; negative indices supported). Throws core::InputError naming the
/// file and line for unreadable files, malformed numbers and out-of-range indices.
TriangleMesh loadObjMesh(const std::filesystem::path& path);

}  // namespace spinscape::render
