// Render performance on the llvmpipe software rasteriser (the only GL here: OSMesa).
//   BM_HeadlessPng800x600: what `spinscape render --size 800x600` does after start-up -
//     load the mesh, build the scene, create a renderer, render, encode, write the PNG.
//   BM_OrbitFrame800x600: one frame of an orbiting camera with the scene and window reused,
//     i.e. the 3-D view's interactive frame rate (items_per_second = frames per second).
//   BM_OrbitFrame400x300: the reduced resolution used while dragging.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "spinscape/render/AircraftScene.h"
#include "spinscape/render/OffscreenRenderer.h"
#include "spinscape/render/Png.h"

using namespace spinscape::render;

namespace {

const Attitude kAttitude{30 * 3.14159265358979 / 180, 10 * 3.14159265358979 / 180, 0};

void BM_HeadlessPng800x600(benchmark::State& state) {
    const auto path = std::filesystem::temp_directory_path() / "spinscape_bench_render.png";
    for (auto _ : state) {
        AircraftSceneOptions o;
        o.attitude = kAttitude;
        OffscreenRenderer renderer;
        const Image image = renderer.render(makeAircraftScene(o), cameraForView(ViewPreset::Rear, kAttitude), 800, 600);
        writePng(image, path);
    }
    std::filesystem::remove(path);
}
// Wall-clock time: llvmpipe rasterises on worker threads, so main-thread CPU time is not
// the frame time.
BENCHMARK(BM_HeadlessPng800x600)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

void orbit(benchmark::State& state, int w, int h) {
    AircraftSceneOptions o;
    o.attitude = kAttitude;
    OffscreenRenderer renderer;
    renderer.setScene(makeAircraftScene(o));
    Camera camera = cameraForView(ViewPreset::ThreeQuarter, kAttitude);
    benchmark::DoNotOptimize(renderer.render(camera, w, h));  // first frame compiles shaders
    for (auto _ : state) {
        camera.orbit(2.0, 0.0);
        Image image = renderer.render(camera, w, h);
        benchmark::DoNotOptimize(image.rgba.data());
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_OrbitFrame800x600(benchmark::State& state) { orbit(state, 800, 600); }
void BM_OrbitFrame400x300(benchmark::State& state) { orbit(state, 400, 300); }
BENCHMARK(BM_OrbitFrame800x600)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(BM_OrbitFrame400x300)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

}  // namespace
