#include "VtkLayerCache.h"

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <unordered_set>

namespace spinscape::render::detail {

namespace {

bool same(const Rgb& a, const Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }
bool same(const std::vector<Rgb>& a, const std::vector<Rgb>& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const Rgb& x, const Rgb& y) { return same(x, y); });
}
bool sameGeometry(const TriangleMesh& a, const TriangleMesh& b) {
    return a.points == b.points && a.triangles == b.triangles && a.triangle_part == b.triangle_part;
}

/// The rigid motion taking the pose the props were built with (baked into their points) to
/// the new one: M = R1 R0^T, t = t1 - M t0.
vtkSmartPointer<vtkMatrix4x4> poseDelta(const Pose& built, const Pose& now) {
    const auto& a = built.rotation;
    const auto& b = now.rotation;
    auto m = vtkSmartPointer<vtkMatrix4x4>::New();
    double r[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            r[i][j] = b[3 * i] * a[3 * j] + b[3 * i + 1] * a[3 * j + 1] + b[3 * i + 2] * a[3 * j + 2];
            m->SetElement(i, j, r[i][j]);
        }
    for (int i = 0; i < 3; ++i)
        m->SetElement(i, 3, now.translation[i] - (r[i][0] * built.translation[0] + r[i][1] * built.translation[1] +
                                                  r[i][2] * built.translation[2]));
    return m;
}

vtkPolyDataMapper* polyMapper(vtkProp* prop) {
    auto* actor = vtkActor::SafeDownCast(prop);
    return actor ? vtkPolyDataMapper::SafeDownCast(actor->GetMapper()) : nullptr;
}

bool update(Props& props, const MeshLayer& built, const MeshLayer& now) {
    if (props.size() != 1 || !sameGeometry(built.mesh, now.mesh) || !same(built.color, now.color) ||
        !same(built.part_colors, now.part_colors) || !same(built.vertex_colors, now.vertex_colors) ||
        built.opacity != now.opacity || built.flat_shading != now.flat_shading || built.show_edges != now.show_edges)
        return false;
    auto* actor = vtkActor::SafeDownCast(props[0]);
    if (!actor) return false;
    actor->SetUserMatrix(poseDelta(built.pose, now.pose));
    return true;
}

bool update(Props& props, const PolylineLayer& built, const PolylineLayer& now) {
    vtkPolyDataMapper* mapper = props.size() == 1 ? polyMapper(props[0]) : nullptr;
    if (!mapper || now.points.size() < 2 || !same(built.color, now.color) || built.width_px != now.width_px ||
        built.segments != now.segments)
        return false;
    // New points and cells into the same mapper: one buffer upload, no new shader program.
    const Props fresh = buildProps(now);
    vtkPolyDataMapper* from = fresh.size() == 1 ? polyMapper(fresh[0]) : nullptr;
    if (!from) return false;
    mapper->SetInputData(vtkPolyData::SafeDownCast(from->GetInput()));
    return true;
}

bool update(Props& props, const ArrowLayer& built, const ArrowLayer& now) {
    const double l0 = norm(built.vector), l1 = norm(now.vector);
    const bool labelled = !now.label.empty();
    if (!(l0 > 0) || !(l1 > 0) || built.label != now.label || !same(built.color, now.color) ||
        props.size() != (labelled ? 2u : 1u))
        return false;
    auto* actor = vtkActor::SafeDownCast(props[0]);
    vtkPolyDataMapper* mapper = polyMapper(props[0]);
    if (!actor || !mapper) return false;
    if (l0 != l1 || built.shaft_radius_m != now.shaft_radius_m || built.tip_length_m != now.tip_length_m ||
        built.tip_radius_m != now.tip_radius_m) {
        // The tip's size is in metres, so a new length changes the unit arrow's proportions.
        mapper->SetInputData(unitArrow(now));
    }
    actor->SetUserMatrix(frameAlong(now.origin, now.vector));
    if (labelled) {
        auto* text = vtkBillboardTextActor3D::SafeDownCast(props[1]);
        if (!text) return false;
        // The text texture stays; only its anchor moves (as in VtkLayerBuilder: past the tip).
        const Vec3 at = now.origin + (1.0 + 0.9 / l1) * now.vector;
        text->SetPosition(at[0], at[1], at[2]);
    }
    return true;
}

