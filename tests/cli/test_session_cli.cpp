// `spinscape run --example` through the real binary with no display (README command (a)
// headless): every run succeeds, every figure the session names is a real image, and the
// basin grid respects the model's lateral mirror symmetry.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <nlohmann/json.hpp>

#include "ProcessRunner.h"
#include "spinscape/core/io/CsvTable.h"
#include "spinscape/render/ImageMetrics.h"
#include "spinscape/render/Png.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"

namespace fs = std::filesystem;
using spinscape::testing::runProcess;

namespace {

const fs::path& exampleOutput() {
    static const fs::path dir = [] {
        const fs::path d = spinscape::testing::scratchFile("example");  // `run` creates it
        spinscape::testing::ProcessOptions o;
        o.timeout_s = 600;  // a sanitizer build is slow
        const auto r = runProcess({SPINSCAPE_EXE, "run", "--example", "--output-dir", d.string()}, o);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        return d;
    }();
    return dir;
}

nlohmann::json exampleSession() {
    std::ifstream in(fs::path(SPINSCAPE_TEST_DIR) / ".." / "resources" / "sessions" / "example.json");
    return nlohmann::json::parse(in);
}

}  // namespace

TEST(SessionCli, ExampleWritesEveryFigureAsARealImage) {
    const fs::path& out = exampleOutput();
    const nlohmann::json session = exampleSession();  // kept alive through the loop
    for (const auto& figure : session.at("figures")) {
        const std::string file = figure.at("file").get<std::string>();
        fs::path png = out / file;
        if (figure.at("type") == "attitude-frames") {  // frames are numbered: name_0000.png, ...
            const std::string stem = fs::path(file).stem().string();
            png = out / (stem + "_0000.png");
        }
        ASSERT_TRUE(fs::exists(png)) << png;
        const auto image = spinscape::render::readPng(png);
        EXPECT_GE(spinscape::render::countDistinctColors(image, 8), 4) << png << " looks blank";
    }
}

TEST(SessionCli, ExampleBasinIsMirrorSymmetric) {
    // ALFLEX without a rotor is symmetric under (beta, p, r) -> -(beta, p, r), and so is
    // the example's grid (p and r from -max to +max, the other states 0): cell (i, j) and
    // cell (nx-1-i, ny-1-j) must settle on mirror-image attractors.
    const auto table = spinscape::core::readCsv(exampleOutput() / "basins.csv");
    const std::size_t label = table.require("label");
    const auto ii = table.numbers(0), jj = table.numbers(1);
    std::map<std::pair<int, int>, std::string> at;
    std::set<std::string> labels;
    int nx = 0, ny = 0;
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        at[{static_cast<int>(ii[r]), static_cast<int>(jj[r])}] = table.rows[r][label];
        labels.insert(table.rows[r][label]);
        nx = std::max(nx, static_cast<int>(ii[r]) + 1);
        ny = std::max(ny, static_cast<int>(jj[r]) + 1);
    }
    ASSERT_EQ(at.size(), static_cast<std::size_t>(nx * ny));
    // Attractors are named by what they are (issue 12 item 7): the mirror of the steady roll
    // "roll p = +123 deg/s (stable)" is "roll p = -123 deg/s (stable)" (p and r change sign
    // under the lateral mirror); a symmetric attractor (a trim, a fixed outcome) is its own.
    auto mirrorOf = [&](std::string l) {
        for (const std::string prefix : {"roll p = ", "yaw r = "})
            if (l.starts_with(prefix) && l.size() > prefix.size()) {
                char& sign = l[prefix.size()];
                sign = sign == '+' ? '-' : sign == '-' ? '+' : sign;
            }
        return l;
    };
    int rolls = 0, mismatched = 0;
    for (const auto& [cell, l] : at) {
        mismatched += at.at({nx - 1 - cell.first, ny - 1 - cell.second}) != mirrorOf(l);
        rolls += l.starts_with("roll p = ");
    }
    for (const auto& l : labels) EXPECT_EQ(l.find("eq0"), std::string::npos) << l;
    EXPECT_EQ(mismatched, 0);
    EXPECT_GT(rolls, nx * ny / 2);  // the two steady rolls, mirror images, take most of the grid
}
