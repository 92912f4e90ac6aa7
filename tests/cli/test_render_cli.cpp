// `spinscape render`: the real binary, headless. Success writes a valid PNG of the asked
// size; every bad input gives a one-line stderr message, a non-zero exit, and no file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "ProcessRunner.h"
#include "spinscape/render/ImageMetrics.h"
#include "spinscape/render/Png.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"

namespace fs = std::filesystem;
using spinscape::testing::countLines;
using spinscape::testing::runProcess;

namespace {

fs::path scratch(const std::string& name) {
    static const fs::path dir = spinscape::testing::scratchFolder("render_cli");
    return dir / name;
}

// Width and height from the PNG signature and IHDR chunk, read independently of VTK.
std::pair<int, int> pngHeaderSize(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    unsigned char h[24] = {};
    in.read(reinterpret_cast<char*>(h), 24);
    const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (!in || std::memcmp(h, signature, 8) != 0 || std::memcmp(h + 12, "IHDR", 4) != 0) return {-1, -1};
    auto be32 = [&](int o) { return (h[o] << 24) | (h[o + 1] << 16) | (h[o + 2] << 8) | h[o + 3]; };
    return {be32(16), be32(20)};
}

std::vector<std::string> renderArgs(std::vector<std::string> extra) {
    std::vector<std::string> argv{SPINSCAPE_EXE, "render"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return argv;
}

}  // namespace

TEST(RenderCli, WritesTheRequestedPngHeadless) {
    const fs::path out = scratch("rear.png");
    fs::remove(out);
    const auto r = runProcess(renderArgs({"--scene", "aircraft", "--phi", "30", "--theta", "10", "--psi", "0",
                                          "--view", "rear", "--size", "320x200", "--output", out.string()}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    ASSERT_TRUE(fs::exists(out));
    EXPECT_EQ(pngHeaderSize(out), (std::pair{320, 200}));
    const auto image = spinscape::render::readPng(out);
    EXPECT_EQ(image.width, 320);
    EXPECT_GE(spinscape::render::countDistinctColors(image, 100), 100);
    // No temporary left beside the output.
    int files = 0;
    for (const auto& e : fs::directory_iterator(out.parent_path())) files += e.path().filename().string().rfind(".rear.png", 0) == 0;
    EXPECT_EQ(files, 0);
}

TEST(RenderCli, ThreeQuarterIsTheDefaultViewAndDiffersFromRear) {
    const fs::path a = scratch("default.png"), b = scratch("tq.png"), c = scratch("rear0.png");
    ASSERT_EQ(runProcess(renderArgs({"--size", "160x120", "--output", a.string()})).exit_code, 0);
    ASSERT_EQ(runProcess(renderArgs({"--view", "three-quarter", "--size", "160x120", "--output", b.string()})).exit_code, 0);
    ASSERT_EQ(runProcess(renderArgs({"--view", "rear", "--size", "160x120", "--output", c.string()})).exit_code, 0);
    using spinscape::render::readPng;
    EXPECT_LT(spinscape::render::rmsDifference(readPng(a), readPng(b)), 0.5);
    EXPECT_GT(spinscape::render::rmsDifference(readPng(a), readPng(c)), 5.0);
}

TEST(RenderCli, ReferenceComparisonPassesOnItselfAndFailsOnAnotherAttitude) {
    const fs::path ref = scratch("ref.png"), out = scratch("cmp.png");
    ASSERT_EQ(runProcess(renderArgs({"--size", "160x120", "--output", ref.string()})).exit_code, 0);
    auto same = runProcess(renderArgs({"--size", "160x120", "--output", out.string(), "--reference", ref.string()}));
    EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
    auto other = runProcess(renderArgs({"--phi", "45", "--size", "160x120", "--output", out.string(),
                                        "--reference", ref.string()}));
    EXPECT_EQ(other.exit_code, 1) << other.out;
}

TEST(RenderCli, HelpDocumentsEveryOption) {
    const auto r = runProcess(renderArgs({"--help"}));
    EXPECT_EQ(r.exit_code, 0);
    for (const char* opt : {"--scene", "--phi", "--theta", "--psi", "--view", "rear", "three-quarter",
                            "--size", "--output", "--no-axes", "--no-ground", "--reference", "--tolerance"})
        EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
    const auto top = runProcess({SPINSCAPE_EXE, "--help"});
    EXPECT_EQ(top.exit_code, 0);
    EXPECT_NE(top.out.find("render"), std::string::npos);
}

struct BadInput {
    const char* name;
    std::vector<std::string> args;  // --output is put first unless the case sets its own
    const char* expected_in_message;
};

class RenderCliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(RenderCliBadInput, FailsWithOneLineAndNoFile) {
    const BadInput& c = GetParam();
    std::vector<std::string> args = c.args;
    const fs::path out = scratch(std::string("bad_") + c.name + ".png");
    fs::remove(out);
    const bool own_output = std::find(args.begin(), args.end(), "--output") != args.end();
    if (!own_output) args.insert(args.begin(), {"--output", out.string()});  // first: a case may end in a bare option
    const auto r = runProcess(renderArgs(args));
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.exit_code, -1) << "timed out";
    EXPECT_LT(r.exit_code, 128) << "crashed: " << r.err;
    EXPECT_EQ(countLines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.expected_in_message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
    if (auto it = std::find(args.begin(), args.end(), "--output"); own_output && it + 1 != args.end()) {
        if (fs::is_directory(*(it + 1))) return;  // the folder case: nothing to check
        EXPECT_FALSE(fs::exists(*(it + 1))) << *(it + 1);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, RenderCliBadInput,
    ::testing::Values(
        BadInput{"unknown_option", {"--colour", "red"}, "--colour"},
        BadInput{"size_zero", {"--size", "0x0"}, "--size"},
        BadInput{"size_garbage", {"--size", "big"}, "--size"},
        BadInput{"phi_not_number", {"--phi", "abc"}, "--phi"},
        BadInput{"theta_out_of_range", {"--theta", "120"}, "--theta"},
        BadInput{"phi_nan", {"--phi", "nan"}, "--phi"},
        BadInput{"unknown_view", {"--view", "side"}, "--view"},
        BadInput{"unknown_scene", {"--scene", "teapot"}, "--scene"},
        BadInput{"missing_value", {"--phi"}, "--phi"},
        BadInput{"unwritable_output", {"--output", "/nonexistent/x.png"}, "/nonexistent/x.png"},
        BadInput{"output_is_folder", {"--output", "/tmp"}, "/tmp"},
        BadInput{"missing_output", {"--phi", "10", "--output"}, "--output"},
        BadInput{"bad_reference", {"--reference", "/nonexistent/ref.png"}, "ref.png"}),
    [](const auto& info) { return std::string(info.param.name); });
