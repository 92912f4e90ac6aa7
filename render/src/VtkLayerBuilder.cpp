#include "VtkLayerBuilder.h"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

namespace spinscape::render::detail {

namespace {

unsigned char toByte(double c) {
    return static_cast<unsigned char>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
}

vtkSmartPointer<vtkUnsignedCharArray> colorArray(const std::vector<Rgb>& colors) {
    auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
    array->SetName("colors");
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(static_cast<vtkIdType>(colors.size()));
    for (size_t i = 0; i < colors.size(); ++i) {
        const unsigned char rgb[3] = {toByte(colors[i].r), toByte(colors[i].g), toByte(colors[i].b)};
        array->SetTypedTuple(static_cast<vtkIdType>(i), rgb);
    }
    return array;
}

vtkSmartPointer<vtkPolyData> meshPolyData(const MeshLayer& layer) {
    const TriangleMesh& mesh = layer.mesh;
    vtkNew<vtkPoints> points;
    points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
    for (size_t i = 0; i < mesh.points.size(); ++i) {
        const Vec3 p = layer.pose.apply(mesh.points[i]);
        points->SetPoint(static_cast<vtkIdType>(i), p.data());
    }
    vtkNew<vtkCellArray> cells;
    for (const auto& t : mesh.triangles) {
        const vtkIdType ids[3] = {t[0], t[1], t[2]};
        cells->InsertNextCell(3, ids);
    }
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetPolys(cells);
    if (layer.vertex_colors.size() == mesh.points.size() && !mesh.points.empty()) {
        poly->GetPointData()->SetScalars(colorArray(layer.vertex_colors));
    } else if (!layer.part_colors.empty() && mesh.triangle_part.size() == mesh.triangles.size()) {
        std::vector<Rgb> per_triangle(mesh.triangles.size(), layer.color);
        for (size_t i = 0; i < per_triangle.size(); ++i) {
            const int part = mesh.triangle_part[i];
            if (part >= 0 && part < static_cast<int>(layer.part_colors.size()))
                per_triangle[i] = layer.part_colors[part];
        }
        poly->GetCellData()->SetScalars(colorArray(per_triangle));
    }
    return poly;
}

void setColor(vtkProperty* property, const Rgb& c) { property->SetColor(c.r, c.g, c.b); }

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* poly, bool use_scalars) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    mapper->SetScalarVisibility(use_scalars);
    mapper->SetColorModeToDirectScalars();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    return actor;
}

}  // namespace

// A matrix whose first column is `x` (length kept) and whose other columns complete an
// orthogonal frame scaled like x: maps the unit arrow of vtkArrowSource onto the vector.
vtkSmartPointer<vtkMatrix4x4> frameAlong(const Vec3& origin, const Vec3& x) {
    const double length = norm(x);
    const Vec3 ux = (1.0 / length) * x;
    const Vec3 helper = std::abs(ux[2]) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
    const Vec3 uy = normalized(cross(helper, ux));
    const Vec3 uz = cross(ux, uy);
    auto m = vtkSmartPointer<vtkMatrix4x4>::New();
    for (int r = 0; r < 3; ++r) {
        m->SetElement(r, 0, length * ux[r]);
        m->SetElement(r, 1, length * uy[r]);
        m->SetElement(r, 2, length * uz[r]);
        m->SetElement(r, 3, origin[r]);
    }
    return m;
}

vtkSmartPointer<vtkPolyData> unitArrow(const ArrowLayer& layer) {
    const double length = norm(layer.vector);
    vtkNew<vtkArrowSource> arrow;  // unit arrow along +x; proportions are relative
    arrow->SetTipLength(std::min(0.5, layer.tip_length_m / length));
    arrow->SetTipRadius(layer.tip_radius_m / length);
    arrow->SetShaftRadius(layer.shaft_radius_m / length);
    arrow->SetTipResolution(16);
    arrow->SetShaftResolution(12);
    arrow->Update();
    return arrow->GetOutput();
}

Props buildProps(const MeshLayer& layer) {
    if (layer.mesh.triangles.empty()) return {};
    auto poly = meshPolyData(layer);
    const bool has_scalars = poly->GetPointData()->GetScalars() || poly->GetCellData()->GetScalars();
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(poly);
    normals->SetFeatureAngle(35.0);  // faceted, low-poly look at hard edges
    normals->SetSplitting(layer.flat_shading);
    normals->ConsistencyOn();
    normals->Update();
    auto actor = actorFor(normals->GetOutput(), has_scalars);
    // Pushed back a little in depth, so curves lying on a surface (fold and Hopf curves,
    // slices) draw over it instead of fighting it for the same pixels.
    actor->GetMapper()->SetRelativeCoincidentTopologyPolygonOffsetParameters(2.0, 2.0);
    vtkProperty* p = actor->GetProperty();
    setColor(p, layer.color);
    p->SetOpacity(layer.opacity);
    p->SetAmbient(0.18);
    p->SetDiffuse(0.80);
    p->SetSpecular(0.25);
    p->SetSpecularPower(20);
    if (layer.flat_shading) p->SetInterpolationToFlat();
    if (layer.show_edges) p->EdgeVisibilityOn();
    return {actor};
}

