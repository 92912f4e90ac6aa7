// The one `spinscape` command is two programs (docs/architecture.md): the numeric commands
// must load no Qt, VTK or GL library (issue 9 item 12), the others are handed to
// spinscape-studio. Checked on what the loader maps (ldd: the whole dependency closure) and
// on what it opens for a real `describe` (LD_DEBUG=files); the same checks find those
// libraries in the studio, so the patterns are known to match.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"

namespace fs = std::filesystem;
using spinscape::testing::ProcessOptions;
using spinscape::testing::runProcess;

namespace {

const std::vector<std::string> kDrawingLibraries = {
    "libQt", "libvtk", "libGL", "libOpenGL", "libOSMesa", "libEGL", "libGLX",
    "libGLdispatch", "libX11", "libxcb", "libLLVM", "libqcustomplot", "libgbm"};

// Library file names in ldd output ("\tlibm.so.6 => /lib/...") or LD_DEBUG=files output
// ("  1234:\tfile=libm.so.6 [0];  needed by ..."), in order of appearance.
std::vector<std::string> libraryNames(const std::string& text) {
    std::vector<std::string> names;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        const auto file = line.find("file=");
        std::string word;
        if (file != std::string::npos) word = line.substr(file + 5);
        else std::istringstream(line) >> word;
        word = word.substr(0, word.find_first_of(" [\t"));
        word = fs::path(word).filename().string();
        if (word.rfind("lib", 0) == 0 && word.find(".so") != std::string::npos) names.push_back(word);
    }
    return names;
}

std::vector<std::string> drawingLibraries(const std::vector<std::string>& names) {
    std::vector<std::string> found;
    for (const auto& n : names)
        for (const auto& prefix : kDrawingLibraries)
            if (n.rfind(prefix, 0) == 0) found.push_back(n);
    return found;
}

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += x + " ";
    return s;
}

long indexOf(const std::vector<std::string>& names, const std::string& prefix) {
    const auto it = std::find_if(names.begin(), names.end(),
                                 [&](const std::string& n) { return n.rfind(prefix, 0) == 0; });
    return it == names.end() ? -1 : static_cast<long>(it - names.begin());
}

}  // namespace

TEST(Startup, NumericProgramDependsOnNoQtVtkOrGl) {
    const auto r = runProcess({"ldd", SPINSCAPE_EXE});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto names = libraryNames(r.out);
    EXPECT_GE(indexOf(names, "libc.so"), 0) << r.out;
    EXPECT_GE(indexOf(names, "libmuparser"), 0) << r.out;  // the parser for equation models
    EXPECT_TRUE(drawingLibraries(names).empty()) << joined(drawingLibraries(names));
}

TEST(Startup, StudioLinksTheDrawingLibrariesWithOsMesaBeforeGlvnd) {
    const auto r = runProcess({"ldd", SPINSCAPE_STUDIO_EXE});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto names = libraryNames(r.out);
    for (const char* lib : {"libQt6Widgets", "libvtkRenderingOpenGL2", "libOSMesa", "libOpenGL"})
        EXPECT_GE(indexOf(names, lib), 0) << lib << " missing in\n" << r.out;
    // docs/headless-rendering.md fact 4: GL 1.1 calls must bind to OSMesa, not to glvnd.
    EXPECT_LT(indexOf(names, "libOSMesa"), indexOf(names, "libOpenGL")) << r.out;
}

