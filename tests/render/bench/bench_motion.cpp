// Motion performance on llvmpipe (issue 12, Performance):
//   BM_AnimatedAircraft800x600: one playback frame of the F-111A's animated view - the scene
//     at the new time (posed control surfaces, V and omega, wing-tip trails, flight path,
//     ground), its actors moved in place, rendered; items_per_second = frames per second
//     (goal >= 30). ...Rebuilt: the same with every actor rebuilt per frame (the old way).
//   BM_MotionSceneDataOnly / BM_MotionRasterOnly800x600/<samples>: where a frame's time
//     goes (scene data alone; re-rendering one scene: 4 or 2 multisamples, 0 = FXAA).
//   BM_Movie10s30fps1280x720: a 10 s, 30 fps, 1280x720 MP4 (300 frames) rendered and
//     encoded headless, end to end (goal < 15 s); encoding runs on its own thread.
// cpu_ms_per_frame / cpu_s: the process's CPU time, llvmpipe's threads included: on the
// shared, loaded machine that says more than wall time.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "spinscape/core/io/CsvTable.h"
#include "spinscape/core/io/ResourceDir.h"
#include "spinscape/render/EdgeAntialiasing.h"
#include "spinscape/render/MovieRender.h"

using namespace spinscape::render;

namespace {

/// A 12 s spinning descent: yaw rate 60 deg/s, roll oscillating, alpha 60 deg, controls moving.
AircraftHistory spinHistory() {
    std::ostringstream csv;
    csv << "t[s],V[ft/s],alpha[deg],beta[deg],p[deg/s],q[deg/s],r[deg/s],phi[deg],theta[deg],psi[deg],"
           "x[ft],y[ft],h[ft],delta_e[deg],delta_a[deg],delta_r[deg]\n";
    for (int i = 0; i <= 120; ++i) {
        const double t = 0.1 * i;
        csv << t << ",300,60," << 5 * std::sin(t) << "," << -30 + 10 * std::sin(2 * t) << ",0,-60,"
            << 20 * std::sin(2 * t) << ",-30," << std::remainder(-60 * t, 360.0) << "," << 100 * std::sin(t) << ","
            << 100 * std::cos(t) << "," << 20000 - 250 * t << ",-25," << 15 * std::sin(t) << ",30\n";
    }
    return AircraftHistory::fromCsv(spinscape::core::parseCsv(csv.str(), "spin.csv"));
}

/// CPU seconds of the whole process, llvmpipe's rasteriser threads included: on the shared,
/// loaded machine wall time says little, this says what a frame costs.
double processCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void reportCpuPerFrame(benchmark::State& state, double cpu0) {
    state.counters["cpu_ms_per_frame"] =
        1e3 * (processCpuSeconds() - cpu0) / static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations()));
}

AircraftMesh f111a() { return loadAircraftMesh(spinscape::core::resourceDir() / "meshes" / "f111a.obj"); }

void animate(benchmark::State& state, bool rebuild_every_frame) {
    const AircraftMotionView view(spinHistory(), f111a());
    OffscreenRenderer renderer;
    renderer.render(view.sceneAt(0), view.cameraAt(0), 800, 600);  // GL initialisation, shaders
    double t = 0;
    const double cpu0 = processCpuSeconds();
    for (auto _ : state) {
        const Camera camera = view.cameraAt(t);
        if (rebuild_every_frame) renderer.setScene(Scene{});  // forgets every actor, as before issue 12's fix
        benchmark::DoNotOptimize(renderer.render(view.sceneAt(t, camera), camera, 800, 600));
        t = std::fmod(t + 1.0 / 30.0, 12.0);
    }
    state.SetItemsProcessed(state.iterations());
    reportCpuPerFrame(state, cpu0);
}
void BM_AnimatedAircraft800x600(benchmark::State& state) { animate(state, false); }
// The same frames with every actor rebuilt per frame: what the in-place update saves.
void BM_AnimatedAircraftRebuilt800x600(benchmark::State& state) { animate(state, true); }
// Wall-clock time: llvmpipe rasterises on worker threads.
BENCHMARK(BM_AnimatedAircraft800x600)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(BM_AnimatedAircraftRebuilt800x600)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

