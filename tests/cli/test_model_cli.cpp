// spinscape models / describe / eval / trim, run as a user would.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ProcessRunner.h"

namespace {

namespace fs = std::filesystem;
using spinscape::testing::countLines;
using spinscape::testing::runProcess;

std::vector<std::string> spinscape(std::vector<std::string> args) {
    args.insert(args.begin(), SPINSCAPE_EXE);
    return args;
}

TEST(ModelCli, ModelsListsTheBuiltIns) {
    const auto r = runProcess(spinscape({"models"}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* name : {"alflex", "f111a", "fold", "hopf"}) EXPECT_NE(r.out.find(name), std::string::npos) << name;
    const auto j = runProcess(spinscape({"models", "--json"}));
    ASSERT_EQ(j.exit_code, 0);
    EXPECT_TRUE(nlohmann::json::parse(j.out).is_array());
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

TEST(ModelCli, TrimF111aLevelAndAlflexEquilibrium) {
    const fs::path out = fs::temp_directory_path() / "spinscape_trim_cli.json";
    fs::remove(out);
    const auto r = runProcess(spinscape({"trim", "--model", "f111a", "--condition", "level", "--set", "h=20000",
                                         "--set", "V=500", "--output", out.string()}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(out);
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("result").at("status"), "converged");
    EXPECT_LT(j.at("result").at("residual_norm").get<double>(), 1e-10);
    EXPECT_NEAR(j.at("result").at("state").at("V[ft/s]").get<double>(), 500.0, 1e-8);
    const auto a = runProcess(spinscape({"trim", "--model", "alflex", "--condition", "equilibrium", "--set",
                                         "delta_e=7", "--set", "delta_a=0"}));
    ASSERT_EQ(a.exit_code, 0) << a.err;
    EXPECT_EQ(nlohmann::json::parse(a.out).at("result").at("status"), "converged");
    fs::remove(out);
}

TEST(ModelCli, BadInputIsOneLineAndNonZero) {
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"trim", "--model", "alflex", "--condition", "hover"},
             {"eval", "--model", "alflex", "--set", "delta_x=3"},
             {"describe", "--model", "no-such-model"},
             {"trim", "--model", "alflex", "--condition", "level"}}) {
        const auto r = runProcess(spinscape(args));
        EXPECT_EQ(r.exit_code, 2) << args[0] << " " << r.err;
        EXPECT_EQ(countLines(r.err), 1) << r.err;
    }
    const auto h = runProcess(spinscape({"trim", "--help"}));
    EXPECT_EQ(h.exit_code, 0);
    EXPECT_NE(h.out.find("--condition"), std::string::npos);
}

}  // namespace
