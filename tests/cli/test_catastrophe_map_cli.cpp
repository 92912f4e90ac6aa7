// The catastrophe-map figures (issue 12 item 6) headless through a session: the cusp
// x' = -(x^3 + a x + b) mapped over (b, a) with --counts, drawn as "catastrophe-map" (2-D)
// and "catastrophe-map-3d". The regions each figure labels (<stem>.regions.json) are checked
// against the counts CSV that `map --counts` wrote and against the analytic counts: three
// equilibria (two stable) inside the cusp 4 a^3 + 27 b^2 < 0, one (stable) outside.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "spinscape/core/io/CsvTable.h"
#include "spinscape/render/ImageMetrics.h"
#include "spinscape/render/Png.h"
#include "ScratchFolder.h"

namespace fs = std::filesystem;
using nlohmann::json;
using spinscape::testing::runProcess;

namespace {

const fs::path& sessionOutput() {
    static const fs::path dir = [] {
        const fs::path d = spinscape::testing::scratchFolder("catmap");
        const json session = {
            {"format", "spinscape-session"}, {"version", 1}, {"title", "cusp catastrophe map"},
            {"runs", {{{"id", "map"}, {"type", "map"}, {"model", "cusp"}, {"free", "b=-1:1"}, {"over", "a=-2:1.1"},
                       {"steps", 9}, {"lift", "x"}, {"start", "default"}, {"grid", "25x21"},
                       {"outputs", {{"output", "surface.json"}, {"counts", "counts.csv"}}}}}},
            {"figures", {{{"id", "map2d"}, {"type", "catastrophe-map"}, {"run", "map"}, {"file", "map2d.png"}},
                         {{"id", "map3d"}, {"type", "catastrophe-map-3d"}, {"run", "map"}, {"file", "map3d.png"},
                          {"size", "640x480"}},
                         {{"id", "sheet"}, {"type", "surface"}, {"run", "map"}, {"file", "sheet.png"},
                          {"opacity", 0.7}, {"slices", {-1.0, 0.5}}, {"size", "640x480"}}}}};
        std::ofstream(d / "session.json") << session.dump(1);
        spinscape::testing::ProcessOptions o;
        o.timeout_s = 300;
        const auto r = runProcess({SPINSCAPE_EXE, "run", (d / "session.json").string(), "--output-dir", (d / "out").string()}, o);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        return d / "out";
    }();
    return dir;
}

json readJson(const fs::path& p) {
    std::ifstream in(p);
    return json::parse(in);
}

}  // namespace

TEST(CatastropheMapCli, RegionsAgreeWithTheCountsAndTheCusp) {
    const fs::path& out = sessionOutput();
    const auto table = spinscape::core::readCsv(out / "counts.csv");
    const auto b = table.numbers(table.require("b[1]")), a = table.numbers(table.require("a[1]"));
    const auto count = table.numbers(table.require("count")), stable = table.numbers(table.require("stable_count"));
    std::map<std::pair<double, double>, std::pair<int, int>> at;  // (b, a) -> (count, stable)
    std::map<int, int> nodes_with;                                   // count -> nodes
    for (std::size_t r = 0; r < b.size(); ++r) {
        at[{b[r], a[r]}] = {static_cast<int>(count[r]), static_cast<int>(stable[r])};
        ++nodes_with[static_cast<int>(count[r])];
    }
    for (const char* stem : {"map2d", "map3d"}) {
        SCOPED_TRACE(stem);
        const json regions = readJson(out / (std::string(stem) + ".regions.json")).at("regions");
        ASSERT_GE(regions.size(), 2u);
        std::map<int, int> region_nodes;
        int labelled = 0, total = 0;
        for (const auto& r : regions) {
            const double rb = r.at("parameter1").get<double>(), ra = r.at("parameter2").get<double>();
            const int c = r.at("count").get<int>(), s = r.at("stable").get<int>();
            region_nodes[c] += r.at("nodes").get<int>();
            total += r.at("nodes").get<int>();
            // The region's label sits on a node whose counts are the region's.
            const auto node = at.find({rb, ra});
            ASSERT_NE(node, at.end()) << rb << ", " << ra;
            EXPECT_EQ(node->second.first, c);
            EXPECT_EQ(node->second.second, s);
            if (!r.at("labelled").get<bool>()) continue;
            ++labelled;
            const bool inside = 4 * ra * ra * ra + 27 * rb * rb < 0;
            EXPECT_EQ(c, inside ? 3 : 1) << "at b = " << rb << ", a = " << ra;
            EXPECT_EQ(s, inside ? 2 : 1) << "at b = " << rb << ", a = " << ra;
        }
        EXPECT_EQ(total, static_cast<int>(b.size()));  // every node is in one region
        EXPECT_EQ(region_nodes, nodes_with);
        EXPECT_GE(labelled, 2);  // inside and outside the cusp
    }
}

TEST(CatastropheMapCli, FiguresAreRealImages) {
    const fs::path& out = sessionOutput();
    for (const char* file : {"map2d.png", "map3d.png", "sheet.png"}) {
        ASSERT_TRUE(fs::exists(out / file)) << file;
        EXPECT_GE(spinscape::render::countDistinctColors(spinscape::render::readPng(out / file), 8), 6) << file;
    }
}

TEST(CatastropheMapCli, AMapWithoutCountsIsAClearError) {
    const fs::path d = spinscape::testing::scratchFolder("catmap_bad");
    const json session = {
        {"format", "spinscape-session"}, {"version", 1}, {"title", "no counts"},
        {"runs", {{{"id", "map"}, {"type", "map"}, {"model", "cusp"}, {"free", "b=-1:1"}, {"over", "a=-2:1"},
                   {"steps", 3}, {"lift", "x"}, {"start", "default"}, {"outputs", {{"output", "surface.json"}}}}}},
        {"figures", {{{"id", "flat"}, {"type", "catastrophe-map"}, {"run", "map"}}}}};
    std::ofstream(d / "session.json") << session.dump(1);
    const auto r = runProcess({SPINSCAPE_EXE, "run", (d / "session.json").string(), "--output-dir", (d / "out").string()});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("--counts"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("flat"), std::string::npos) << r.err;
    fs::remove_all(d);
}
