// The one selector grammar (ResultSelector.h) on results of every kind: a continuation of the
// cusp with its analytic folds, a trim, a history, a branch table, inline JSON; the errors
// name the file, the selector and what the file has.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../continuation/NormalFormSystems.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/core/continuation/ResultIO.h"
#include "spinscape/core/io/ResultSelector.h"
#include "ScratchFolder.h"

namespace spinscape::core {
namespace {

namespace fs = std::filesystem;
namespace cont = continuation;

fs::path scratch(const std::string& name, const std::string& text) {
    static const fs::path dir = spinscape::testing::scratchFolder("selector");
    std::ofstream(dir / name) << text;
    return dir / name;
}

// The cusp x' = -(x^3 + a x + b) at a = -1 in b over [-1, 1]: folds at
// b = +-2/(3 sqrt 3), x = -+1/sqrt 3 (x^3 - x + b = 0 with 3x^2 - 1 = 0).
struct CuspResult {
    std::shared_ptr<testing::LambdaSystem> system = testing::cuspSystem();
    cont::Branch branch;
    fs::path file;
    CuspResult() {
        cont::ContinuationProblem p;
        p.system = system;
        p.free_parameter = 1;
        Vector params(2);
        params << -1.0, -1.0;
        p.parameters = params;
        Vector x(1);
        x << 1.3247179572447460;  // x^3 - x - 1 = 0: the equilibrium at b = -1
        p.start_state = x;
        p.parameter_min = -1.0;
        p.parameter_max = 1.0;
        cont::ContinuationOptions o;
        o.ds = 0.05;
        o.ds_max = 0.1;
        branch = cont::continueBranch(p, o, cont::Direction::Forward);
        file = scratch("cusp.json", cont::resultsJson(*system, {branch}, {}).dump(2));
    }
    SelectedPoint select(const std::string& selector) const {
        return selectResultPoint(file.string() + "#" + selector, *system, Vector::Zero(1),
                                 Vector::Zero(2));
    }
};

TEST(ResultSelector, LabelsWithOrderPickTheAnalyticFolds) {
    const CuspResult c;
    const double b_fold = 2.0 / (3.0 * std::sqrt(3.0));
    const SelectedPoint lp1 = c.select("LP1"), lp2 = c.select("LP2"), lp = c.select("LP");
    EXPECT_EQ(lp1.label, "LP");
    EXPECT_NEAR(std::abs(lp1.parameters[1]), b_fold, 1e-8);
    EXPECT_NEAR(std::abs(lp2.parameters[1]), b_fold, 1e-8);
    EXPECT_NEAR(lp1.parameters[1], -lp2.parameters[1], 1e-8);
    EXPECT_NEAR(std::abs(lp1.state[0]), 1.0 / std::sqrt(3.0), 1e-6);
    EXPECT_EQ(lp.where, lp1.where);
    EXPECT_DOUBLE_EQ(lp1.parameters[0], -1.0);  // the branch's fixed parameter comes along
    // Exact: the vectors of the file, bit for bit.
    std::size_t k = 0;
    while (c.branch.special_points[k].type != cont::SpecialPointType::LP) ++k;
    EXPECT_EQ(lp1.state[0], c.branch.special_points[k].state[0]);
    EXPECT_EQ(lp1.parameters[1], c.branch.special_points[k].parameters[1]);
    EXPECT_THROW(c.select("LP3"), InputError);
}

TEST(ResultSelector, IndicesCountSpecialPointsAndPointsFromEitherEnd) {
    const CuspResult c;
    const auto& sps = c.branch.special_points;
    EXPECT_EQ(c.select("0").where, "/special_points/0");
    EXPECT_EQ(c.select("-1").where, "/special_points/" + std::to_string(sps.size() - 1));
    EXPECT_EQ(c.select("").where, "/special_points/0");
    const std::size_t n = c.branch.points.size();
    const SelectedPoint last = c.select("point=-1");
    EXPECT_EQ(last.where, "/branches/0/points/" + std::to_string(n - 1));
    EXPECT_EQ(last.state[0], c.branch.points[n - 1].state[0]);
    EXPECT_EQ(last.parameters[1], c.branch.points[n - 1].parameter);
    EXPECT_EQ(c.select("end").where, last.where);
    EXPECT_EQ(c.select("start").where, "/branches/0/points/0");
    EXPECT_EQ(c.select("branch=0,point=3").where, "/branches/0/points/3");
}

TEST(ResultSelector, NameValuePicksTheNearestPoint) {
    const CuspResult c;
    const SelectedPoint s = c.select("b=0.1");
    double best = 1e300;
    for (const auto& p : c.branch.points) best = std::min(best, std::abs(p.parameter - 0.1));
    for (const auto& sp : c.branch.special_points)
        best = std::min(best, std::abs(sp.parameters[1] - 0.1));
    EXPECT_DOUBLE_EQ(std::abs(s.parameters[1] - 0.1), best);
    // By a state, and restricted to a type: the LP with x > 0.
    const SelectedPoint lp = c.select("LP,x=0.5");
    EXPECT_EQ(lp.label, "LP");
    EXPECT_GT(lp.state[0], 0.0);
}

TEST(ResultSelector, ErrorsNameTheFileTheSelectorAndWhatItHas) {
    const CuspResult c;
    const auto message = [&](const std::string& selector) {
        try {
            c.select(selector);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string out_of_range = message("99");
    EXPECT_NE(out_of_range.find("cusp.json#99"), std::string::npos) << out_of_range;
    EXPECT_NE(out_of_range.find("out of range"), std::string::npos) << out_of_range;
    EXPECT_EQ(out_of_range.find("18446744073709551615"), std::string::npos) << out_of_range;
    EXPECT_NE(message("-99").find("out of range"), std::string::npos);
    EXPECT_NE(message("HB1").find("labels: "), std::string::npos) << message("HB1");
    EXPECT_NE(message("b=abc").find("NAME=VALUE"), std::string::npos);
    EXPECT_NE(message("LP0").find("1-based"), std::string::npos);
    EXPECT_NE(message("LP1,point=2").find("more than one"), std::string::npos);
    EXPECT_NE(message("branch=3").find("out of range"), std::string::npos);
    EXPECT_NE(message("zz=1").find("no point"), std::string::npos);
}

// A degree-valued system: display values in files become internal radians.
std::shared_ptr<testing::LambdaSystem> degreeSystem() {
    auto s = testing::cuspSystem();
    s->mutableStates()[0] = Variable{"alpha", "rad", "deg", kDegPerRad};
    s->mutableParameters()[1] = Variable{"delta_e", "rad", "deg", kDegPerRad};
    return s;
}

TEST(ResultSelector, TrimResultsAndStateFilesGiveNamedDisplayValues) {
    auto sys = degreeSystem();
    const fs::path trim =
        scratch("trim.json", R"({"model": "x", "result": {"state": {"alpha[deg]": 9.0},
        "parameters": {"a[1]": -1.0, "delta_e[deg]": -4.5}}})");
    const SelectedPoint t =
        selectResultPoint(trim.string(), *sys, Vector::Zero(1), Vector::Zero(2));
    EXPECT_NEAR(t.state[0], 9.0 / kDegPerRad, 1e-16);
    EXPECT_NEAR(t.parameters[1], -4.5 / kDegPerRad, 1e-16);
    EXPECT_EQ(t.parameters[0], -1.0);
    EXPECT_EQ(t.from_file.size(), 3u);
    const SelectedPoint inl =
        selectResultPoint(R"({"state": {"alpha": 2}})", *sys, Vector::Zero(1), Vector::Zero(2));
    EXPECT_NEAR(inl.state[0], 2.0 / kDegPerRad, 1e-16);
    EXPECT_EQ(inl.kind, "state");
    EXPECT_THROW(selectResultPoint("{\"state\": ", *sys, Vector::Zero(1), Vector::Zero(2)),
                 InputError);
}

TEST(ResultSelector, HistoriesByTimeAndEnd) {
    auto sys = degreeSystem();
    const fs::path h = scratch(
        "h.csv", "t[s],alpha[deg],delta_e[deg],V[ft/s]\n0,1,0,500\n0.5,2,-1,501\n1,3,-2,502\n");
    const auto at = [&](const std::string& sel) {
        return selectResultPoint(h.string() + sel, *sys, Vector::Zero(1), Vector::Zero(2));
    };
    EXPECT_NEAR(at("").state[0], 3.0 / kDegPerRad, 1e-16);  // no selector: the end of the run
    EXPECT_NEAR(at("#end").state[0], 3.0 / kDegPerRad, 1e-16);
    const SelectedPoint mid = at("#t=0.6");
    EXPECT_NEAR(mid.state[0], 2.0 / kDegPerRad, 1e-16);
    EXPECT_NEAR(mid.parameters[1], -1.0 / kDegPerRad, 1e-16);  // the control at that time
    EXPECT_DOUBLE_EQ(mid.time, 0.5);
    EXPECT_NEAR(at("#0").state[0], 1.0 / kDegPerRad, 1e-16);
}

TEST(ResultSelector, BranchTablesCountEachPointOnceAndReadTheirSpecialPoints) {
    auto sys = testing::cuspSystem();
    // A special point as a repeated row (index 1) and one in the row of its point (index 3).
    const fs::path csv = scratch(
        "b.csv",
        "branch,index,arclength,a[1],b[1],x[1],stability,n_unstable_real,n_unstable_complex,"
        "special\n"
        "0,0,0,-1,-0.5,1.1,S,0,0,\n0,1,0.1,-1,-0.4,1.0,S,0,0,\n0,1,0.12,-1,-0.38,0.95,L,0,0,LP\n"
        "0,2,0.2,-1,-0.3,0.9,U,1,0,\n1,3,0.3,-1,-0.2,0.8,U,1,0,HB\n");
    const ResultFile f = readResultFile(csv.string());
    EXPECT_EQ(f.points().size(), 4u);
    ASSERT_EQ(f.special.size(), 2u);
    const SelectedPoint lp = selectPoint(f, "LP1", *sys, Vector::Zero(1), Vector::Zero(2));
    EXPECT_DOUBLE_EQ(lp.parameters[1], -0.38);
    EXPECT_DOUBLE_EQ(selectPoint(f, "branch=1,HB", *sys, Vector::Zero(1), Vector::Zero(2)).state[0],
                     0.8);
    EXPECT_THROW(selectPoint(f, "branch=0,HB", *sys, Vector::Zero(1), Vector::Zero(2)), InputError);
    EXPECT_DOUBLE_EQ(selectPoint(f, "point=-1", *sys, Vector::Zero(1), Vector::Zero(2)).state[0],
                     0.8);
}

TEST(ResultSelector, VectorsOfAnotherSystemAreNotTakenForThisOne) {
    const CuspResult c;
    auto other = testing::foldSystem();  // "fold": x, mu
    const ResultFile f = readResultFile(c.file.string());
    // Special points carry names too (x), so they map by name; plain branch points do not.
    const SelectedPoint sp = selectPoint(f, "LP1", *other, Vector::Zero(1), Vector::Zero(1));
    EXPECT_EQ(sp.from_file, std::vector<std::string>{"x"});
    EXPECT_THROW(selectPoint(f, "point=0", *other, Vector::Zero(1), Vector::Zero(1)), InputError);
}

TEST(ResultSelector, ReferencesSplitAtTheLastHashAndKeepInlineJsonWhole) {
    EXPECT_EQ(splitResultReference("a#b/c.json#HB2").file, "a#b/c.json");
    EXPECT_EQ(splitResultReference("a#b/c.json#HB2").selector, "HB2");
    EXPECT_TRUE(splitResultReference(" {\"state\": {\"x#\": 1}}").inline_json);
    EXPECT_TRUE(looksLikeResultReference("t.json"));
    EXPECT_TRUE(looksLikeResultReference("x#1"));
    EXPECT_FALSE(looksLikeResultReference("trim"));
}

}  // namespace
}  // namespace spinscape::core
