// A limiter whose interval follows another control during the run (issue 14 item 4): the
// envelope's limiter table (spinscape envelope --output) as a control law's
// "limits": {"interval": {"of": "delta_a", "file": ...}} on delta_e, in `spinscape simulate`
// with a control schedule that moves both the ailerons and the pilot's elevator. At every
// output row the limited elevator command lies inside the table's interval at the CURRENT
// aileron, and the limit it rides on moves with the aileron.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"

namespace {

namespace fs = std::filesystem;
using spinscape::testing::ProcessResult;
using spinscape::testing::runProcess;

fs::path tempFile(const std::string& name) {
    const fs::path p = spinscape::testing::scratchFile("envelope_limiter_cli_" + name);
    fs::remove(p);
    return p;
}

std::vector<std::map<std::string, double>> rows(const fs::path& csv) {
    std::ifstream in(csv);
    std::string header, line;
    std::getline(in, header);
    std::vector<std::string> names;
    std::stringstream hs(header);
    for (std::string h; std::getline(hs, h, ',');) names.push_back(h);
    std::vector<std::map<std::string, double>> out;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::map<std::string, double> row;
        std::stringstream ls(line);
        std::string v;
        for (size_t k = 0; k < names.size() && std::getline(ls, v, ','); ++k)
            try { row[names[k]] = std::stod(v); } catch (const std::exception&) {}
        out.push_back(row);
    }
    return out;
}

struct Row {
    double p1, lo, hi;
};

std::vector<Row> readLimiter(const fs::path& csv) {
    std::ifstream in(csv);
    std::string line;
    do std::getline(in, line);
    while (!line.empty() && line[0] == '#');  // comments, then the header
    std::vector<Row> out;
    while (std::getline(in, line)) {
        std::stringstream s(line);
        std::string a, b, c;
        std::getline(s, a, ',');
        std::getline(s, b, ',');
        std::getline(s, c, ',');
        if (!b.empty() && !c.empty()) out.push_back({std::stod(a), std::stod(b), std::stod(c)});
    }
    return out;
}

/// The law's rule (piecewise linear between rows, held outside).
std::pair<double, double> intervalAt(const std::vector<Row>& t, double x) {
    if (x <= t.front().p1) return {t.front().lo, t.front().hi};
    if (x >= t.back().p1) return {t.back().lo, t.back().hi};
    size_t i = 1;
    while (t[i].p1 < x) ++i;
    const double s = (x - t[i - 1].p1) / (t[i].p1 - t[i - 1].p1);
    return {t[i - 1].lo + s * (t[i].lo - t[i - 1].lo), t[i - 1].hi + s * (t[i].hi - t[i - 1].hi)};
}

TEST(EnvelopeLimiterCli, TheElevatorLimitFollowsTheAileronDuringTheRun) {
    // A counts map whose single-stable region narrows as |delta_a| grows (as a real one does).
    const fs::path counts = tempFile("counts.csv"), limiter = tempFile("limiter.csv");
    {
        std::ofstream out(counts);
        out << "delta_a[deg],delta_e[deg],count,stable_count\n";
        for (int i = 0; i < 5; ++i)
            for (int j = 0; j < 7; ++j) {
                const int a = -10 + 5 * i, e = -25 + 5 * j;
                const bool one = e >= -10 + std::abs(a);
                out << a << ',' << e << ',' << (one ? 1 : 3) << ',' << (one ? 1 : 2) << '\n';
            }
    }
    ProcessResult r = runProcess({SPINSCAPE_EXE, "envelope", "--map", counts.string(), "--reference", "0,0",
                                  "--output", limiter.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<Row> table = readLimiter(limiter);
    ASSERT_EQ(table.size(), 5u);
    ASSERT_LT(table[2].lo, table[0].lo);  // wider at delta_a = 0 than at -10

    const fs::path law = tempFile("law.json");
    std::ofstream(law) << R"({"control_law": {"name": "envelope-limiter", "channels": {"delta_e": {"limits":
        {"interval": {"of": "delta_a", "file": ")" << limiter.filename().string() << R"("}}}}}})";
    // The pilot pulls the elevator to its stop while rolling the ailerons right, then left.
    const fs::path scenario = tempFile("scenario.json");
    std::ofstream(scenario) << R"({"duration": 20, "output_interval": 0.05, "integrator": {"method": "rk4", "dt": 0.005},
      "controls": {
        "delta_e": {"base": 0, "inputs": [{"type": "table", "points": [[0, -4.3], [2, -25], [20, -25]]}]},
        "delta_a": {"base": 0, "inputs": [{"type": "table", "points": [[0, 0], [6, 8], [14, -8], [20, -8]]}]}}})";
    const fs::path csv = tempFile("history.csv");
    r = runProcess({SPINSCAPE_EXE, "simulate", "--model", "f111a", "--control-law", law.string(), "--set", "h=20000",
                    "--set", "V=500", "--scenario", scenario.string(), "--output", csv.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    const auto history = rows(csv);
    ASSERT_GT(history.size(), 300u);
    ASSERT_TRUE(history.front().count("delta_e_cmd[deg]")) << "no limited command in the history";
    ASSERT_TRUE(history.front().count("delta_a[deg]")) << "no aileron in the history";
    std::set<long> limits_ridden;  // the lower limit, in 0.1 deg, while the command sits on it
    for (const auto& row : history) {
        const double a = row.at("delta_a[deg]"), e = row.at("delta_e_cmd[deg]");
        const auto [lo, hi] = intervalAt(table, a);
        EXPECT_GE(e, lo - 1e-9) << "t = " << row.at("t[s]") << ", delta_a = " << a;
        EXPECT_LE(e, hi + 1e-9) << "t = " << row.at("t[s]") << ", delta_a = " << a;
        if (std::abs(e - lo) < 1e-9) limits_ridden.insert(std::lround(lo * 10));
    }
    // The pilot asks for -25 deg, beyond every row: the command rides the moving limit.
    EXPECT_GT(limits_ridden.size(), 20u) << "the limit did not follow the aileron";
}

}  // namespace
