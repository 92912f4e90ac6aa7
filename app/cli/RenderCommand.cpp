// spinscape render: a scene to a PNG file, headless (no DISPLAY needed): the same off-screen
// path the workstation's 3-D view uses, so this command is also the one-line image test.

#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>

#include "cli/Arguments.h"
#include "cli/Command.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/WorkLimit.h"
#include "spinscape/core/io/AtomicFile.h"
#include "spinscape/render/AircraftScene.h"
#include "spinscape/render/ImageMetrics.h"
#include "spinscape/render/OffscreenRenderer.h"
#include "spinscape/render/Png.h"

namespace spinscape::app {

namespace {

using core::InputError;
constexpr double kDegToRad = std::numbers::pi / 180.0;

const char* kHelp =
    "Usage: spinscape render --output FILE.png [options]\n"
    "\n"
    "Renders a scene off-screen (no display needed) and writes it as a PNG. The file is\n"
    "written atomically: on any error no file (and no partial file) is left at FILE.\n"
    "\n"
    "Options:\n"
    "  --scene NAME        scene to draw; 'aircraft' (default): the fighter at an attitude,\n"
    "                      its body axes (x red, y green, z blue) and a ground grid\n"
    "  --phi DEG           bank angle, > 0 right wing down (default 0; -360..360)\n"
    "  --theta DEG         pitch angle, > 0 nose up (default 0; -90..90)\n"
    "  --psi DEG           heading, 0 = north (default 0; -360..360)\n"
    "                      (aerospace 3-2-1 Euler angles: psi, then theta, then phi)\n"
    "  --view NAME         camera: 'three-quarter' (default; behind-left, above) or 'rear'\n"
    "                      (along the body x axis from behind, horizon level)\n"
    "  --size WxH          image size in pixels (default 800x600; 1..16384 each, at most\n"
    "                      4096 x 4096 pixels in all without --allow-large)\n"
    "  --allow-large       allow images above 4096 x 4096 pixels\n"
    "  --output FILE       PNG file to write (required; its folder must exist)\n"
    "  --no-axes           leave out the body axes\n"
    "  --no-ground         leave out the ground grid\n"
    "  --reference FILE    compare with this PNG (same size): exit 1 if the RMS RGB\n"
    "                      difference exceeds --tolerance\n"
    "  --tolerance LEVELS  RMS difference allowed, in 8-bit levels (default 3)\n"
    "\n"
    "Example:\n"
    "  spinscape render --scene aircraft --phi 30 --theta 10 --psi 0 --view rear \\\n"
    "                   --size 800x600 --output out.png\n";

double angleOption(const Arguments& a, const std::string& name, double limit_deg) {
    const double deg = a.number(name, 0.0);
    if (std::abs(deg) > limit_deg)
        throw InputError("--" + name + ": " + *a.value(name) + " is outside -" +
                         std::to_string(static_cast<int>(limit_deg)) + ".." +
                         std::to_string(static_cast<int>(limit_deg)) + " degrees");
    return deg * kDegToRad;
}

// Read and checked before rendering, so a bad reference leaves no output file behind.
render::Image loadReference(const Arguments& a, int width, int height) {
    const std::string path = *a.value("reference");
    render::Image reference = render::readPng(path);
    if (reference.width != width || reference.height != height)
        throw InputError(path + ": reference is " + std::to_string(reference.width) + "x" +
                         std::to_string(reference.height) + ", image is " +
                         std::to_string(width) + "x" + std::to_string(height));
    return reference;
}

int compareWithReference(const render::Image& image, const render::Image& reference,
                         const Arguments& a) {
    const std::string path = *a.value("reference");
    const double tolerance = a.number("tolerance", 3.0);
    const double rms = render::rmsDifference(image, reference);
    std::cout << "RMS difference to " << path << ": " << rms << " levels (tolerance " << tolerance
              << ")\n";
    return rms <= tolerance ? 0 : 1;
}

int runRender(const std::vector<std::string>& args) {
    const Arguments a(args,
                      {{"scene"}, {"phi"}, {"theta"}, {"psi"}, {"view"}, {"size"}, {"output"},
                       {"no-axes", false}, {"no-ground", false}, {"reference"}, {"tolerance"},
                       kAllowLargeSpec},
                      "render");
    if (!a.positionals().empty())
        throw InputError("unexpected argument '" + a.positionals()[0] + "' (see --help)");
    const std::string scene_name = a.value("scene").value_or("aircraft");
    if (scene_name != "aircraft")
        throw InputError("--scene: '" + scene_name + "' is not a scene (aircraft)");
    render::AircraftSceneOptions options;
    options.attitude = {angleOption(a, "phi", 360), angleOption(a, "theta", 90),
                        angleOption(a, "psi", 360)};
    options.show_body_axes = !a.has("no-axes");
    options.show_ground = !a.has("no-ground");
    const render::ViewPreset view = render::parseViewPreset(a.value("view").value_or("three-quarter"));
    const auto [width, height] = parseSize(a.value("size").value_or("800x600"), "--size");
    core::checkWork(static_cast<double>(width) * height, core::kImagePixels,
                    "--size " + a.value("size").value_or("800x600"), a.has("allow-large"));
    const std::string output = a.required("output");
    core::checkWritable(output);  // before rendering, so a bad path fails fast and leaves nothing
    if (a.has("tolerance") && !a.has("reference")) throw InputError("--tolerance needs --reference");
    if (a.number("tolerance", 0.0) < 0) throw InputError("--tolerance: must be >= 0");
    const render::Image reference = a.has("reference") ? loadReference(a, width, height) : render::Image{};

    const auto start = std::chrono::steady_clock::now();
    const render::Scene scene = render::makeAircraftScene(options);
    render::OffscreenRenderer renderer;
    const render::Image image =
        renderer.render(scene, render::cameraForView(view, options.attitude), width, height);
    render::writePng(image, output);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::cout << "wrote " << output << " (" << width << "x" << height << ", " << render::toString(view)
              << " view, " << static_cast<int>(std::lround(ms)) << " ms)\n";
    return a.has("reference") ? compareWithReference(image, reference, a) : 0;
}

const RegisterCommand kRegister{{"render", "draw a scene (the aircraft at an attitude) to a PNG, headless",
                                 kHelp, runRender}};

}  // namespace

}  // namespace spinscape::app
