// spinscape models / describe / eval / trim, run as a user would: exit status, the one-line
// stderr message of a failure, and no output file left behind by a failed command.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"

namespace {

namespace fs = std::filesystem;
using spinscape::testing::countLines;
using spinscape::testing::ProcessResult;
using spinscape::testing::runProcess;

std::vector<std::string> spinscape(std::vector<std::string> args) {
    args.insert(args.begin(), SPINSCAPE_EXE);
    return args;
}

std::string resource(const std::string& relative) {
    return (fs::path(SPINSCAPE_TEST_DIR) / ".." / "resources" / relative).lexically_normal().string();
}

/// A fresh path in the temp folder (removed first), unique per test.
fs::path tempFile(const std::string& name) {
    const fs::path p = spinscape::testing::scratchFile("model_cli_" + name);
    fs::remove(p);
    return p;
}

/// Bad input: exit 2, exactly one line on stderr starting "spinscape <command>: " and
/// containing `expected`, nothing on stdout.
void expectInputError(const std::vector<std::string>& args, const std::string& expected) {
    const ProcessResult r = runProcess(spinscape(args));
    std::string cmd;
    for (const auto& a : args) cmd += a + " ";
    EXPECT_EQ(r.exit_code, 2) << cmd << "\n" << r.err;
    EXPECT_EQ(countLines(r.err), 1) << cmd << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("spinscape " + args[0] + ": ", 0), 0u) << cmd << "\n" << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << cmd << "\nexpected '" << expected << "' in: " << r.err;
    EXPECT_TRUE(r.out.empty()) << cmd << "\n" << r.out;
}

