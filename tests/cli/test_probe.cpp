// The probing script: a few hundred bad inputs through the real binary, generated
// systematically (every command x its options x a list of bad values for the option's
// kind, plus hostile files and oversized work). Every case must end with exit 2, exactly
// one stderr line "spinscape <command>: ..." naming the option or file, within its time
// bound, and leave nothing (no output, no temporary) in its output folder.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"

namespace {

namespace fs = std::filesystem;
using spinscape::testing::countLines;
using spinscape::testing::ProcessOptions;
using spinscape::testing::runProcess;

enum class Kind { Number, Positive, Count, Whole, Size, Assign, Range, Axis, Choice, Text };

/// Bad values per kind; Number's apply to every numeric kind.
std::vector<std::string> badValues(Kind k) {
    const std::vector<std::string> numbers{"abc", "0x10", " 5", "5.", "nan", "inf", "1e999", "1,5", ""};
    switch (k) {
        case Kind::Number: return numbers;
        case Kind::Positive: {
            auto v = numbers;
            v.insert(v.end(), {"0", "-1", "-1e-300"});
            return v;
        }
        case Kind::Count: return {"0", "-3", "1.5", "1e12", "abc", "0x4", ""};
        case Kind::Whole: return {"-1", "2.5", "abc", "0x1", " 1", ""};
        case Kind::Size: return {"0x0", "abc", "10", "10x", "x10", "-5x5", "1.5x2", "99999x99999", ""};
        case Kind::Assign: return {"abc", "=5", "x=", "x=abc", "x=0x10", "x= 1", ""};
        case Kind::Range: return {"=1:2", "mu=", "mu=1:0", "mu=a:b", "mu=0x1:2", ""};
        case Kind::Axis: return {"p=1:2", "p=-1:1:0", "p=a:b:3", "p=-1:1:1.5", "p=-1:1:1e9", ""};
        case Kind::Choice: return {"nope", " rk4", ""};
        case Kind::Text: return {""};
    }
    return {};
}

struct Option {
    const char* name;
    Kind kind;
};

struct CommandProbe {
    std::vector<std::string> base;  ///< a valid command line; OUT is replaced by the output folder
    std::vector<Option> options;
};

std::vector<CommandProbe> commands() {
    const Option model{"model", Kind::Text}, formulation{"formulation", Kind::Text},
        set{"set", Kind::Assign}, state{"state", Kind::Assign}, output{"output", Kind::Text};
    const std::vector<Option> cont{model, set, {"method", Kind::Choice}, {"ds", Kind::Positive},
                                   {"ds-min", Kind::Positive}, {"ds-max", Kind::Positive},
                                   {"max-steps", Kind::Count}, {"tolerance", Kind::Number},
                                   {"detection", Kind::Choice}, {"scaling", Kind::Choice}};
    auto with = [](std::vector<Option> a, const std::vector<Option>& b) {
        a.insert(a.end(), b.begin(), b.end());
        return a;
    };
    return {
        {{"describe", "--model", "alflex"}, {model, formulation}},
        {{"eval", "--model", "alflex", "--output", "OUT/e.json"}, {model, formulation, set, state, output}},
        {{"trim", "--model", "alflex", "--output", "OUT/t.json"},
         {model, set, state, output, {"condition", Kind::Choice}, {"gamma", Kind::Number},
          {"bank", Kind::Number}, {"load-factor", Kind::Positive}, {"roll-rate", Kind::Number},
          {"multistart", Kind::Count}, {"seed", Kind::Whole}}},
        {{"continue", "--model", "fold", "--free", "mu=-1:1", "--output", "OUT/b.csv"},
         with(cont, {{"free", Kind::Range}, {"starts", Kind::Count}, output, {"special", Kind::Text},
                     {"show", Kind::Text}, {"start", Kind::Text}})},
        {{"map", "--model", "cusp", "--free", "a=-1:1", "--over", "b=-1:1", "--lift", "x", "--output", "OUT/m.json"},
         with(cont, {{"over", Kind::Range}, {"steps", Kind::Count}, {"grid", Kind::Size},
                     {"starts", Kind::Count}, {"at", Kind::Number}})},
        {{"curve", "--from", "OUT/none.json", "--label", "LP", "--free", "b=-1:1", "--output", "OUT/c.csv"},
         {{"point", Kind::Whole}, {"index", Kind::Whole}, {"first", Kind::Range}, {"ds", Kind::Positive}}},
        {{"simulate", "--model", "alflex", "--duration", "0.1", "--output", "OUT/h.csv"},
         {model, set, {"duration", Kind::Positive}, {"dt", Kind::Positive}, {"rtol", Kind::Positive},
          {"atol", Kind::Positive}, {"output-interval", Kind::Number}, {"integrator", Kind::Choice},
          {"init", Kind::Choice}, {"perturb", Kind::Assign}, {"gamma", Kind::Number},
          {"point", Kind::Whole}, output, {"events", Kind::Text}, {"scenario", Kind::Text}}},
        {{"basin", "--model", "alflex", "--x", "p=-1:1:2", "--y", "r=-1:1:2", "--duration", "0.1",
          "--output", "OUT/g.csv"},
         {{"x", Kind::Axis}, {"y", Kind::Axis}, {"duration", Kind::Positive}, {"dt", Kind::Positive},
          {"threads", Kind::Count}, {"distance-tol", Kind::Positive}, {"find-equilibria", Kind::Count},
          {"chunks", Kind::Size}, {"integrator", Kind::Choice}, output, {"json", Kind::Text}}},
        {{"render", "--output", "OUT/r.png"},
         {{"phi", Kind::Number}, {"theta", Kind::Number}, {"psi", Kind::Number}, {"size", Kind::Size},
          {"view", Kind::Choice}, {"tolerance", Kind::Number}, output}},
        {{"run", "--example", "--output-dir", "OUT/run"}, {{"only", Kind::Text}, {"output-dir", Kind::Text}}},
    };
}

struct Case {
    std::vector<std::string> args;
    std::string expected;  ///< text the stderr line must contain (option or file)
    int timeout_s = 10;
};

/// The output folder of one case (empty), and the args with OUT replaced.
std::vector<std::string> place(std::vector<std::string> args, const fs::path& out) {
    for (auto& a : args)
        if (a.rfind("OUT", 0) == 0) a = out.string() + a.substr(3);
    return args;
}

/// base with --option value: replacing the base's own value of the option, else appended.
std::vector<std::string> withOption(std::vector<std::string> base, const std::string& option,
                                    const std::string& value) {
    for (size_t k = 0; k + 1 < base.size(); ++k)
        if (base[k] == "--" + option) {
            base[k + 1] = value;
            return base;
        }
    base.insert(base.end(), {"--" + option, value});
    return base;
}

std::vector<Case> optionCases() {
    std::vector<Case> cases;
    for (const auto& c : commands()) {
        size_t rotate = 0;
        for (const auto& o : c.options) {
            const auto values = badValues(o.kind);
            // At most 4 values per option, rotating through the list, to keep the run short.
            for (size_t k = 0; k < std::min<size_t>(4, values.size()); ++k) {
                const std::string& v = values[(rotate + k) % values.size()];
                cases.push_back({withOption(c.base, o.name, v), std::string("--") + o.name});
            }
            ++rotate;
        }
    }
    return cases;
}

fs::path probeDir() {
    static const fs::path d = spinscape::testing::scratchFolder("probe");
    return d;
}

/// Hostile files, written once: truncated and malformed JSON, a duplicate key, huge
/// numbers, a FIFO, /dev/zero, a folder, an oversized (sparse) file.
std::vector<Case> fileCases() {
    const fs::path d = probeDir() / "files";
    fs::create_directories(d);
    auto write = [&](const std::string& name, const std::string& text) {
        std::ofstream(d / name) << text;
        return (d / name).string();
    };
    std::vector<std::pair<std::string, std::string>> files{
        {write("truncated.json", R"({"format": "spinscape-model", "kind": "equ)"), "truncated.json"},
        {write("malformed.json", "{\"kind\": \"equations\",, }"), "malformed.json"},
        {write("duplicate.json", R"({"kind": "equations", "kind": "alflex"})"), "duplicate key"},
        {write("huge.json", R"({"kind": "equations", "states": [{"name": "x", "default": 1e999}]})"), "huge.json"},
        {write("empty.json", ""), "empty.json"},
        {"/dev/zero", "/dev/zero"},
        {d.string() + "/", "folder"},
    };
    const fs::path fifo = d / "fifo.json";
    if (!fs::exists(fifo)) ::mkfifo(fifo.c_str(), 0600);
    files.emplace_back(fifo.string(), "FIFO");
    const std::string big = write("big.json", "{");
    fs::resize_file(big, (std::uintmax_t{64} << 20) + 1);
    files.emplace_back(big, "limit of 64 MiB");
    std::vector<Case> cases;
    for (const auto& [file, expected] : files) {
        cases.push_back({{"describe", "--model", file}, expected});
        cases.push_back({{"simulate", "--model", "alflex", "--scenario", file, "--output", "OUT/h.csv"}, expected});
        cases.push_back({{"run", file, "--output-dir", "OUT/run"}, expected});
        cases.push_back({{"basin", "--job", file, "--output", "OUT/g.csv"}, expected});
        cases.push_back({{"basin", "--merge", file, "--output", "OUT/g.csv"}, expected});
        cases.push_back({{"simulate", "--model", "alflex", "--init", "state", "--state-file", file,
                          "--output", "OUT/h.csv"}, expected});
    }
    return cases;
}

/// Work that would hang or eat the machine: refused before it starts.
std::vector<Case> limitCases() {
    const fs::path d = probeDir() / "files";
    fs::create_directories(d);
    std::ofstream(d / "long.json") << R"({"model": "alflex", "duration": 1e308})";
    const std::string limit = "exceed the limit";
    return {
        {{"simulate", "--model", "alflex", "--duration", "1e308", "--output", "OUT/h.csv"}, "--duration"},
        {{"simulate", "--model", "alflex", "--dt", "1e-300", "--output", "OUT/h.csv"}, "--dt"},
        {{"simulate", "--model", "alflex", "--duration", "1e9"}, limit},
        {{"simulate", "--model", "alflex", "--output-interval", "1e-300"}, "--output-interval"},
        {{"simulate", "--scenario", (d / "long.json").string(), "--output", "OUT/h.csv"}, "long.json: /duration"},
        {{"basin", "--model", "alflex", "--x", "p=-1:1:2", "--y", "r=-1:1:2", "--duration", "1e308"}, limit},
        {{"basin", "--model", "alflex", "--x", "p=-1:1:100000", "--y", "r=-1:1:100000"}, limit},
        {{"basin", "--model", "alflex", "--x", "p=-1:1:1000", "--y", "r=-1:1:1000", "--duration", "1",
          "--write-job", "OUT/job.json", "--chunks", "1000x1000"}, "--chunks"},
        {{"trim", "--model", "alflex", "--multistart", "1e8"}, "--multistart"},
        {{"render", "--size", "16384x16384", "--output", "OUT/r.png"}, "--size"},
        {{"continue", "--model", "fold", "--free", "mu=-1:1", "--max-steps", "1e9", "--output", "OUT/b.csv"},
         "--max-steps"},
        {{"continue", "--model", "fold", "--free", "mu=-1:1", "--discover", "--starts", "1e7", "--output",
          "OUT/b.csv"}, "--starts"},
        // Misuse found by the probe of issue 9: stray words, empty names, unknown run ids.
        {{"simulate", "--model", "alflex", "stray"}, "stray"},
        {{"basin", "--model", "alflex", "stray", "--x", "p=-1:1:2", "--y", "r=-1:1:2"}, "stray"},
        {{"basin", "--merge", "", "--output", "OUT/g.csv"}, "--merge"},
        {{"basin", "--merge", ",", "--output", "OUT/g.csv"}, "--merge"},
        {{"run", "--example", "--only", "nope", "--output-dir", "OUT/run"}, "--only"},
        {{"simulate", "--model", "alflex", "--gamma", "10"}, "--gamma"},
        // A value longer than an error line is cut (exec takes at most 128 kB per word).
        {{"eval", "--model", "alflex", "--set", std::string(100000, 'x') + "=1"}, "characters"},
    };
}

struct Outcome {
    Case c;
    spinscape::testing::ProcessResult r;
    std::vector<std::string> left;  ///< files left in the output folder
    double seconds = 0.0;
};

TEST(Probe, BadInputsGiveOneLineExitTwoNoFilesBoundedTime) {
    std::vector<Case> cases = optionCases();
    for (auto& c : fileCases()) cases.push_back(std::move(c));
    for (auto& c : limitCases()) cases.push_back(std::move(c));
    EXPECT_GE(cases.size(), 300u);  // "a few hundred"
    std::vector<Outcome> outcomes(cases.size());
    std::atomic<size_t> next{0};
    auto worker = [&] {
        for (size_t k; (k = next.fetch_add(1)) < cases.size();) {
            const fs::path out = probeDir() / ("case" + std::to_string(k));
            fs::create_directories(out);
            std::vector<std::string> argv = place(cases[k].args, out);
            argv.insert(argv.begin(), SPINSCAPE_EXE);
            ProcessOptions po;
            po.timeout_s = cases[k].timeout_s;
            const auto t0 = std::chrono::steady_clock::now();
            Outcome& o = outcomes[k];
            o.c = cases[k];
            o.r = runProcess(argv, po);
            o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            for (const auto& e : fs::recursive_directory_iterator(out))
                if (!e.is_directory()) o.left.push_back(e.path().filename().string());
        }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < 4; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    int failures = 0;
    for (const Outcome& o : outcomes) {
        std::string cmd;
        for (const auto& a : o.c.args) cmd += (a.size() > 80 ? a.substr(0, 80) + "..." : a) + " ";
        const bool ok = o.r.exit_code == 2 && countLines(o.r.err) == 1 &&
                        o.r.err.rfind("spinscape " + o.c.args[0] + ": ", 0) == 0 &&
                        o.r.err.find(o.c.expected) != std::string::npos && o.left.empty() &&
                        o.r.err.size() < 1200;
        if (!ok && ++failures <= 40)
            ADD_FAILURE() << cmd << "\n  exit " << o.r.exit_code << " in " << o.seconds << " s, expected '"
                          << o.c.expected << "' in stderr:\n  " << o.r.err.substr(0, 600)
                          << (o.left.empty() ? "" : "\n  left: " + o.left.front());
    }
    EXPECT_EQ(failures, 0) << "of " << outcomes.size() << " cases";
    fs::remove_all(probeDir());
}

}  // namespace
