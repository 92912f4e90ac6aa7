#include "gui/SurfaceResultScene.h"

#include <algorithm>
#include <cmath>

namespace spinscape::app {

namespace an = core::analysis;
namespace cont = core::continuation;

namespace {

bool isCodimensionTwo(cont::SpecialPointType t) {
    using T = cont::SpecialPointType;
    return t == T::CP || t == T::BT || t == T::GH || t == T::ZH;
}

// The axis title as SceneFigures' surfaceData writes it: "name [unit]", no unit for "1".
std::string axisLabel(const core::Variable& v) {
    return v.display_unit.empty() || v.display_unit == "1" ? v.name : v.name + " [" + v.display_unit + "]";
}

// The rows' eigenvalue real parts per vertex (internal units, 1/s, as the JSON holds them;
// a non-finite real part reads as 0 there). All vertices or none, as addSurfaceDetails.
std::vector<std::vector<double>> realParts(const an::EquilibriumSurface& s) {
    std::vector<std::vector<double>> out;
    out.reserve(s.vertices.size());
    for (const an::SurfaceVertex& v : s.vertices) {
        if (v.branch < 0 || v.point < 0 || static_cast<std::size_t>(v.branch) >= s.branches.size()) return {};
        const auto& points = s.branches[static_cast<std::size_t>(v.branch)].points;
        if (static_cast<std::size_t>(v.point) >= points.size()) return {};
        const Eigen::VectorXcd& mu = points[static_cast<std::size_t>(v.point)].eigenvalues;
        if (mu.size() == 0) return {};
        std::vector<double> re(static_cast<std::size_t>(mu.size()));
        for (Eigen::Index i = 0; i < mu.size(); ++i)
            re[static_cast<std::size_t>(i)] = std::isfinite(mu[i].real()) ? mu[i].real() : 0.0;
        out.push_back(std::move(re));
    }
    return out;
}

}  // namespace

render::SurfaceSceneData surfaceSceneData(const core::DynamicalSystem& system, const an::EquilibriumSurface& s) {
    const core::Variable& v1 = system.parameters()[static_cast<std::size_t>(s.parameter1)];
    const core::Variable& v2 = system.parameters()[static_cast<std::size_t>(s.parameter2)];
    const core::Variable& lifted = system.states()[static_cast<std::size_t>(s.lifted_state)];
    render::SurfaceSceneData data;
    data.vertices.reserve(s.vertices.size());
    data.stability.reserve(s.vertices.size());
    for (const an::SurfaceVertex& v : s.vertices) {
        data.vertices.push_back({v1.toDisplay(v.parameter1), v2.toDisplay(v.parameter2),
                                 lifted.toDisplay(v.state[s.lifted_state])});
        data.stability.push_back(v.stability.label);
    }
    data.triangles = s.triangles;
    for (const an::SurfaceCurve& c : s.fold_curves) {
        render::SurfaceSceneData::Curve curve{std::string(cont::label(c.type)), {}};
        curve.points.reserve(c.points.size());
        for (const an::SurfaceCurvePoint& q : c.points)
            curve.points.push_back({v1.toDisplay(q.parameter1), v2.toDisplay(q.parameter2),
                                    lifted.toDisplay(q.state[s.lifted_state])});
        data.curves.push_back(std::move(curve));
    }
    data.axis_labels = {axisLabel(v1), axisLabel(v2), axisLabel(lifted)};
    if (auto re = realParts(s); re.size() == data.vertices.size()) data.real_parts = std::move(re);
    // CP/BT/GH/ZH where their position is known (finite), as addSurfaceDetails reads them.
    for (const an::SurfaceCurve& c : s.fold_curves)
        for (const cont::SpecialPoint& sp : c.special_points) {
            if (!isCodimensionTwo(sp.type) || std::max(s.parameter1, s.parameter2) >= sp.parameters.size() ||
                s.lifted_state >= sp.state.size())
                continue;
            const double a = v1.toDisplay(sp.parameters[s.parameter1]), b = v2.toDisplay(sp.parameters[s.parameter2]);
            const double h = lifted.toDisplay(sp.state[s.lifted_state]);
            if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(h)) continue;
            data.special_points.push_back({std::string(cont::label(sp.type)), {a, b, h}});
        }
    return data;
}

SurfaceView makeSurfaceView(const core::DynamicalSystem& system, const an::EquilibriumSurface& surface) {
    SurfaceView view;
    view.data = surfaceSceneData(system, surface);
    view.scene = render::makeSurfaceScene(view.data);
    return view;
}

}  // namespace spinscape::app
