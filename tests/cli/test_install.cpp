// `cmake --install` under a temporary prefix, the prefix then moved (renamed): the program
// must run from there with SPINSCAPE_RESOURCE_DIR unset and the source and build trees
// hidden (issue 11 item 5). Also the installed desktop
// entry, icon and man page, the absence of the source path in the installed programs, and
// the Debian package CPack builds.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"

namespace fs = std::filesystem;
using spinscape::testing::ProcessOptions;
using spinscape::testing::ProcessResult;
using spinscape::testing::runProcess;

namespace {

std::string readFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

ProcessOptions noResourceEnvironment(int timeout_s = 120) {
    ProcessOptions o;
    o.unset_env = {"DISPLAY", "WAYLAND_DISPLAY", "SPINSCAPE_RESOURCE_DIR"};
    o.timeout_s = timeout_s;
    return o;
}

bool isPng(const fs::path& file) {
    return readFile(file).rfind("\x89PNG\r\n\x1a\n", 0) == 0;
}

class InstalledTree : public ::testing::Test {
protected:
    static fs::path root_;    // holds the moved prefix and outputs
    static fs::path prefix_;  // where the tree lives after the move

    static void SetUpTestSuite() {
        root_ = spinscape::testing::scratchFolder("install");
        const fs::path first = root_ / "first-prefix";
        const auto r = runProcess({SPINSCAPE_CMAKE_COMMAND, "--install", SPINSCAPE_BINARY_DIR,
                                   "--prefix", first.string()});
        ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
        prefix_ = root_ / "moved prefix";  // a space, too: paths are never split
        fs::rename(first, prefix_);
    }
    static void TearDownTestSuite() { fs::remove_all(root_); }

    static fs::path exe() { return prefix_ / "bin" / "spinscape"; }
};

fs::path InstalledTree::root_;
fs::path InstalledTree::prefix_;

}  // namespace

TEST_F(InstalledTree, HasProgramsResourcesDesktopEntryIconAndManPage) {
    EXPECT_TRUE(fs::is_regular_file(exe()));
    EXPECT_TRUE(fs::is_regular_file(prefix_ / "libexec" / "spinscape" / "spinscape-studio"));
    const fs::path resources = prefix_ / "share" / "spinscape" / "resources";
    EXPECT_TRUE(fs::is_regular_file(resources / "models" / "alflex" / "alflex.json"));
    EXPECT_TRUE(fs::is_regular_file(resources / "sessions" / "example.json"));
    EXPECT_TRUE(fs::is_regular_file(resources / "meshes" / "fighter.obj"));

    const std::string desktop = readFile(prefix_ / "share" / "applications" / "spinscape.desktop");
    EXPECT_EQ(desktop.rfind("[Desktop Entry]\n", 0), 0u) << desktop;
    EXPECT_NE(desktop.find("\nExec=spinscape "), std::string::npos) << desktop;
    EXPECT_NE(desktop.find("\nIcon=spinscape\n"), std::string::npos) << desktop;
    const std::string icon =
        readFile(prefix_ / "share" / "icons" / "hicolor" / "scalable" / "apps" / "spinscape.svg");
    EXPECT_NE(icon.find("<svg"), std::string::npos);
    EXPECT_NE(icon.find("</svg>"), std::string::npos);

    // The man page carries every command's help: each one `spinscape --help` lists.
    const std::string man = readFile(prefix_ / "share" / "man" / "man1" / "spinscape.1");
    EXPECT_EQ(man.rfind(".TH SPINSCAPE 1 ", 0), 0u) << man.substr(0, 200);
    const auto help = runProcess({exe().string(), "--help"}, noResourceEnvironment());
    ASSERT_EQ(help.exit_code, 0) << help.err;
    std::istringstream lines(help.out.substr(help.out.find("Commands:")));
    int commands = 0;
    for (std::string line; std::getline(lines, line);) {
        std::istringstream words(line);
        std::string name;
        if (line.rfind("  ", 0) != 0 || !(words >> name)) continue;
        ++commands;
        EXPECT_NE(man.find("\n.SS " + name + "\n"), std::string::npos) << name;
    }
    EXPECT_GE(commands, 12);
    // A line of the continue command's help, roff-escaped (hyphens as \-).
    EXPECT_NE(man.find("Usage: spinscape continue"), std::string::npos);
    EXPECT_NE(man.find("\\-\\-free"), std::string::npos);
}

