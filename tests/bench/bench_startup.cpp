// Whole processes of the real `spinscape` (fork/exec, as a scripted study runs it; issue 9
// item 12). Targets on an idle core: `describe --model alflex` under 15 ms of CPU (user +
// system of the child, counter cpu_ms), the example session's ALFLEX branch command
// (resources/sessions/example.json, run "roll") under 25 ms wall (the benchmark's time).
// The studio's start-up (`gui --help`: Qt, VTK, OSMesa loaded, nothing drawn) is the
// reference the split saves.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "SpinscapeTestPaths.h"

namespace {

struct ProcessCost {
    double wall_s = 0;
    double cpu_s = 0;
    int status = -1;
};

ProcessCost runOnce(const std::vector<std::string>& argv) {
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
        const int null = open("/dev/null", O_WRONLY);
        dup2(null, STDOUT_FILENO);
        dup2(null, STDERR_FILENO);
        unsetenv("DISPLAY");
        unsetenv("WAYLAND_DISPLAY");
        execv(args[0], args.data());
        _exit(127);
    }
    ProcessCost cost;
    rusage usage{};
    int status = 0;
    if (pid < 0 || wait4(pid, &status, 0, &usage) != pid) return cost;
    cost.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
    cost.cpu_s = seconds(usage.ru_utime) + seconds(usage.ru_stime);
    cost.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return cost;
}

void runProcesses(benchmark::State& state, const std::vector<std::string>& argv) {
    double cpu = 0;
    for (auto _ : state) {
        const ProcessCost cost = runOnce(argv);
        if (cost.status != 0) {
            state.SkipWithError(("exit status " + std::to_string(cost.status)).c_str());
            break;
        }
        state.SetIterationTime(cost.wall_s);
        cpu += cost.cpu_s;
    }
    state.counters["cpu_ms"] = benchmark::Counter(1e3 * cpu, benchmark::Counter::kAvgIterations);
}

std::string scratch(const std::string& name) {
    return (std::filesystem::temp_directory_path() / ("spinscape_bench_startup_" + name)).string();
}

void BM_DescribeAlflex(benchmark::State& state) {
    runProcesses(state, {SPINSCAPE_EXE, "describe", "--model", "alflex"});
}
BENCHMARK(BM_DescribeAlflex)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(1.0);

// The example session's run "roll", as `spinscape run` passes it.
void BM_AlflexBranchOfTheExample(benchmark::State& state) {
    runProcesses(state, {SPINSCAPE_EXE, "continue", "--model", "alflex", "--free", "delta_a=-20:20",
                         "--set", "delta_e=7", "--start", "trivial", "--both", "--discover",
                         "--show", "p", "--output", scratch("roll-branches.csv"), "--special",
                         scratch("roll-special.json")});
    std::filesystem::remove(scratch("roll-branches.csv"));
    std::filesystem::remove(scratch("roll-special.json"));
}
BENCHMARK(BM_AlflexBranchOfTheExample)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(1.0);

// The same without --discover (its multistart Newton, 64 starts at each of several delta_a
// values, is most of the command's CPU): what a plain branch costs as a process.
void BM_AlflexBranchWithoutDiscovery(benchmark::State& state) {
    runProcesses(state, {SPINSCAPE_EXE, "continue", "--model", "alflex", "--free", "delta_a=-20:20",
                         "--set", "delta_e=7", "--start", "trivial", "--both", "--show", "p",
                         "--output", scratch("plain-branches.csv")});
    std::filesystem::remove(scratch("plain-branches.csv"));
}
BENCHMARK(BM_AlflexBranchWithoutDiscovery)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(1.0);

void BM_StudioStartup(benchmark::State& state) { runProcesses(state, {SPINSCAPE_EXE, "gui", "--help"}); }
BENCHMARK(BM_StudioStartup)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace
