// Grid commands on MPI and from checkpoints (issue 16), through the real binary: a basin and
// a count map under `mpirun -n 3` equal the single-process run cell for cell, and a basin
// killed after some chunks resumes to the same result computing only what is missing.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"

namespace fs = std::filesystem;
using spinscape::testing::countLines;
using spinscape::testing::runProcess;

namespace {

fs::path scratch(const std::string& name) {
    static const fs::path d = spinscape::testing::scratchFolder("mpi");
    return d / name;
}

std::string slurp(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> cmd(std::vector<std::string> args) {
    args.insert(args.begin(), SPINSCAPE_EXE);
    return args;
}

#ifdef SPINSCAPE_TEST_MPI
std::vector<std::string> mpirun(int ranks, std::vector<std::string> args) {
    std::vector<std::string> argv = {"mpirun", "--allow-run-as-root", "--oversubscribe", "-n", std::to_string(ranks),
                                     "--mca", "btl", "self,vader", SPINSCAPE_EXE};
    argv.insert(argv.end(), args.begin(), args.end());
    return argv;
}
#endif

// An ALFLEX basin over (p, delta_a) whose 480 cells take well under a second on one core
// and settle in several places (both steady rolls, other equilibria).
std::vector<std::string> basinArgs(const fs::path& csv, const fs::path& json) {
    return {"basin", "--model", "alflex", "--set", "delta_e=7", "--x", "p=-300:300:24", "--y", "r=-100:100:20",
            "--duration", "20", "--find-equilibria", "16", "--chunk-cells", "12", "--threads", "1",
            "--output", csv.string(), "--json", json.string()};
}

#ifdef SPINSCAPE_TEST_MPI
std::set<std::string> labelsIn(const fs::path& csv) {
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    std::set<std::string> labels;
    while (std::getline(in, line)) {
        std::stringstream s(line);
        std::string field;
        for (int k = 0; k < 5; ++k) std::getline(s, field, ',');
        labels.insert(field);
    }
    return labels;
}

nlohmann::json readJson(const fs::path& f) {
    std::ifstream in(f);
    return nlohmann::json::parse(in);
}
#endif

int chunkFiles(const fs::path& dir) {
    int n = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
        if (e.path().extension() == ".bin") ++n;
    return n;
}

}  // namespace

#ifdef SPINSCAPE_TEST_MPI
TEST(MpiGrid, BasinOnThreeRanksEqualsTheSingleProcessRun) {
    const auto serial_csv = scratch("basin-1.csv"), serial_json = scratch("basin-1.json");
    const auto mpi_csv = scratch("basin-3.csv"), mpi_json = scratch("basin-3.json");
    const auto one = runProcess(cmd(basinArgs(serial_csv, serial_json)));
    ASSERT_EQ(one.exit_code, 0) << one.err;
    const auto three = runProcess(mpirun(3, basinArgs(mpi_csv, mpi_json)));
    ASSERT_EQ(three.exit_code, 0) << three.out << three.err;
    EXPECT_GE(labelsIn(serial_csv).size(), 2u) << "a basin with one label compares nothing";
    EXPECT_EQ(slurp(serial_csv), slurp(mpi_csv));  // labels, t_end, period, distance
    EXPECT_EQ(readJson(serial_json).at("cells"), readJson(mpi_json).at("cells"));
    // Work went to more than one rank: "basin: 40 chunks on 3 ranks (a, b, c)".
    std::smatch m;
    ASSERT_TRUE(std::regex_search(three.err, m, std::regex(R"(40 chunks on 3 ranks \((\d+), (\d+), (\d+)\))")))
        << three.err;
    int busy = 0, sum = 0;
    for (int k = 1; k <= 3; ++k) {
        busy += std::stoi(m[k]) > 0;
        sum += std::stoi(m[k]);
    }
    EXPECT_EQ(sum, 40);
    EXPECT_GE(busy, 2);
    EXPECT_EQ(countLines(three.out), countLines(one.out)) << "only rank 0 prints the summary";
}

TEST(MpiGrid, CountMapOnThreeRanksEqualsTheSingleProcessRun) {
    auto args = [](const std::string& tag) {
        return std::vector<std::string>{"map", "--model", "cusp", "--free", "b=-1:1", "--over", "a=-2:1.1", "--steps",
                                        "3", "--lift", "x", "--start", "default", "--output",
                                        scratch("surface-" + tag + ".json").string(), "--counts",
                                        scratch("counts-" + tag + ".csv").string(), "--grid", "21x21",
                                        "--chunk-rows", "2"};
    };
    const auto one = runProcess(cmd(args("1")));
    ASSERT_EQ(one.exit_code, 0) << one.err;
    const auto three = runProcess(mpirun(3, args("3")));
    ASSERT_EQ(three.exit_code, 0) << three.out << three.err;
    const std::string counts = slurp(scratch("counts-1.csv"));
    EXPECT_EQ(counts, slurp(scratch("counts-3.csv")));
    // The cusp x^3 + a x + b has 3 roots where 4a^3 + 27b^2 < 0: both runs hold both counts.
    EXPECT_NE(counts.find(",3,"), std::string::npos);
    EXPECT_NE(counts.find(",1,"), std::string::npos);
    EXPECT_EQ(readJson(scratch("surface-1.json")).at("catastrophe_map"),
              readJson(scratch("surface-3.json")).at("catastrophe_map"));
}
#endif

TEST(MpiGrid, KilledBasinResumesToTheSameResult) {
    const auto ref_csv = scratch("ref.csv"), ref_json = scratch("ref.json");
    const auto out_csv = scratch("resumed.csv"), out_json = scratch("resumed.json");
    const fs::path dir = scratch("checkpoint");
    fs::remove_all(dir);
    auto args = basinArgs(out_csv, out_json);
    args.insert(args.end(), {"--checkpoint", dir.string()});
    // Start the run, kill it as soon as a few chunks are recorded.
    const auto argv = cmd(args);
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        std::vector<char*> v;
        for (const auto& a : argv) v.push_back(const_cast<char*>(a.c_str()));
        v.push_back(nullptr);
        freopen("/dev/null", "w", stderr);
        freopen("/dev/null", "w", stdout);
        execv(v[0], v.data());
        _exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (chunkFiles(dir) < 3 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    const int recorded = chunkFiles(dir);
    ASSERT_GE(recorded, 3);
    ASSERT_LT(recorded, 40) << "the run finished before it was killed";
    args.push_back("--resume");
#ifdef SPINSCAPE_TEST_MPI
    const auto resumed = runProcess(mpirun(3, args));  // a checkpoint moves between launchers
#else
    const auto resumed = runProcess(cmd(args));
#endif
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(resumed.err, m, std::regex(R"(resumed (\d+) of 40 chunks)"))) << resumed.err;
    EXPECT_GE(std::stoi(m[1]), recorded);  // a chunk may have landed between count and kill
    EXPECT_LT(std::stoi(m[1]), 40);
    EXPECT_EQ(chunkFiles(dir), 40);
    const auto ref = runProcess(cmd(basinArgs(ref_csv, ref_json)));
    ASSERT_EQ(ref.exit_code, 0) << ref.err;
    EXPECT_EQ(slurp(ref_csv), slurp(out_csv));
    // A second resume finds everything done; another job refuses the folder.
    const auto again = runProcess(cmd(args));
    EXPECT_EQ(again.exit_code, 0) << again.err;
    EXPECT_NE(again.err.find("resumed 40 of 40 chunks"), std::string::npos) << again.err;
    auto other = args;
    other[std::find(other.begin(), other.end(), "--duration") - other.begin() + 1] = "21";
    const auto refused = runProcess(cmd(other));
    EXPECT_EQ(refused.exit_code, 2);
    EXPECT_EQ(countLines(refused.err), 1) << refused.err;
    EXPECT_NE(refused.err.find("manifest.json"), std::string::npos) << refused.err;
}

TEST(MpiGrid, BadCheckpointOptionsGiveOneLine) {
    auto args = basinArgs(scratch("bad.csv"), scratch("bad.json"));
    args.push_back("--resume");
    const auto r = runProcess(cmd(args));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(countLines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
}

TEST(MpiGrid, ThreeAxisBasinIsOneTableWithAColumnPerAxis) {
    auto args = [](const std::string& tag) {
        return std::vector<std::string>{"basin", "--model", "alflex", "--set", "delta_e=7", "--x", "p=-300:300:6",
                                        "--y", "r=-100:100:5", "--axis", "delta_a=-4:4:3", "--duration", "10",
                                        "--equilibrium", "roll:p=100", "--chunk-cells", "10", "--threads", "1",
                                        "--output", scratch("nd-" + tag + ".csv").string()};
    };
    const auto one = runProcess(cmd(args("1")));
    ASSERT_EQ(one.exit_code, 0) << one.err;
    std::ifstream in(scratch("nd-1.csv"));
    std::string header, line;
    std::getline(in, header);
    EXPECT_EQ(header.rfind("i,j,p[deg/s],r[deg/s],delta_a[deg],label,", 0), 0u) << header;
    std::set<std::string> delta_a;
    int rows = 0;
    while (std::getline(in, line)) {
        std::stringstream s(line);
        std::string field;
        for (int k = 0; k < 5; ++k) std::getline(s, field, ',');
        delta_a.insert(field);
        ++rows;
    }
    EXPECT_EQ(rows, 6 * 5 * 3);
    EXPECT_EQ(delta_a, (std::set<std::string>{"-4", "0", "4"}));
#ifdef SPINSCAPE_TEST_MPI
    const auto three = runProcess(mpirun(3, args("3")));
    ASSERT_EQ(three.exit_code, 0) << three.err;
    EXPECT_EQ(slurp(scratch("nd-1.csv")), slurp(scratch("nd-3.csv")));
#endif
}

namespace {
// The equilibrium-surface sweep of `map` (no --counts): ALFLEX branches in delta_a over
// delta_e rows, each row continuations with located special points from the carried seed and
// multi-start discovery (3 sheets; ~50 ms of CPU per row), chunks of one row.
std::vector<std::string> surfaceArgs(const std::string& tag) {
    return {"map", "--model", "alflex", "--free", "delta_a=-20:20", "--over", "delta_e=-7:13", "--steps", "12",
            "--lift", "p", "--output", scratch("sweep-" + tag + ".json").string(), "--csv",
            scratch("sweep-" + tag + ".csv").string(), "--discover", "--chunk-rows", "1"};
}
/// The surface file without its run record (argv, times differ between runs).
nlohmann::json surfaceOf(const fs::path& f) {
    std::ifstream in(f);
    nlohmann::json j = nlohmann::json::parse(in);
    j.erase("run");
    return j;
}
}  // namespace

#ifdef SPINSCAPE_TEST_MPI
TEST(MpiGrid, SurfaceSweepOnThreeRanksEqualsTheSingleProcessRun) {
    const auto one = runProcess(cmd(surfaceArgs("1")));
    ASSERT_EQ(one.exit_code, 0) << one.err;
    const auto three = runProcess(mpirun(3, surfaceArgs("3")));
    ASSERT_EQ(three.exit_code, 0) << three.out << three.err;
    const std::string csv = slurp(scratch("sweep-1.csv"));
    EXPECT_GT(countLines(csv), 12 * 20) << "rows with a few points each";
    EXPECT_EQ(csv, slurp(scratch("sweep-3.csv")));  // every vertex, bit for bit in %.17g
    EXPECT_EQ(surfaceOf(scratch("sweep-1.json")), surfaceOf(scratch("sweep-3.json")));
    EXPECT_EQ(one.out, three.out) << "the same summary, printed once";
    std::smatch m;
    ASSERT_TRUE(std::regex_search(three.err, m, std::regex(R"(surface: 12 chunks on 3 ranks \((\d+), (\d+), (\d+)\))")))
        << three.err;
    EXPECT_EQ(std::stoi(m[1]) + std::stoi(m[2]) + std::stoi(m[3]), 12);
    EXPECT_NE(three.err.find("surface: 12 of 12 rows (100.0 %)"), std::string::npos) << three.err;
}
#endif

TEST(MpiGrid, KilledSurfaceSweepResumesToTheSameResult) {
    const fs::path dir = scratch("sweep-checkpoint");
    fs::remove_all(dir);
    auto args = surfaceArgs("resumed");
    args.insert(args.end(), {"--checkpoint", dir.string()});
    const auto argv = cmd(args);
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        std::vector<char*> v;
        for (const auto& a : argv) v.push_back(const_cast<char*>(a.c_str()));
        v.push_back(nullptr);
        freopen("/dev/null", "w", stderr);
        freopen("/dev/null", "w", stdout);
        execv(v[0], v.data());
        _exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (chunkFiles(dir / "surface") < 2 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    const int recorded = chunkFiles(dir / "surface");
    ASSERT_GE(recorded, 2);
    ASSERT_LT(recorded, 12) << "the run finished before it was killed";
    args.push_back("--resume");
#ifdef SPINSCAPE_TEST_MPI
    const auto resumed = runProcess(mpirun(3, args));
#else
    const auto resumed = runProcess(cmd(args));
#endif
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(resumed.err, m, std::regex(R"(surface: resumed (\d+) of 12 chunks)"))) << resumed.err;
    EXPECT_GE(std::stoi(m[1]), recorded);
    EXPECT_LT(std::stoi(m[1]), 12);
    EXPECT_EQ(chunkFiles(dir / "surface"), 12);
    const auto ref = runProcess(cmd(surfaceArgs("ref")));
    ASSERT_EQ(ref.exit_code, 0) << ref.err;
    EXPECT_EQ(slurp(scratch("sweep-ref.csv")), slurp(scratch("sweep-resumed.csv")));
    EXPECT_EQ(surfaceOf(scratch("sweep-ref.json")), surfaceOf(scratch("sweep-resumed.json")));
    // A damaged row chunk is refused with one line naming it.
    const fs::path chunk = dir / "surface" / "chunk-000003.bin";
    ASSERT_TRUE(fs::exists(chunk));
    {
        std::fstream f(chunk, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(40);
        f.put('\x7f');
    }
    const auto damaged = runProcess(cmd(args));
    EXPECT_EQ(damaged.exit_code, 2) << damaged.err;
    EXPECT_EQ(countLines(damaged.err), 1) << damaged.err;
    EXPECT_NE(damaged.err.find("chunk-000003.bin"), std::string::npos) << damaged.err;
}