TEST(ModelCli, ModelsListsTheBuiltInsWithFullNames) {
    const auto r = runProcess(spinscape({"models"}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // Every name from the JSON list appears whole, followed by a column gap.
    const auto j = runProcess(spinscape({"models", "--json"}));
    ASSERT_EQ(j.exit_code, 0) << j.err;
    const auto list = nlohmann::json::parse(j.out);
    ASSERT_TRUE(list.is_array());
    std::vector<std::string> names;
    for (const auto& m : list) names.push_back(m.at("name").get<std::string>());
    for (const char* name : {"alflex", "f111a", "fold", "hopf", "cusp", "bogdanov_takens"})
        EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
    std::istringstream lines(r.out);
    std::string line;
    std::getline(lines, line);
    EXPECT_EQ(line.rfind("name", 0), 0u) << "header: " << line;
    for (const auto& name : names) {
        ASSERT_TRUE(std::getline(lines, line)) << name;
        EXPECT_EQ(line.rfind(name + "  ", 0), 0u) << "row of " << name << ": '" << line << "'";
    }
}

TEST(ModelCli, DescribeGivesDisplayUnits) {
    const auto r = runProcess(spinscape({"describe", "--model", "f111a", "--json"}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    bool found_V = false;
    for (const auto& s : j.at("states"))
        if (s.at("name") == "V") {
            found_V = true;
            EXPECT_EQ(s.at("unit"), "ft/s");  // imperial model file
        }
    EXPECT_TRUE(found_V);
    EXPECT_EQ(j.at("symmetries").at(0).at("name"), "lateral mirror");
    const auto text = runProcess(spinscape({"describe", "--model", "f111a"}));
    ASSERT_EQ(text.exit_code, 0) << text.err;
    EXPECT_NE(text.out.find("[ft/s]"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("[deg]"), std::string::npos) << text.out;
}

TEST(ModelCli, DescribeAlflexFormulationsAndAModelFilePath) {
    const auto five = runProcess(spinscape({"describe", "--model", "alflex", "--json"}));
    const auto seven = runProcess(spinscape({"describe", "--model", "alflex", "--formulation", "alflex7", "--json"}));
    ASSERT_EQ(five.exit_code, 0) << five.err;
    ASSERT_EQ(seven.exit_code, 0) << seven.err;
    EXPECT_EQ(nlohmann::json::parse(five.out).at("states").size(), 5u);
    EXPECT_EQ(nlohmann::json::parse(seven.out).at("states").size(), 7u);
    const auto cusp = runProcess(spinscape({"describe", "--model", resource("models/normal_forms/cusp.json"), "--json"}));
    ASSERT_EQ(cusp.exit_code, 0) << cusp.err;
    const auto j = nlohmann::json::parse(cusp.out);
    EXPECT_FALSE(j.at("states").empty());
    EXPECT_FALSE(j.at("parameters").empty());
    expectInputError({"describe", "--model", "alflex", "--formulation", "wind8"}, "wind8");
}

TEST(ModelCli, EvalAtTheAlflexTrivialTrimIsZero) {
    const auto r = runProcess(spinscape({"eval", "--model", "alflex", "--moments"}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    for (const auto& [name, value] : j.at("f").items()) EXPECT_NEAR(value.get<double>(), 0.0, 1e-9) << name;
    EXPECT_TRUE(j.at("moment_balance").is_array());
    const auto moved = runProcess(spinscape({"eval", "--model", "alflex", "--set", "delta_e=7", "--state", "p=30"}));
    ASSERT_EQ(moved.exit_code, 0) << moved.err;
    EXPECT_GT(std::abs(nlohmann::json::parse(moved.out).at("f").at("alpha_dot[deg/s]").get<double>()), 1e-3);
}

TEST(ModelCli, EvalTakesDisplayUnitsAndNamesRateUnits) {
    const auto r = runProcess(spinscape({"eval", "--model", "alflex", "--state", "alpha=10", "--set", "delta_e=5"}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_NEAR(j.at("state").at("alpha[deg]").get<double>(), 10.0, 1e-12);
    EXPECT_NEAR(j.at("parameters").at("delta_e[deg]").get<double>(), 5.0, 1e-12);
    // A rate's rate is per second squared, not "deg/s/s".
    EXPECT_TRUE(j.at("f").contains("p_dot[deg/s^2]")) << j.at("f").dump();
    for (const auto& [name, value] : j.at("f").items()) EXPECT_TRUE(std::isfinite(value.get<double>())) << name;
    // Away from the trim (alpha 10 deg, delta_e 5 deg) the pitch balance is not zero.
    EXPECT_GT(std::abs(j.at("f").at("q_dot[deg/s^2]").get<double>()), 1e-3);
    const auto f = runProcess(spinscape({"eval", "--model", "f111a"}));
    ASSERT_EQ(f.exit_code, 0) << f.err;
    EXPECT_TRUE(nlohmann::json::parse(f.out).at("f").contains("V_dot[ft/s^2]")) << f.out;
}

TEST(ModelCli, TrimF111aLevelAndAlflexEquilibrium) {
    const fs::path out = tempFile("trim.json");
    const auto r = runProcess(spinscape({"trim", "--model", "f111a", "--condition", "level", "--set", "h=20000",
                                         "--set", "V=500", "--output", out.string()}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;  // --output replaces stdout
    std::ifstream in(out);
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("result").at("status"), "converged");
    EXPECT_LT(j.at("result").at("residual_norm").get<double>(), 1e-10);
    EXPECT_NEAR(j.at("result").at("state").at("V[ft/s]").get<double>(), 500.0, 1e-8);
    EXPECT_NEAR(j.at("result").at("parameters").at("h[ft]").get<double>(), 20000.0, 1e-8);
    // Level: flight-path angle theta - alpha is zero (wings level, beta = 0).
    const auto& st = j.at("result").at("state");
    EXPECT_NEAR(st.at("theta[deg]").get<double>() - st.at("alpha[deg]").get<double>(), 0.0, 1e-8);
    const auto a = runProcess(spinscape({"trim", "--model", "alflex", "--condition", "equilibrium", "--set",
                                         "delta_e=7", "--set", "delta_a=0"}));
    ASSERT_EQ(a.exit_code, 0) << a.err;
    const auto aj = nlohmann::json::parse(a.out);
    EXPECT_EQ(aj.at("result").at("status"), "converged");
    for (const auto& [name, value] : aj.at("result").at("f").items())
        EXPECT_NEAR(value.get<double>(), 0.0, 1e-6) << name;
    fs::remove(out);
}

TEST(ModelCli, TrimThatCannotConvergeSaysWhyAndExitsOne) {
    // 150 ft/s is far below the F-111A's level-flight speeds at the default altitude.
    const auto r = runProcess(spinscape({"trim", "--model", "f111a", "--condition", "level", "--set", "V=150"}));
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(countLines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("spinscape trim: ", 0), 0u) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_NE(j.at("result").at("status"), "converged");
    EXPECT_FALSE(j.at("result").at("reason").get<std::string>().empty());
}

TEST(ModelCli, BadInputIsOneLineAndExitsTwo) {
    expectInputError({"trim", "--model", "alflex", "--condition", "hover"}, "hover");
    expectInputError({"eval", "--model", "alflex", "--set", "delta_x=3"}, "delta_x");
    expectInputError({"eval", "--model", "alflex", "--set", "delta_e=abc"}, "abc");
    expectInputError({"eval", "--model", "alflex", "--state", "delta_e=5"}, "delta_e");  // a parameter
    expectInputError({"trim", "--model", "f111a", "--set", "V=nan"}, "nan");
    expectInputError({"eval", "--model", "f111a", "--set", "V=-5"}, "V must be in [0, inf] ft/s");
    expectInputError({"eval", "--model", "alflex", "--set", "delta_e=14"}, "delta_e must be in [-7, 13] deg");
    expectInputError({"describe", "--model", "no-such-model"}, "no-such-model");
    expectInputError({"eval", "--model", "/tmp/spinscape-no-such-model.json"}, "does not exist");
    expectInputError({"trim", "--model", "alflex", "--condition", "level"}, "level");
    expectInputError({"trim", "--model", "alflex", "--multistart", "0"}, "--multistart");
    expectInputError({"describe", "--model", "alflex", "--set", "delta_e=1"}, "--set");
    expectInputError({"models", "--bogus"}, "--bogus");
    // A forgotten "--set" must not drop the value silently.
    expectInputError({"trim", "--model", "f111a", "--condition", "level", "--set", "h=20000", "V=500"},
                     "unexpected argument 'V=500'");
    expectInputError({"describe", "f111a"}, "unexpected argument 'f111a'");
}

TEST(ModelCli, FailedCommandsLeaveNoOutputFile) {
    expectInputError({"eval", "--model", "alflex", "--output", "/nonexistent/x.json"}, "/nonexistent/x.json");
    expectInputError({"trim", "--model", "f111a", "--condition", "level", "--set", "V=500", "--output",
                      "/nonexistent/x.json"},
                     "/nonexistent/x.json");
    EXPECT_FALSE(fs::exists("/nonexistent/x.json"));
    // Bad input with a writable --output: nothing is written, and no temporary remains.
    const fs::path out = tempFile("bad.json");
    expectInputError({"eval", "--model", "alflex", "--set", "delta_e=abc", "--output", out.string()}, "abc");
    expectInputError({"trim", "--model", "alflex", "--set", "nope=1", "--output", out.string()}, "nope");
    EXPECT_FALSE(fs::exists(out));
    for (const auto& e : fs::directory_iterator(out.parent_path()))
        EXPECT_EQ(e.path().filename().string().find(".model_cli_bad.json.tmp"), std::string::npos)
            << e.path();
}

TEST(ModelCli, MalformedModelFileNamesFileLineAndColumn) {
    const fs::path bad = tempFile("broken.json");
    {
        std::ofstream f(bad);
        f << "{\n  \"kind\": \"equations\",\n  \"states\": [1, 2,,]\n}\n";
    }
    // The second comma of line 3 ("  \"states\": [1, 2,,]") is column 19.
    for (const char* command : {"describe", "eval", "trim"})
        expectInputError({command, "--model", bad.string()}, bad.string() + ":3:19: malformed JSON");
    fs::remove(bad);
}

TEST(ModelCli, HelpDocumentsEveryOptionWithAnExample) {
    const std::map<std::string, std::vector<std::string>> options{
        {"models", {"--json"}},
        {"describe", {"--model", "--formulation", "--json"}},
        {"eval", {"--model", "--formulation", "--set", "--state", "--moments", "--jacobian", "--output"}},
        {"trim", {"--model", "--formulation", "--set", "--state", "--condition", "--gamma", "--bank",
                  "--load-factor", "--roll-rate", "--free", "--multistart", "--seed", "--output"}}};
    for (const auto& [command, names] : options) {
        const auto h = runProcess(spinscape({command, "--help"}));
        EXPECT_EQ(h.exit_code, 0) << command;
        EXPECT_NE(h.out.find("Examples:\n  spinscape " + command), std::string::npos) << command << h.out;
        for (const auto& name : names)
            EXPECT_NE(h.out.find("\n  " + name + " "), std::string::npos) << command << " " << name;
    }
    const auto trim = runProcess(spinscape({"trim", "--help"})).out;
    for (const char* unit : {"--gamma DEG", "--bank DEG", "--roll-rate DEG/S", "ft/s", "deg/s"})
        EXPECT_NE(trim.find(unit), std::string::npos) << unit;
}

}  // namespace