// "No source tree present" in its strongest form where the machine allows it (root or user
// namespaces): a private mount namespace with empty folders over the source and build trees.
TEST_F(InstalledTree, RunsTheExampleSessionFromTheMovedPrefix) {
    const std::string source = fs::canonical(fs::path(SPINSCAPE_TEST_DIR) / "..").string();
    const std::string build = fs::canonical(SPINSCAPE_BINARY_DIR).string();
    const std::string hide = "mount -t tmpfs none \"$1\"; mount -t tmpfs none \"$2\"; "
                             "test ! -e \"$2/CMakeLists.txt\" || exit 99; shift 2; exec \"$@\"";
    const fs::path out = root_ / "example-out";
    std::vector<std::string> command{exe().string(), "run", "--example", "--output-dir", out.string()};
    const bool can_hide = runProcess({"unshare", "-m", "true"}).exit_code == 0;
    if (can_hide) command.insert(command.begin(), {"unshare", "-m", "sh", "-c", hide, "sh", build, source});
    else std::cerr << "note: no private mount namespace here; the source tree stays visible\n";

    const auto r = runProcess(command, noResourceEnvironment(600));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // The session came from the moved prefix, not from the source tree.
    EXPECT_NE(r.out.find("Session: " + (prefix_ / "share" / "spinscape" / "resources").string()),
              std::string::npos) << r.out.substr(0, 400);
    for (const char* png : {"roll-p.png", "surface.png", "jump-attitude-end.png", "basins.png"})
        EXPECT_TRUE(isPng(out / png)) << png;
    EXPECT_TRUE(isPng(out / "aircraft-rear.png"));  // the mesh, from the installed resources
    const std::string csv = readFile(out / "roll-branches.csv");
    EXPECT_NE(csv.find("delta_a[deg]"), std::string::npos) << csv.substr(0, 200);
    EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 100);
}

TEST_F(InstalledTree, ProgramsCarryNoSourceTreePath) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "sanitizer builds record source file names for their reports";
#endif
    const std::string source = fs::canonical(fs::path(SPINSCAPE_TEST_DIR) / "..").string();
    for (const fs::path& program : {exe(), prefix_ / "libexec" / "spinscape" / "spinscape-studio"}) {
        const std::string bytes = readFile(program);
        ASSERT_GT(bytes.size(), 10000u) << program;
        EXPECT_EQ(bytes.find(source), std::string::npos) << program << " contains " << source;
    }
}

TEST(DebianPackage, BuildsWithDependenciesAndRunsExtracted) {
    const fs::path dir = spinscape::testing::scratchFile("deb");  // CPack creates it
    ProcessOptions slow = noResourceEnvironment(600);
    const auto pack = runProcess({SPINSCAPE_CPACK_COMMAND, "--config",
                                  std::string(SPINSCAPE_BINARY_DIR) + "/CPackConfig.cmake",
                                  "-G", "DEB", "-B", dir.string()}, slow);
    ASSERT_EQ(pack.exit_code, 0) << pack.out << pack.err;
    fs::path deb;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".deb") deb = e.path();
    ASSERT_FALSE(deb.empty()) << pack.out;
    const auto depends = runProcess({"dpkg-deb", "--field", deb.string(), "Depends"});
    ASSERT_EQ(depends.exit_code, 0) << depends.err;
    for (const char* package : {"libc6", "libqt6widgets6", "libosmesa6", "libmuparser"})
        EXPECT_NE(depends.out.find(package), std::string::npos) << depends.out;
    const fs::path root = dir / "root";
    ASSERT_EQ(runProcess({"dpkg-deb", "-x", deb.string(), root.string()}).exit_code, 0);
    EXPECT_TRUE(fs::is_regular_file(root / "usr" / "share" / "man" / "man1" / "spinscape.1"));
    const auto describe =
        runProcess({(root / "usr" / "bin" / "spinscape").string(), "describe", "--model", "alflex"},
                   noResourceEnvironment());
    EXPECT_EQ(describe.exit_code, 0) << describe.err;
    const auto aircraft = runProcess(
        {(root / "usr" / "bin" / "spinscape").string(), "render", "--output",
         (dir / "aircraft.png").string(), "--size", "160x120"}, noResourceEnvironment());
    EXPECT_EQ(aircraft.exit_code, 0) << aircraft.err;
    EXPECT_TRUE(isPng(dir / "aircraft.png"));
    fs::remove_all(dir);
}