bool update(Props& props, const GridLayer& built, const GridLayer& now) {
    if (props.size() != 2 || built.half_extent_m != now.half_extent_m || built.spacing_m != now.spacing_m ||
        !same(built.plane_color, now.plane_color) || !same(built.line_color, now.line_color) || built.lit != now.lit)
        return false;
    const Vec3 d = now.center - built.center;
    for (vtkProp* p : props) {
        auto* actor = vtkActor::SafeDownCast(p);
        if (!actor) return false;
        actor->SetPosition(d[0], d[1], d[2]);
    }
    return true;
}

bool update(Props& props, const LabelLayer& built, const LabelLayer& now) {
    if (!same(built.color, now.color) || built.font_px != now.font_px || built.bold != now.bold) return false;
    std::size_t k = 0;
    for (std::size_t i = 0; i < now.labels.size(); ++i) {
        if (now.labels[i].text.empty()) continue;
        auto* text = k < props.size() ? vtkTextActor::SafeDownCast(props[k]) : nullptr;
        if (!text || text->GetInput() == nullptr || now.labels[i].text != text->GetInput()) return false;
        const Vec3& at = now.labels[i].at;
        text->GetPositionCoordinate()->SetValue(at[0], at[1], at[2]);
        ++k;
    }
    return k == props.size();
}

bool update(Props&, const LegendLayer& built, const LegendLayer& now) {
    if (built.title != now.title || built.x != now.x || built.y != now.y || built.font_px != now.font_px ||
        built.entries.size() != now.entries.size())
        return false;
    for (std::size_t i = 0; i < now.entries.size(); ++i)
        if (built.entries[i].text != now.entries[i].text || !same(built.entries[i].color, now.entries[i].color) ||
            built.entries[i].line != now.entries[i].line)
            return false;
    return true;
}

bool update(Props& props, const MarkerLayer& built, const MarkerLayer& now) {
    if (props.size() != 1 || built.radius_m != now.radius_m || !same(built.color, now.color)) return false;
    auto* actor = vtkActor::SafeDownCast(props[0]);
    if (!actor) return false;
    const Vec3 d = now.at - built.at;
    actor->SetPosition(d[0], d[1], d[2]);
    return true;
}

/// Updates props (made from built) to show now; false when they must be rebuilt.
bool updateInPlace(Props& props, const LayerContent& built, const LayerContent& now) {
    if (built.index() != now.index()) return false;
    return std::visit(
        [&](const auto& b) {
            using T = std::decay_t<decltype(b)>;
            return update(props, b, std::get<T>(now));
        },
        built);
}

}  // namespace

void VtkLayerCache::apply(const Scene& scene, vtkRenderer* renderer) {
    rebuilt_ = updated_ = 0;
    std::unordered_set<std::string> shown_names;
    Props next;
    for (const Layer& layer : scene.layers()) {
        // A hidden layer's props leave the renderer below, which frees their GL resources;
        // text actors would then draw without their texture (they only re-render it when
        // the text changes), so a layer shown again is built afresh.
        if (!layer.visible) continue;
        shown_names.insert(layer.name);
        auto it = entries_.find(layer.name);
        if (it == entries_.end()) {
            it = entries_.emplace(layer.name, Entry{layer.content, buildProps(layer)}).first;
            ++rebuilt_;
        } else if (updateInPlace(it->second.props, it->second.built, layer.content)) {
            ++updated_;
        } else {
            it->second = Entry{layer.content, buildProps(layer)};
            ++rebuilt_;
        }
        for (const auto& p : it->second.props) next.push_back(p);
    }
    for (auto it = entries_.begin(); it != entries_.end();)
        it = shown_names.count(it->first) ? std::next(it) : entries_.erase(it);
    if (next == shown_) return;
    // Props that stay are re-listed in scene order without RemoveViewProp, which would free
    // their buffers and textures; props no longer shown (hidden, gone or rebuilt layers) are
    // removed properly (shown_ still holds them, so no address has been reused).
    std::unordered_set<vtkProp*> keep;
    for (const auto& p : next) keep.insert(p);
    for (const auto& p : shown_)
        if (!keep.count(p) && renderer->HasViewProp(p)) renderer->RemoveViewProp(p);
    renderer->GetViewProps()->RemoveAllItems();
    for (const auto& p : next) renderer->AddViewProp(p);
    shown_ = std::move(next);
}

void VtkLayerCache::clear(vtkRenderer* renderer) {
    renderer->RemoveAllViewProps();
    entries_.clear();
    shown_.clear();
}

}  // namespace spinscape::render::detail
