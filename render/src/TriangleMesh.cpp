#include "spinscape/render/TriangleMesh.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "spinscape/core/Error.h"

namespace spinscape::render {

using core::InputError;

Bounds TriangleMesh::bounds() const {
    Bounds b;
    for (const auto& p : points) b.include(p);
    return b;
}

int TriangleMesh::partIndex(const std::string& name) const {
    for (size_t i = 0; i < part_names.size(); ++i)
        if (part_names[i] == name) return static_cast<int>(i);
    return -1;
}

namespace {

struct ObjParser {
    std::string file;
    TriangleMesh mesh;
    int current_part = -1;
    int line_no = 0;

    [[noreturn]] void fail(const std::string& what) const {
        throw InputError(file + ":" + std::to_string(line_no) + ": " + what);
    }

    void vertex(std::istringstream& in) {
        Vec3 p{};
        for (double& c : p) {
            std::string word;
            if (!(in >> word)) fail("vertex needs 3 coordinates");
            char* end = nullptr;
            c = std::strtod(word.c_str(), &end);
            if (*end != '\0' || !std::isfinite(c)) fail("'" + word + "' is not a finite number");
        }
        mesh.points.push_back(p);
    }

    int index(const std::string& word) const {
        // "7", "7/1", "7//3", "-2/..." : only the position index matters here.
        const std::string head = word.substr(0, word.find('/'));
        char* end = nullptr;
        const long i = std::strtol(head.c_str(), &end, 10);
        const long n = static_cast<long>(mesh.points.size());
        if (head.empty() || *end != '\0' || i == 0) fail("bad vertex index '" + word + "'");
        const long zero_based = i > 0 ? i - 1 : n + i;
        if (zero_based < 0 || zero_based >= n)
            fail("vertex index " + head + " out of range (" + std::to_string(n) + " vertices so far)");
        return static_cast<int>(zero_based);
    }

    void polygon(std::istringstream& in) {
        std::vector<int> ids;
        std::string word;
        while (in >> word) ids.push_back(index(word));
        if (ids.size() < 3) fail("face needs at least 3 vertices");
        if (current_part < 0) group("default");
        for (size_t k = 1; k + 1 < ids.size(); ++k) {
            mesh.triangles.push_back({ids[0], ids[k], ids[k + 1]});
            mesh.triangle_part.push_back(current_part);
        }
    }

    void group(const std::string& name) {
        current_part = mesh.partIndex(name);
        if (current_part < 0) {
            mesh.part_names.push_back(name);
            current_part = static_cast<int>(mesh.part_names.size()) - 1;
        }
    }
};

}  // namespace

TriangleMesh loadObjMesh(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path.string() + ": cannot open mesh file");
    ObjParser parser{path.string()};
    std::string line;
    while (std::getline(in, line)) {
        ++parser.line_no;
        std::istringstream words(line);
        std::string tag;
        if (!(words >> tag) || tag[0] == '#') continue;
        if (tag == "v") {
            parser.vertex(words);
        } else if (tag == "f") {
            parser.polygon(words);
        } else if (tag == "g" || tag == "o") {
            std::string name;
            words >> name;
            parser.group(name.empty() ? "default" : name);
        }
        // vt, vn, usemtl, mtllib, s: not needed for flat-shaded rendering.
    }
    if (parser.mesh.triangles.empty()) throw InputError(path.string() + ": mesh has no faces");
    return std::move(parser.mesh);
}

}  // namespace spinscape::render
