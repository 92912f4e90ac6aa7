#pragma once
// A scene is plain data: an ordered list of named layers, each built from core-style values
// (points, colours, poses). The off-screen renderer turns layers into VTK actors; nothing here
// knows VTK, so core results (branches, trajectories) can be put on screen without it.
//
// Adding a kind of layer: add a struct below, add it to LayerContent, and give
// VtkLayerBuilder (render/src) one function that makes its actors. Planned ones map as:
//   equilibrium surface coloured by stability -> MeshLayer with vertex_colors
//   fold curves, trajectory trail             -> PolylineLayer
//   velocity / angular-velocity vectors       -> ArrowLayer

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "spinscape/render/Geometry.h"
#include "spinscape/render/TriangleMesh.h"

namespace spinscape::render {

/// A triangle mesh placed by pose. Colour precedence: vertex_colors (one per point,
/// interpolated), then part_colors (one per mesh part), then color.
struct MeshLayer {
    TriangleMesh mesh;
    Pose pose;
    Rgb color{0.75, 0.75, 0.75};
    std::vector<Rgb> part_colors;
    std::vector<Rgb> vertex_colors;
    double opacity = 1.0;
    bool flat_shading = true;   ///< faceted look; false for smooth surfaces
    bool show_edges = false;
};

/// A connected line through points (world coordinates), e.g. a trajectory or a fold curve.
struct PolylineLayer {
    std::vector<Vec3> points;
    Rgb color{1, 1, 1};
    double width_px = 2.0;
    /// Consecutive pairs of points are separate segments (ticks, slice lines), not one line.
    bool segments = false;
};

/// A 3-D arrow from origin along vector (world), with an optional text label at its tip.
struct ArrowLayer {
    Vec3 origin{0, 0, 0};
    Vec3 vector{1, 0, 0};
    Rgb color{1, 1, 1};
    std::string label;
    double shaft_radius_m = 0.08;
    double tip_length_m = 0.9;
    double tip_radius_m = 0.25;
};

/// A horizontal square ground plane at height center[2] with grid lines.
struct GridLayer {
    Vec3 center{0, 0, 0};
    double half_extent_m = 50;
    double spacing_m = 5;
    Rgb plane_color{0.55, 0.56, 0.52};
    Rgb line_color{0.40, 0.41, 0.38};
    /// false: the plane is drawn unlit, in exactly plane_color. Under the renderer's
    /// directional lights a flat plane is one shade anyway, and on llvmpipe the lit shader
    /// over the half of the frame a ground covers was the costliest pixel work of the motion
    /// view (issue 12's movie speed).
    bool lit = true;
};

/// Text anchored at world points, drawn over the 3-D scene so no surface can hide it: tick
/// values, axis titles, region labels. Centred on its point.
struct LabelLayer {
    struct Label {
        Vec3 at{0, 0, 0};
        std::string text;
    };
    std::vector<Label> labels;
    Rgb color{0.08, 0.08, 0.08};
    int font_px = 14;
    bool bold = false;
};

/// A legend box at a corner of the image: per entry a filled swatch (or a line sample)
/// in its colour and the text.
struct LegendLayer {
    struct Entry {
        std::string text;
        Rgb color{0, 0, 0};
        bool line = false;  ///< a line sample (curves) instead of a filled square (regions)
    };
    std::string title;
    std::vector<Entry> entries;
    /// The box's top-left corner as a fraction of the image (0, 0 bottom-left).
    double x = 0.015, y = 0.985;
    int font_px = 14;
};

/// A marker ball at a world point (e.g. the selected equilibrium on a surface).
struct MarkerLayer {
    Vec3 at{0, 0, 0};
    double radius_m = 0.35;
    Rgb color{1.0, 0.85, 0.0};
};

using LayerContent =
    std::variant<MeshLayer, PolylineLayer, ArrowLayer, GridLayer, LabelLayer, LegendLayer, MarkerLayer>;

struct Layer {
    std::string name;
    bool visible = true;
    LayerContent content;
};

class Scene {
public:
    /// Background gradient: bottom of the image to top.
    Rgb background_bottom{0.78, 0.80, 0.84};
    Rgb background_top{0.40, 0.52, 0.68};
    /// Smooth edges with an FXAA-style edge blend on the read-back image (EdgeAntialiasing.h)
    /// instead of the renderer's multisampling: for animated views, where 4x multisampling
    /// on llvmpipe costs 2.6 times the whole frame (issue 12's frame rate).
    bool fast_antialiasing = false;

    /// Appends a layer; a later layer with the same name replaces the earlier one in place.
    void set(std::string name, LayerContent content, bool visible = true);
    /// Removes the layer called name; returns whether it existed.
    bool remove(const std::string& name);
    Layer* find(const std::string& name);
    const Layer* find(const std::string& name) const;
    /// Shows or hides a layer; returns false if there is no such layer.
    bool setVisible(const std::string& name, bool visible);
    const std::vector<Layer>& layers() const { return layers_; }

    /// World bounds of the visible layers (ground grids excluded: they are references).
    Bounds bounds() const;

private:
    std::vector<Layer> layers_;
};

}  // namespace spinscape::render