// Where a frame's time goes: the scene data alone (no VTK), and the same scene re-rendered
// from a moving camera with no scene change (rasterisation and read-back only).
void BM_MotionSceneDataOnly(benchmark::State& state) {
    const AircraftMotionView view(spinHistory(), f111a());
    double t = 0;
    for (auto _ : state) {
        const Camera camera = view.cameraAt(t);
        benchmark::DoNotOptimize(view.sceneAt(t, camera));
        t = std::fmod(t + 1.0 / 30.0, 12.0);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MotionSceneDataOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MotionRasterOnly800x600(benchmark::State& state) {
    const AircraftMotionView view(spinHistory(), f111a());
    OffscreenRenderer renderer;
    Scene scene = view.sceneAt(2.0);
    scene.fast_antialiasing = state.range(0) == 0;  // 0: FXAA, else that many samples
    renderer.setMultiSamples(static_cast<int>(state.range(0)));
    renderer.setScene(scene);
    renderer.render(view.cameraAt(2.0), 800, 600);
    double t = 2.0;
    const double cpu0 = processCpuSeconds();
    for (auto _ : state) {
        benchmark::DoNotOptimize(renderer.render(view.cameraAt(t), 800, 600));
        t = std::fmod(t + 1.0 / 300.0, 12.0);
    }
    state.SetItemsProcessed(state.iterations());
    reportCpuPerFrame(state, cpu0);
}
BENCHMARK(BM_MotionRasterOnly800x600)->Arg(4)->Arg(2)->Arg(0)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

// One movie frame's rendering and read-back at 1280x720 (FXAA, as the movie): the part of
// BM_Movie10s30fps1280x720 that llvmpipe's pixel work dominates.
void BM_MotionFrame1280x720(benchmark::State& state) {
    const AircraftMotionView view(spinHistory(), f111a());
    OffscreenRenderer renderer;
    renderer.render(view.sceneAt(2.0, view.cameraAt(2.0), 1280, 720), view.cameraAt(2.0), 1280, 720);
    double t = 2.0;
    const double cpu0 = processCpuSeconds();
    for (auto _ : state) {
        const Camera camera = view.cameraAt(t);
        benchmark::DoNotOptimize(renderer.render(view.sceneAt(t, camera, 1280, 720), camera, 1280, 720));
        t = std::fmod(t + 1.0 / 30.0, 12.0);
    }
    state.SetItemsProcessed(state.iterations());
    reportCpuPerFrame(state, cpu0);
}
BENCHMARK(BM_MotionFrame1280x720)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

// The edge blend alone on a rendered 1280x720 frame (EdgeAntialiasing.h): what the
// anti-aliasing of a movie frame costs on the CPU.
void BM_EdgeAntialiasing1280x720(benchmark::State& state) {
    const AircraftMotionView view(spinHistory(), f111a());
    OffscreenRenderer renderer;
    Scene scene = view.sceneAt(2.0, view.cameraAt(2.0), 1280, 720);
    scene.fast_antialiasing = false;
    renderer.setMultiSamples(0);
    const Image frame = renderer.render(scene, view.cameraAt(2.0), 1280, 720);
    Image image = frame;
    for (auto _ : state) {
        state.PauseTiming();
        image.rgba = frame.rgba;
        state.ResumeTiming();
        antialiasEdges(image);
        benchmark::DoNotOptimize(image.rgba.data());
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EdgeAntialiasing1280x720)->Unit(benchmark::kMillisecond);

void BM_Movie10s30fps1280x720(benchmark::State& state) {
    const AircraftMotionView view(spinHistory(), f111a());
    OffscreenRenderer renderer;
    const auto path = std::filesystem::temp_directory_path() / "spinscape_bench_movie.mp4";
    MovieOptions o;  // 1280x720, 30 fps, speed 1
    o.start_s = 1.0;
    o.end_s = 1.0 + 299.0 / 30.0;  // 300 frames = 10 s of movie
    const double cpu0 = processCpuSeconds();
    for (auto _ : state) {
        const MovieResult r = renderMovie(view, o, path, renderer);
        state.counters["frames"] = r.frames;
    }
    state.counters["cpu_s"] = processCpuSeconds() - cpu0;
    state.counters["file_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
    std::filesystem::remove(path);
}
BENCHMARK(BM_Movie10s30fps1280x720)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
