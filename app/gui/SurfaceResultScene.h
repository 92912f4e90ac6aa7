#pragma once
// The equilibrium surface of a computed result drawn straight from it (issue 10 item 9): the
// scene's data read from the core EquilibriumSurface itself, not from its JSON document
// (building and reading ~4 k vertices with their rows' eigenvalues as JSON took most of the
// 21-row ALFLEX surface's time on the GUI thread). Same values as figures::surfaceData of
// analysis::surfaceJson, number for number: display units, the rows' eigenvalue real parts
// per vertex, the codimension-two points of the curves.

#include <string>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/analysis/EquilibriumSurface.h"
#include "spinscape/render/Scene.h"
#include "spinscape/render/SurfaceScene.h"

namespace spinscape::app {

render::SurfaceSceneData surfaceSceneData(const core::DynamicalSystem& system,
                                          const core::analysis::EquilibriumSurface& surface);

/// The data and its scene, built together (both are plain data: safe on a worker thread).
struct SurfaceView {
    render::SurfaceSceneData data;
    render::Scene scene;
};
SurfaceView makeSurfaceView(const core::DynamicalSystem& system, const core::analysis::EquilibriumSurface& surface);

}  // namespace spinscape::app
