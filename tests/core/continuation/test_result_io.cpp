// CSV/JSON forms of continuation results: headers in display units, one row per point,
// special points as rows; JSON round trip of options and special points; bad JSON named.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "NormalFormSystems.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/core/continuation/ResultIO.h"
#include "ScratchFolder.h"

namespace spinscape::core::continuation {
namespace {

using testing::vec;

std::shared_ptr<testing::LambdaSystem> degreeFold() {
    auto sys = testing::foldSystem();
    sys->mutableStates()[0] = Variable{"alpha", "rad", "deg", kDegPerRad};
    sys->mutableParameters()[0] = Variable{"delta_e", "rad", "deg", kDegPerRad};
    return sys;
}

TEST(ResultIO, CsvHasDisplayUnitsAndOneRowPerPoint) {
    auto sys = degreeFold();
    ContinuationProblem problem = makeProblem(sys, "delta_e", vec({0.25}), vec({0.5}), -0.2, 0.5);
    const Branch b = continueBranch(problem, ContinuationOptions{}, Direction::Backward);
    const std::string csv = branchesCsv(*sys, {b});
    std::istringstream in(csv);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header,
              "branch,index,arclength,delta_e[deg],alpha[deg],stability,n_unstable_real,"
              "n_unstable_complex,special");
    std::size_t rows = 0, lp_rows = 0, ep_rows = 0;
    std::string line, last;
    while (std::getline(in, line)) {
        last = line;
        std::istringstream fields(line);
        std::string cell;
        std::getline(fields, cell, ',');
        std::getline(fields, cell, ',');
        EXPECT_EQ(std::stoul(cell), rows) << "indices unique and in order";
        if (line.size() >= 3 && line.substr(line.size() - 3) == ",LP") {
            ++lp_rows;
            // The fold at delta_e = 0, alpha = 0 (display values), on the axis: C, not S.
            for (int i = 0; i < 2; ++i) std::getline(fields, cell, ',');
            EXPECT_NEAR(std::stod(cell), 0.0, 1e-6);
            EXPECT_NE(line.find(",C,0,0,LP"), std::string::npos) << line;
        }
        if (line.size() >= 3 && line.substr(line.size() - 3) == ",EP") ++ep_rows;
        ++rows;
    }
    EXPECT_EQ(rows, b.points.size());
    EXPECT_EQ(lp_rows, 1u);
    EXPECT_EQ(ep_rows, 1u);  // the end on the bound is the last point, written once
    ASSERT_GE(last.size(), 3u);
    EXPECT_EQ(last.substr(last.size() - 3), ",EP");
    // A point row in display units: the start alpha = 0.5 rad.
    EXPECT_NE(csv.find(",28.6478897565412,"), std::string::npos);
}

TEST(ResultIO, JsonCarriesOptionsAndSpecialPointsAndRoundTrips) {
    auto sys = degreeFold();
    ContinuationProblem problem = makeProblem(sys, "delta_e", vec({0.25}), vec({0.5}), -0.2, 0.5);
    ContinuationOptions options;
    options.method = ContinuationMethod::Kubicek;
    options.ds_max = 0.05;
    const Branch b = continueBranch(problem, options, Direction::Backward);
    const nlohmann::json j = resultsJson(*sys, {b}, {});
    ASSERT_EQ(j["branches"].size(), 1u);
    const auto& jb = j["branches"][0];
    EXPECT_EQ(jb["free_parameter"], "delta_e");
    EXPECT_EQ(jb["options"]["method"], "kubicek");
    EXPECT_EQ(jb["stop_forward"], "bound-reached");
    EXPECT_EQ(jb["points"].size(), b.points.size());
    const ContinuationOptions back = optionsFromJson(jb["options"], "run.json: /branches/0/options");
    EXPECT_EQ(back.method, ContinuationMethod::Kubicek);
    EXPECT_DOUBLE_EQ(back.ds_max, 0.05);
    // Special point round trip, e.g. to start a curve from a saved LP.
    const auto& jsp = j["special_points"][0];
    EXPECT_EQ(jsp["type"], "LP");
    EXPECT_TRUE(jsp["parameters_display"].contains("delta_e[deg]"));
    const SpecialPoint sp = specialPointFromJson(jsp, "special.json: /special_points/0");
    EXPECT_EQ(sp.type, SpecialPointType::LP);
    EXPECT_NEAR(sp.parameters[0], b.special_points[0].parameters[0], 0.0);
    EXPECT_TRUE(sp.converged);
    // Written atomically to a file and parsed back.
    const auto path = spinscape::testing::scratchFile("result_io_test.json");
    writeResultsJson(path, *sys, {b}, {});
    std::ifstream file(path);
    const nlohmann::json parsed = nlohmann::json::parse(file);
    EXPECT_EQ(parsed["system"], "fold");
    std::filesystem::remove(path);
}

TEST(ResultIO, BadJsonIsAnInputErrorNamingThePath) {
    nlohmann::json bad = {{"type", "XX"}, {"state", {0.0}}, {"parameters", {0.0}}};
    try {
        specialPointFromJson(bad, "special.json: /special_points/3");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/special_points/3"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("XX"), std::string::npos) << e.what();
    }
    nlohmann::json opts = {{"ds_min", "small"}};
    EXPECT_THROW(optionsFromJson(opts, "run.json"), InputError);
    nlohmann::json nan_state = {{"type", "LP"}, {"state", {nullptr}}, {"parameters", {0.0}}};
    EXPECT_THROW(specialPointFromJson(nan_state, "s.json"), InputError);
}

}  // namespace
}  // namespace spinscape::core::continuation
