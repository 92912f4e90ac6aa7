#pragma once
// The exploration view's camera fitted to what it shows (issue 10): the aircraft of the
// current model at its attitude with its body-axis arrows and their labels. A camera scaled
// by the mesh's size alone left the ALFLEX vehicle filling the frame and cut off at the
// right; here the preset's direction is kept, the camera looks at the centre of the posed
// mesh and arrows, and stands as close as lets all of them project inside the image with a
// margin.

#include "spinscape/render/Camera.h"
#include "spinscape/render/Scene.h"
#include "spinscape/render/TriangleMesh.h"

#include <vector>

namespace spinscape::widgets {
class RenderView;
}

namespace spinscape::app {

/// The body-axis arrows of makeAircraftScene sized for this mesh: render/ draws them for the
/// 20 m fighter (x 11.5 m past a nose at 8.3 m, y 7.5 m past a 4.8 m wing tip, z 5 m), so on
/// the 6 m ALFLEX they dwarfed the vehicle and on the 22 m F-111A they ended inside it. Each
/// reaches the same factor past the mesh's own nose, wing tip and keel (z at least 0.43 of
/// x, as the fighter's), shaft and tip scaled with the x arrow.
void fitAxisArrowsToMesh(render::Scene& scene, const render::TriangleMesh& mesh);

/// World points that must be in the frame: the posed aircraft mesh's vertices and each
/// visible arrow's origin and tip (ground, legends and markers are references only).
std::vector<render::Vec3> aircraftExtent(const render::Scene& scene);

/// `camera`'s direction and view angle, the focal point at the extent's centre, the distance
/// the smallest at which the extent and the arrow labels fit a w x h image with a margin of
/// 6 % of its smaller side. A size below 64 px (a view not laid out yet) is taken as 800x600.
/// The camera unchanged when the scene has no aircraft.
render::Camera frameAircraft(const render::Scene& scene, render::Camera camera, int w, int h);

/// Sets the view's camera to frameAircraft of its scene from `preset`'s direction, and keeps
/// it framed - refitted when the view is resized or refitAircraftView is called (a new
/// attitude) - until the user moves the camera.
void frameAircraftView(widgets::RenderView& view, const render::Camera& preset);
/// Refits a view framed by frameAircraftView whose camera the user has not moved since.
void refitAircraftView(widgets::RenderView& view);

}  // namespace spinscape::app
