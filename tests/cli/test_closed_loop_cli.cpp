// spinscape simulate with a control law in body12 from a trim start (issue 14): the trim is
// on wind8, the run on body12 must keep the law (its actuator state and gain), and so agree
// with the wind8 run of the same law.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "spinscape/render/Png.h"
#include "ScratchFolder.h"

namespace {

namespace fs = std::filesystem;
using spinscape::testing::ProcessResult;
using spinscape::testing::runProcess;

fs::path tempFile(const std::string& name) {
    const fs::path p = spinscape::testing::scratchFile("closed_loop_cli_" + name);
    fs::remove(p);
    return p;
}

std::map<std::string, double> lastRow(const fs::path& csv) {
    std::ifstream in(csv);
    std::string header, line, last;
    std::getline(in, header);
    while (std::getline(in, line))
        if (!line.empty()) last = line;
    std::map<std::string, double> out;
    std::stringstream hs(header), ls(last);
    std::string h, v;
    while (std::getline(hs, h, ',') && std::getline(ls, v, ','))
        try { out[h] = std::stod(v); } catch (const std::exception&) {}
    return out;
}

TEST(ClosedLoopCli, Body12TrimStartKeepsTheControlLaw) {
    const fs::path law = tempFile("yaw_damper.json");
    std::ofstream(law) << R"({"control_law": {"name": "yaw-damper", "gains": {"Kr": 0.5},
      "channels": {"delta_r": {"feedback": [{"of": "r", "gain": "Kr"}],
                               "limits": {"min": -30, "max": 30, "rate": 60, "time_constant": 0.05}}}}})";
    std::map<std::string, std::map<std::string, double>> end;
    for (const std::string f : {"wind8", "body12"}) {
        const fs::path csv = tempFile(f + ".csv");
        const ProcessResult r = runProcess({SPINSCAPE_EXE, "simulate", "--model", "f111a", "--control-law",
                                            law.string(), "--formulation", f, "--set", "h=20000", "--set",
                                            "V=500", "--perturb", "r=5", "--duration", "5", "--integrator",
                                            "dp54", "--rtol", "1e-10", "--atol", "1e-12", "--output-interval",
                                            "0.5", "--output", csv.string()});
        ASSERT_EQ(r.exit_code, 0) << f << ": " << r.err;
        end[f] = lastRow(csv);
        ASSERT_TRUE(end[f].count("delta_r_act[deg]")) << f << ": the law's actuator state is in the history";
    }
    // The damper moved the rudder (r was kicked by 5 deg/s); body12 and wind8 agree up to the
    // altitude change body12 integrates (h is a state there, a parameter in wind8).
    EXPECT_GT(std::abs(end["wind8"]["delta_r_act[deg]"]), 0.05);
    for (const char* k : {"p[deg/s]", "r[deg/s]", "delta_r_act[deg]", "beta[deg]"})
        EXPECT_NEAR(end["body12"][k], end["wind8"][k], 2e-3) << k;
}

// spinscape envelope --figure X.png: the envelope figure rasterised (the SVG's layout at
// twice its size): a decodable PNG whose cells carry the envelope's green and the orange of
// the several-equilibria cells.
TEST(ClosedLoopCli, EnvelopeFigureAsPng) {
    const fs::path counts = tempFile("counts.csv"), png = tempFile("envelope.png");
    {
        std::ofstream out(counts);
        out << "delta_a[deg],delta_e[deg],count,stable_count\n";
        for (int i = 0; i < 5; ++i)
            for (int j = 0; j < 7; ++j) {
                const int e = -25 + 5 * j;
                out << -10 + 5 * i << ',' << e << ',' << (e > -15 ? 1 : 3) << ',' << (e > -15 ? 1 : 2) << '\n';
            }
    }
    const ProcessResult r = runProcess({SPINSCAPE_EXE, "envelope", "--map", counts.string(), "--reference", "0,-5",
                                        "--figure", png.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const spinscape::render::Image image = spinscape::render::readPng(png);
    EXPECT_EQ(image.width, 1560);  // twice the SVG's 780 x 540
    EXPECT_EQ(image.height, 1080);
    int green = 0, orange = 0;
    for (size_t k = 0; k + 3 < image.rgba.size(); k += 4) {
        const int R = image.rgba[k], G = image.rgba[k + 1], B = image.rgba[k + 2];
        if (std::abs(R - 0x4c) < 8 && std::abs(G - 0xaf) < 8 && std::abs(B - 0x50) < 8) ++green;
        if (std::abs(R - 0xff) < 8 && std::abs(G - 0xb7) < 8 && std::abs(B - 0x4d) < 8) ++orange;
    }
    // 4 of 7 rows allowed, 3 with several equilibria: both colours cover a large share.
    EXPECT_GT(green, 100000);
    EXPECT_GT(orange, 100000);
}

}  // namespace