Props buildProps(const PolylineLayer& layer) {
    if (layer.points.size() < 2) return {};
    vtkNew<vtkPoints> points;
    for (const auto& q : layer.points) points->InsertNextPoint(q.data());
    vtkNew<vtkCellArray> lines;
    if (layer.segments) {
        for (vtkIdType i = 0; i + 1 < static_cast<vtkIdType>(layer.points.size()); i += 2) {
            const vtkIdType ids[2] = {i, i + 1};
            lines->InsertNextCell(2, ids);
        }
    } else {
        lines->InsertNextCell(static_cast<vtkIdType>(layer.points.size()));
        for (vtkIdType i = 0; i < static_cast<vtkIdType>(layer.points.size()); ++i)
            lines->InsertCellPoint(i);
    }
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetLines(lines);
    auto actor = actorFor(poly, false);
    setColor(actor->GetProperty(), layer.color);
    actor->GetProperty()->SetLineWidth(static_cast<float>(layer.width_px));
    actor->GetProperty()->LightingOff();  // a curve reads as one colour from every side
    return {actor};
}

Props buildProps(const ArrowLayer& layer) {
    const double length = norm(layer.vector);
    if (!(length > 0)) return {};
    auto actor = actorFor(unitArrow(layer), false);
    actor->SetUserMatrix(frameAlong(layer.origin, layer.vector));
    setColor(actor->GetProperty(), layer.color);
    actor->GetProperty()->SetAmbient(0.3);
    Props props{actor};
    if (!layer.label.empty()) {
        vtkNew<vtkBillboardTextActor3D> text;
        text->SetInput(layer.label.c_str());
        const Vec3 at = layer.origin + (1.0 + 0.9 / length) * layer.vector;  // just past the tip
        text->SetPosition(at[0], at[1], at[2]);
        vtkTextProperty* tp = text->GetTextProperty();
        tp->SetFontSize(22);
        tp->BoldOn();
        tp->SetColor(layer.color.r, layer.color.g, layer.color.b);
        tp->SetJustificationToCentered();
        tp->SetVerticalJustificationToCentered();
        tp->ShadowOn();
        props.push_back(text);
    }
    return props;
}

Props buildProps(const GridLayer& layer) {
    const double e = layer.half_extent_m;
    const Vec3& c = layer.center;
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> quads;
    const double corners[4][2] = {{-e, -e}, {e, -e}, {e, e}, {-e, e}};
    vtkIdType ids[4];
    for (int i = 0; i < 4; ++i)
        ids[i] = points->InsertNextPoint(c[0] + corners[i][0], c[1] + corners[i][1], c[2]);
    quads->InsertNextCell(4, ids);
    vtkNew<vtkPolyData> plane;
    plane->SetPoints(points);
    plane->SetPolys(quads);
    auto plane_actor = actorFor(plane, false);
    setColor(plane_actor->GetProperty(), layer.plane_color);
    if (layer.lit) {
        plane_actor->GetProperty()->SetAmbient(0.55);
        plane_actor->GetProperty()->SetDiffuse(0.45);
    } else {
        plane_actor->GetProperty()->LightingOff();  // exactly plane_color (GridLayer::lit)
    }

    // Grid lines lifted 2 cm above the plane (towards -z) so they never z-fight with it.
    vtkNew<vtkPoints> line_points;
    vtkNew<vtkCellArray> lines;
    const int n = static_cast<int>(std::floor(e / layer.spacing_m));
    const double z = c[2] - 0.02;
    for (int k = -n; k <= n; ++k) {
        const double s = k * layer.spacing_m;
        const vtkIdType a = line_points->InsertNextPoint(c[0] + s, c[1] - e, z);
        const vtkIdType b = line_points->InsertNextPoint(c[0] + s, c[1] + e, z);
        const vtkIdType p = line_points->InsertNextPoint(c[0] - e, c[1] + s, z);
        const vtkIdType q = line_points->InsertNextPoint(c[0] + e, c[1] + s, z);
        const vtkIdType l1[2] = {a, b}, l2[2] = {p, q};
        lines->InsertNextCell(2, l1);
        lines->InsertNextCell(2, l2);
    }
    vtkNew<vtkPolyData> grid;
    grid->SetPoints(line_points);
    grid->SetLines(lines);
    auto grid_actor = actorFor(grid, false);
    setColor(grid_actor->GetProperty(), layer.line_color);
    grid_actor->GetProperty()->LightingOff();
    return {plane_actor, grid_actor};
}

Props buildProps(const Layer& layer) {
    return std::visit([](const auto& content) { return buildProps(content); }, layer.content);
}

}  // namespace spinscape::render::detail
