#include <gtest/gtest.h>

#include <cmath>

#include "spinscape/core/Error.h"
#include "spinscape/core/io/CsvTable.h"

namespace spinscape::core {
namespace {

TEST(CsvTable, FindsColumnsByVariableNameAndReadsNumbers) {
    const CsvTable t = parseCsv("branch,delta_a[deg],p[deg/s],pp[1],stability\n0,-2.5,10,1,S\n0,,1e2,2,U\n", "b.csv");
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.require("p"), 2u);  // "p" must not match "pp[1]"
    EXPECT_EQ(t.require("pp"), 3u);
    EXPECT_EQ(t.unitOf(t.require("p")), "deg/s");
    const auto da = t.numbers(t.require("delta_a"));
    EXPECT_DOUBLE_EQ(da[0], -2.5);
    EXPECT_TRUE(std::isnan(da[1]));
    EXPECT_DOUBLE_EQ(t.numbers(2)[1], 100.0);
    EXPECT_FALSE(t.find("q").has_value());
}

TEST(CsvTable, ErrorsNameFileLineAndColumn) {
    try {
        parseCsv("a,b\n1,2\n3\n", "x.csv");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("x.csv:3"), std::string::npos) << e.what();
    }
    const CsvTable t = parseCsv("a,b[deg]\n1,2\n1,zz\n", "y.csv");
    try {
        t.numbers(1);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("y.csv:3"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("b[deg]"), std::string::npos) << e.what();
    }
    EXPECT_THROW(t.require("c"), InputError);
    EXPECT_THROW(parseCsv("", "z.csv"), InputError);
}

}  // namespace
}  // namespace spinscape::core