TEST(Startup, DescribeLoadsNoQtVtkOrGl) {
    const auto r = runProcess({"env", "LD_DEBUG=files", SPINSCAPE_EXE, "describe", "--model", "alflex"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("alflex"), std::string::npos) << r.out;
    const auto loaded = libraryNames(r.err);
    EXPECT_GE(indexOf(loaded, "libstdc++"), 0) << r.err.substr(0, 2000);
    EXPECT_TRUE(drawingLibraries(loaded).empty()) << joined(drawingLibraries(loaded));
}

TEST(Startup, RenderingCommandsGoToTheStudio) {
    // `gui --help` is answered by the studio: the loader opens Qt there.
    const auto r = runProcess({"env", "LD_DEBUG=files", SPINSCAPE_EXE, "gui", "--help"});
    ASSERT_EQ(r.exit_code, 0) << r.err.substr(0, 2000);
    EXPECT_GE(indexOf(libraryNames(r.err), "libQt6Widgets"), 0);
}

TEST(Startup, HelpListsEveryCommandAndEachHasHelp) {
    const auto r = runProcess({SPINSCAPE_EXE, "--help"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    std::vector<std::string> commands;
    std::istringstream lines(r.out.substr(r.out.find("Commands:")));
    for (std::string line; std::getline(lines, line);) {
        std::istringstream words(line);
        std::string name;
        if (line.rfind("  ", 0) == 0 && words >> name) commands.push_back(name);
    }
    for (const char* expected : {"models", "describe", "eval", "trim", "continue", "curve", "map",
                                 "simulate", "basin", "render", "run", "gui"})
        EXPECT_NE(std::find(commands.begin(), commands.end(), expected), commands.end())
            << expected << " not listed in\n" << r.out;
    for (const auto& c : commands) {
        const auto h = runProcess({SPINSCAPE_EXE, c, "--help"});
        EXPECT_EQ(h.exit_code, 0) << c << ": " << h.err;
        EXPECT_NE(h.out.find("Usage: spinscape"), std::string::npos) << c << ": " << h.out;
    }
}

TEST(Startup, GuiHelpPrintsHelpAndRunsNothing) {
    const auto r = runProcess({SPINSCAPE_EXE, "gui", "--help"});  // no DISPLAY (ProcessRunner)
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.out.rfind("Usage: spinscape [gui]", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("--screenshot"), std::string::npos) << r.out;
    EXPECT_TRUE(r.err.empty()) << r.err;  // not "no display; running the session headless"
    EXPECT_EQ(r.out.find("Results:"), std::string::npos) << r.out;
}

TEST(Startup, UnknownCommandIsOneLineAndExit2) {
    const auto r = runProcess({SPINSCAPE_EXE, "frobnicate", "--x"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(spinscape::testing::countLines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("'frobnicate'"), std::string::npos) << r.err;
}

// A lone bin/spinscape (no studio, no resources beside it) says what is missing, in one line.
TEST(Startup, LoneNumericProgramNamesWhatIsMissing) {
    const fs::path dir = spinscape::testing::scratchFolder("lone");
    fs::create_directories(dir / "bin");
    const fs::path exe = dir / "bin" / "spinscape";
    fs::copy_file(SPINSCAPE_EXE, exe);
    ProcessOptions options;
    options.unset_env = {"DISPLAY", "WAYLAND_DISPLAY", "SPINSCAPE_RESOURCE_DIR"};

    const auto render = runProcess({exe.string(), "render", "--help"}, options);
    EXPECT_EQ(render.exit_code, 3);
    EXPECT_EQ(spinscape::testing::countLines(render.err), 1) << render.err;
    EXPECT_NE(render.err.find("spinscape-studio"), std::string::npos) << render.err;

    const auto help = runProcess({exe.string(), "--help"}, options);
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_NE(help.out.find("describe"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("is missing"), std::string::npos) << help.out;

    const auto describe = runProcess({exe.string(), "describe", "--model", "alflex"}, options);
    EXPECT_EQ(describe.exit_code, 2);
    EXPECT_EQ(spinscape::testing::countLines(describe.err), 1) << describe.err;
    EXPECT_NE(describe.err.find("SPINSCAPE_RESOURCE_DIR"), std::string::npos) << describe.err;

    ProcessOptions with_env = options;
    with_env.unset_env = {"DISPLAY", "WAYLAND_DISPLAY"};
    const auto overridden = runProcess(
        {"env", "SPINSCAPE_RESOURCE_DIR=" + std::string(SPINSCAPE_RESOURCE_DIR), exe.string(),
         "describe", "--model", "alflex"}, with_env);
    EXPECT_EQ(overridden.exit_code, 0) << overridden.err;
    fs::remove_all(dir);
}
