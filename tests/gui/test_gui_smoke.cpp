// Starts the real workstation under Xvfb, grabs the main window, and checks the picture.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "ProcessRunner.h"
#include "spinscape/render/ImageMetrics.h"
#include "spinscape/render/Png.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"

namespace fs = std::filesystem;

namespace {
bool onPath(const std::string& program) {
    const char* path = std::getenv("PATH");
    std::string dirs = path ? path : "/usr/bin:/bin";
    size_t start = 0;
    while (start <= dirs.size()) {
        const size_t end = dirs.find(':', start);
        const fs::path candidate = fs::path(dirs.substr(start, end - start)) / program;
        if (access(candidate.c_str(), X_OK) == 0) return true;
        if (end == std::string::npos) break;
        start = end + 1;
    }
    return false;
}
}  // namespace

TEST(GuiSmoke, MainWindowUnderXvfbIsNotBlank) {
    // Not a skip: the install script provides xvfb, so its absence is a broken setup.
    ASSERT_TRUE(onPath("xvfb-run")) << "xvfb-run not found: install the 'xvfb' and 'xauth' packages";
    const fs::path shot = spinscape::testing::scratchFile("gui_smoke.png");
    spinscape::testing::ProcessOptions options;
    options.unset_env = {"QT_QPA_PLATFORM", "WAYLAND_DISPLAY"};  // let the app use Xvfb's X server
    options.timeout_s = 150;
    const auto r = spinscape::testing::runProcess(
        {"xvfb-run", "-a", "-s", "-screen 0 1600x1000x24", SPINSCAPE_EXE, "gui", "--screenshot",
         shot.string(), "--window-size", "1200x800", "--quit-after", "90000"},
        options);
    ASSERT_EQ(r.exit_code, 0) << "stdout: " << r.out << "\nstderr: " << r.err;
    ASSERT_TRUE(fs::exists(shot)) << r.err;
    const auto image = spinscape::render::readPng(shot);
    // The window was asked for 1200x800; the window manager-less Xvfb keeps that size.
    EXPECT_GE(image.width, 800);
    EXPECT_GE(image.height, 500);
    EXPECT_GE(spinscape::render::countDistinctColors(image, 500), 500) << "screenshot looks blank";
    // The 3-D view fills the middle of the window: its sky/ground/aircraft is not flat.
    spinscape::render::Image middle(image.width / 3, image.height / 3);
    for (int y = 0; y < middle.height; ++y)
        for (int x = 0; x < middle.width; ++x)
            std::copy_n(image.pixel(x + image.width / 3, y + image.height / 4), 4, middle.pixel(x, y));
    EXPECT_GE(spinscape::render::countDistinctColors(middle, 100), 100) << "3-D view region is flat";
    const fs::path keep = fs::path(SPINSCAPE_BINARY_DIR) / "gui-smoke-screenshot.png";
    fs::copy_file(shot, keep, fs::copy_options::overwrite_existing);
    fs::remove(shot);
}
