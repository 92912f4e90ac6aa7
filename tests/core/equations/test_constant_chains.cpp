// Constant expressions resolved in dependence order in linear time: a chain of thousands of
// constants written in the worst order (each needs the one after it) loads, with the right
// values; cycles and unknown names are still errors.
#include <gtest/gtest.h>

#include <string>

#include "spinscape/core/Error.h"
#include "spinscape/core/equations/EquationModel.h"

namespace spinscape::core {
namespace {

using nlohmann::json;

// "c<k>"; built with append(): GCC 12 -O3 warns falsely (-Wrestrict) on "c" + string.
std::string c(int k) { return std::string("c").append(std::to_string(k)); }

json chainModel(int n) {
    // c0 = 1, c_k = c_{k-1} + 1 written from the end, so c_{n-1} = n. The old pass-based
    // resolution needed n passes over n expressions (1,000 took 59 s).
    json constants = json::object();
    constants["c0"] = 1.0;
    for (int k = 1; k < n; ++k) constants[c(k)] = c(k - 1).append(" + 1");
    return {{"format", "spinscape-model"}, {"version", 1}, {"kind", "equations"}, {"name", "chain"},
            {"states", json::array({{{"name", "x"}}})}, {"parameters", json::array({{{"name", "a"}}})},
            {"constants", constants}, {"rhs", {{"x", std::string("a - ").append(c(n - 1)).append(" * x")}}}};
}

TEST(ConstantChains, ThousandsOfChainedConstantsResolveToTheirValues) {
    const int n = 3000;
    const auto model = parseEquationModel(chainModel(n), "chain.json");
    Vector x(1), p(1), f(1);
    x << 1.0;
    p << 0.0;
    model->evaluate(x, p, f);
    EXPECT_DOUBLE_EQ(f[0], -static_cast<double>(n));  // -c_{n-1} x with c_{n-1} = n
}

TEST(ConstantChains, CyclesAndUnknownNamesAreErrors) {
    json m = chainModel(4);
    m["constants"]["c0"] = "c3 * 2";  // c0 -> c3 -> c2 -> c1 -> c0
    try {
        parseEquationModel(m, "cycle.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("cycle"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("c0"), std::string::npos) << e.what();
    }
    m = chainModel(4);
    m["constants"]["c2"] = "c1 + nope";
    try {
        parseEquationModel(m, "unknown.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("unknown symbol 'nope'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("/constants/c2"), std::string::npos) << e.what();
    }
}

TEST(ConstantChains, AHugeExpressionIsNotEchoedWhole) {
    json m = chainModel(2);
    m["constants"]["c1"] = std::string(1 << 20, '(');
    try {
        parseEquationModel(m, "huge.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_LT(std::string(e.what()).size(), 400u);
    }
}

}  // namespace
}  // namespace spinscape::core
