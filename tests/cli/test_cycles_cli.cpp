// `spinscape cycles` through the real binary: the Hopf normal form's family from the HB point
// of a saved `continue` result (radius sqrt(mu), period pi at omega = 2), its files, and bad
// input (exit 2, one line naming the option).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"

namespace fs = std::filesystem;
using spinscape::testing::countLines;
using spinscape::testing::runProcess;

namespace {

fs::path cyclesScratch(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("spinscape_cycles_" + std::to_string(getpid()));
    fs::create_directories(dir);
    return dir / name;
}

std::vector<std::string> spinscape(std::vector<std::string> a) {
    a.insert(a.begin(), SPINSCAPE_EXE);
    return a;
}

std::vector<std::vector<std::string>> csvRows(const fs::path& p) {
    std::ifstream in(p);
    std::vector<std::vector<std::string>> rows;
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::stringstream s(line);
        std::string c;
        while (std::getline(s, c, ',')) cells.push_back(c);
        if (!line.empty() && line.back() == ',') cells.emplace_back();
        rows.push_back(cells);
    }
    return rows;
}

std::size_t columnOf(const std::vector<std::string>& header, const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
}

const fs::path& hopfResult() {
    static const fs::path path = [] {
        const fs::path p = cyclesScratch("hopf-special.json");
        const auto r =
            runProcess(spinscape({"continue", "--model", "hopf", "--set", "omega=2", "--set",
                                  "s=-1", "--set", "mu=-0.37", "--free", "mu=-0.5:0.5", "--ds",
                                  "0.1", "--ds-max", "0.2", "--special", p.string()}));
        EXPECT_EQ(r.exit_code, 0) << r.err;
        return p;
    }();
    return path;
}

TEST(CyclesCli, HopfFamilyFromASavedHopfPoint) {
    const fs::path csv = cyclesScratch("cycles.csv"), json = cyclesScratch("cycles.json");
    const auto r = runProcess(spinscape({"cycles", "--from", hopfResult().string() + "#HB",
                                         "--ntst", "40", "--ds", "0.02", "--ds-max", "0.1",
                                         "--output", csv.string(), "--special", json.string()}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    EXPECT_NE(r.out.find("cycles: "), std::string::npos);
    const auto rows = csvRows(csv);
    ASSERT_GT(rows.size(), 10u);
    const auto& h = rows[0];
    const std::size_t mu = columnOf(h, "mu[1]"), period = columnOf(h, "period[s]"),
                      xmax = columnOf(h, "x_max[1]"), stab = columnOf(h, "stability"),
                      special = columnOf(h, "special");
    columnOf(h, "mu0_re");
    columnOf(h, "y_amplitude[1]");
    for (std::size_t i = 2; i < rows.size(); ++i) {
        const double m = std::stod(rows[i][mu]);
        EXPECT_NEAR(std::stod(rows[i][period]), M_PI, 1e-8) << i;
        // Nodes sample the circle every 2 pi / 160: the largest x is within 2e-4 r of r.
        EXPECT_NEAR(std::stod(rows[i][xmax]), std::sqrt(m), 2e-4 * std::sqrt(m)) << i;
        EXPECT_EQ(rows[i][stab], "S");
    }
    EXPECT_EQ(rows[1][special], "HB");
    EXPECT_EQ(rows.back()[special], "EP");
    EXPECT_NEAR(std::stod(rows.back()[mu]), 0.5, 1e-12);
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_EQ(j.at("families").size(), 1u);
    const auto& f = j["families"][0];
    EXPECT_EQ(f.at("stop"), "bound-reached");
    EXPECT_EQ(f.at("free_parameter"), "mu");
    const auto& last = f.at("orbits").back();
    EXPECT_EQ(last.at("orbit").at("x[1]").size(), 161u);
    EXPECT_EQ(last.at("multipliers").size(), 2u);
    EXPECT_EQ(j.at("run").at("command"), "cycles");
}

TEST(CyclesCli, BadInputIsOneLineAndExitTwo) {
    const fs::path csv = cyclesScratch("bad.csv");
    const std::vector<std::vector<std::string>> cases = {
        {"cycles", "--from", cyclesScratch("missing.json").string() + "#HB", "--output",
         csv.string()},
        {"cycles", "--from", hopfResult().string() + "#LP", "--output", csv.string()},
        {"cycles", "--from", hopfResult().string() + "#HB", "--ntst", "0", "--output",
         csv.string()},
        {"cycles", "--from", hopfResult().string() + "#HB", "--free", "nope=0:1", "--output",
         csv.string()},
        {"cycles", "--history", cyclesScratch("none.csv").string(), "--model", "hopf", "--free",
         "mu=0:1", "--output", csv.string()},
        {"cycles", "--from", hopfResult().string()},
    };
    for (const auto& c : cases) {
        const auto r = runProcess(spinscape(c));
        EXPECT_EQ(r.exit_code, 2) << c[2] << ": " << r.err;
        EXPECT_EQ(countLines(r.err), 1) << r.err;
    }
    EXPECT_FALSE(fs::exists(csv));
}

}  // namespace
