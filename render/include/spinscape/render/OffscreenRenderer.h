#pragma once
// Renders scenes to Images through an OSMesa context and VTK's generic OpenGL render window
// (docs/headless-rendering.md): no display, no window system, and the GUI shows the very
// same pixels. Programs that link render must also link the GLX shim object
// (spinscape::render_glx_shim) and set ENABLE_EXPORTS, or VTK's GLEW cannot initialise.

#include <memory>

#include "spinscape/render/Camera.h"
#include "spinscape/render/Image.h"
#include "spinscape/render/Scene.h"

namespace spinscape::render {

class OffscreenRenderer {
public:
    /// Creates the OSMesa context. Throws std::runtime_error if OSMesa cannot make one.
    OffscreenRenderer();
    ~OffscreenRenderer();
    OffscreenRenderer(const OffscreenRenderer&) = delete;
    OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

    /// Replaces the drawn scene (rebuilds its actors; cheap for meshes of a few 1000 faces).
    void setScene(const Scene& scene);
    /// Renders the current scene. Precondition: 1 <= width, height <= 16384.
    /// Throws std::runtime_error if OpenGL initialisation fails (message says why).
    Image render(const Camera& camera, int width, int height);
    /// Convenience: setScene + render.
    Image render(const Scene& scene, const Camera& camera, int width, int height);

    /// Multisample count for anti-aliasing (0 = off). Default 4.
    void setMultiSamples(int samples);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace spinscape::render
