#include "spinscape/render/OffscreenRenderer.h"

// OSMesa first: its GL declarations are the ones this file calls (glFinish).
#include <GL/osmesa.h>

#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLightKit.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <stdexcept>
#include <string>

#include "VtkLayerCache.h"
#include "spinscape/render/EdgeAntialiasing.h"

namespace spinscape::render {

// Why each step (docs/headless-rendering.md, fact 7): VTK's generic window draws into
// whatever context is current; we own an OSMesa context and a CPU buffer it renders into.
// OSMesa is single-buffered, so VTK must not expect a back buffer. The pixels land in the
// buffer bottom row first.
struct OffscreenRenderer::Impl {
    OSMesaContext context = nullptr;
    std::vector<std::uint8_t> buffer;
    int width = 0;
    int height = 0;
    bool initialized = false;
    int multisamples = 4;
    bool fast_antialiasing = false;  // the current scene's choice: edge blend instead of multisampling
    vtkSmartPointer<vtkGenericOpenGLRenderWindow> window =
        vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
    vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
    detail::VtkLayerCache layers;  // props kept between scenes: animation frames move them in place

    Impl() {
        context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
        if (!context) throw std::runtime_error("OSMesa: cannot create an off-screen GL context");
        vtkNew<vtkLightKit> lights;  // key, fill and back lights: shape reads without a headlight glare
        lights->AddLightsToRenderer(renderer);
        renderer->GradientBackgroundOn();
        window->AddRenderer(renderer);
    }

    ~Impl() {
        if (initialized && OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
            layers.clear(renderer);
            window->Finalize();  // releases GL objects while their context is current
        }
        renderer = nullptr;
        window = nullptr;
        OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(context);
    }

    void makeCurrent(int w, int h) {
        if (w != width || h != height || buffer.empty()) {
            buffer.assign(static_cast<size_t>(w) * static_cast<size_t>(h) * 4, 0);
            width = w;
            height = h;
        }
        if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, w, h))
            throw std::runtime_error("OSMesa: cannot make the context current at " +
                                     std::to_string(w) + "x" + std::to_string(h));
        window->SetSize(w, h);
        if (initialized) return;
        window->SetOwnContext(false);
        window->SetDoubleBuffer(false);
        window->SetMultiSamples(multisamples);
        window->SetIsCurrent(true);
        window->SetReadyForRendering(true);
        if (!window->InitializeFromCurrentContext())
            throw std::runtime_error(
                "VTK could not initialise OpenGL on the OSMesa context (is the GLX shim linked "
                "into this executable with ENABLE_EXPORTS?)");
        initialized = true;
    }

    void applyCamera(const Camera& c) {
        vtkCamera* cam = renderer->GetActiveCamera();
        const Vec3 pos = c.position();
        const Vec3 up = c.screenUp();
        cam->SetFocalPoint(c.focal_point.data());
        cam->SetPosition(pos.data());
        cam->SetViewUp(up.data());
        cam->SetViewAngle(c.view_angle_deg);
        renderer->ResetCameraClippingRange();
    }

    Image readBack() const {
        Image image(width, height);
        const size_t row = static_cast<size_t>(width) * 4;
        for (int y = 0; y < height; ++y) {
            const std::uint8_t* src = buffer.data() + static_cast<size_t>(height - 1 - y) * row;
            std::uint8_t* dst = image.rgba.data() + static_cast<size_t>(y) * row;
            for (size_t i = 0; i < row; i += 4) {
                dst[i] = src[i];
                dst[i + 1] = src[i + 1];
                dst[i + 2] = src[i + 2];
                dst[i + 3] = 255;  // the background's alpha is not opaque (fact 7): images are
            }
        }
        return image;
    }
};

OffscreenRenderer::OffscreenRenderer() : impl_(std::make_unique<Impl>()) {}
OffscreenRenderer::~OffscreenRenderer() = default;

void OffscreenRenderer::setMultiSamples(int samples) {
    impl_->multisamples = samples < 0 ? 0 : samples;
    impl_->window->SetMultiSamples(impl_->multisamples);
}

void OffscreenRenderer::setScene(const Scene& scene) {
    if (impl_->initialized) impl_->makeCurrent(impl_->width, impl_->height);
    vtkRenderer* r = impl_->renderer;
    r->SetBackground(scene.background_bottom.r, scene.background_bottom.g, scene.background_bottom.b);
    r->SetBackground2(scene.background_top.r, scene.background_top.g, scene.background_top.b);
    impl_->layers.apply(scene, r);
    impl_->fast_antialiasing = scene.fast_antialiasing;
}

Image OffscreenRenderer::render(const Camera& camera, int width, int height) {
    if (width < 1 || height < 1 || width > 16384 || height > 16384)
        throw std::invalid_argument("OffscreenRenderer::render: size out of range");
    impl_->makeCurrent(width, height);
    impl_->window->SetMultiSamples(impl_->fast_antialiasing ? 0 : impl_->multisamples);
    impl_->applyCamera(camera);
    impl_->window->Render();
    glFinish();
    Image image = impl_->readBack();
    // On the read-back frame rather than VTK's FXAA pass, which on llvmpipe cost as much
    // as the whole scene (EdgeAntialiasing.h).
    if (impl_->fast_antialiasing) antialiasEdges(image);
    return image;
}

Image OffscreenRenderer::render(const Scene& scene, const Camera& camera, int width, int height) {
    setScene(scene);
    return render(camera, width, height);
}

}  // namespace spinscape::render
