// One broken file per error class: each must fail with an InputError that names the file,
// the line:column or JSON path, and the problem.

#include <gtest/gtest.h>

#include <fstream>
#include <initializer_list>
#include <string>

#include "spinscape/core/Error.h"
#include "spinscape/core/equations/EquationModel.h"
#include "ScratchFolder.h"

namespace spinscape::core {
namespace {

using nlohmann::json;

json validModel() {
    return json::parse(R"({
      "format": "spinscape-model", "version": 1, "kind": "equations", "name": "test",
      "states": [{"name": "x", "default": 0.5}, {"name": "y"}],
      "parameters": [{"name": "a", "default": 1}],
      "constants": {"k": 2},
      "rhs": {"x": "a*x - y", "y": "x - k*y"}
    })");
}

class EquationErrors : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = spinscape::testing::scratchFolder(std::string("eq-errors-") +
                                                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }

    std::filesystem::path write(const std::string& text) {
        const auto path = dir_ / "broken.json";
        std::ofstream(path) << text;
        return path;
    }

    // Loads text from a file and expects an InputError whose message contains every fragment.
    void expectErrorText(const std::string& text, std::initializer_list<std::string> fragments) {
        const auto path = write(text);
        try {
            loadEquationModel(path);
            ADD_FAILURE() << "expected InputError for\n" << text;
        } catch (const InputError& e) {
            const std::string message = e.what();
            EXPECT_NE(message.find(path.string()), std::string::npos)
                << "file not named: " << message;
            for (const auto& fragment : fragments) {
                EXPECT_NE(message.find(fragment), std::string::npos)
                    << "missing '" << fragment << "' in: " << message;
            }
        }
    }
    void expectError(const json& doc, std::initializer_list<std::string> fragments) {
        expectErrorText(doc.dump(2), fragments);
    }

    std::filesystem::path dir_;
};

TEST_F(EquationErrors, ValidModelLoads) {
    const auto model = loadEquationModel(write(validModel().dump(2)));
    Vector x(2), p(1);
    x << 1.0, 2.0;
    p << 3.0;
    const Vector f = (*model)(x, p);
    EXPECT_DOUBLE_EQ(f[0], 1.0);   // 3*1 - 2
    EXPECT_DOUBLE_EQ(f[1], -3.0);  // 1 - 2*2
    EXPECT_TRUE(model->warnings().empty());
    EXPECT_FALSE(model->hasExactJacobian());
}

TEST_F(EquationErrors, MalformedJsonGivesLineAndColumn) {
    expectErrorText("{\n  \"format\": \"spinscape-model\",\n  \"version\": 1,,\n}",
                    {":3:16:", "malformed JSON", "unexpected ','"});
    expectErrorText("{\n  \"states\": [1, 2", {":2:18:", "malformed JSON", "end of input"});
    expectErrorText("{\"constants\": {\"big\": 1e400}}", {"malformed JSON", "overflow"});
}

TEST_F(EquationErrors, FileNotFound) {
    try {
        loadEquationModel(dir_ / "missing.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("missing.json: cannot open"), std::string::npos)
            << e.what();
    }
}

TEST_F(EquationErrors, MissingRhsForAState) {
    json doc = validModel();
    doc["rhs"].erase("y");
    expectError(doc, {": /rhs: ", "missing rhs for state 'y'"});
}

TEST_F(EquationErrors, RhsForUnknownState) {
    json doc = validModel();
    doc["rhs"]["z"] = "x";
    expectError(doc, {": /rhs/z: ", "unknown state 'z'", "states: x, y"});
}

TEST_F(EquationErrors, UnknownSymbolIsNamedWithItsExpression) {
    json doc = validModel();
    doc["rhs"]["x"] = "a*x - q";
    expectError(doc, {": /rhs/x: ", "unknown symbol 'q'", "'a*x - q'", "column 7"});
    doc["rhs"]["x"] = "foo(x)";
    expectError(doc, {": /rhs/x: ", "unknown symbol 'foo'"});
}

TEST_F(EquationErrors, SyntaxErrorGivesColumn) {
    json doc = validModel();
    doc["rhs"]["y"] = "x +* 2";
    expectError(doc, {": /rhs/y: ", "syntax error at column 4", "'x +* 2'"});
    doc["rhs"]["y"] = "sin(x";
    expectError(doc, {": /rhs/y: ", "syntax error", "parenthesis"});
    doc["rhs"]["y"] = "x, y";
    expectError(doc, {": /rhs/y: ", "2 comma-separated values"});
    doc["rhs"]["y"] = "  ";
    expectError(doc, {": /rhs/y: ", "empty expression"});
}

TEST_F(EquationErrors, AssignmentIsRejected) {
    json doc = validModel();
    doc["rhs"]["x"] = "x = 3";
    expectError(doc, {": /rhs/x: ", "assignment '=' at column 3"});
    doc["rhs"]["x"] = "(x <= 3) + (x == y) + (x != 1) + (x >= 0)";  // comparisons are fine
    EXPECT_NO_THROW(loadEquationModel(write(doc.dump())));
}

TEST_F(EquationErrors, DivisionByAConstantZero) {
    json doc = validModel();
    doc["rhs"]["x"] = "a*x / (k - 2)";
    expectError(doc, {": /rhs/x: ", "division by a constant zero", "'(k - 2)'"});
    doc["rhs"]["x"] = "x/0";
    expectError(doc, {": /rhs/x: ", "division by a constant zero", "'0'"});
    doc["rhs"]["x"] = "x / 2 / -0.0^3";
    expectError(doc, {": /rhs/x: ", "division by a constant zero", "'-0.0^3'"});
    doc["rhs"]["x"] = "x/(0*y)";
    expectError(doc, {": /rhs/x: ", "is 0 at every sampled point", "'(0*y)'"});
    doc["rhs"]["x"] = "x/sin(0)";
    expectError(doc, {": /rhs/x: ", "division by a constant zero", "'sin(0)'"});
    // A denominator that is zero only somewhere is legitimate.
    doc["rhs"]["x"] = "1/(1 + x^2) + x/(a - 1)";
    EXPECT_NO_THROW(loadEquationModel(write(doc.dump())));
}

TEST_F(EquationErrors, DivisionByZeroInsideADefinition) {
    json doc = validModel();
    doc["definitions"] =
        json::parse(R"([{"name": "z", "expr": "k - 2"}, {"name": "w", "expr": "x / z"}])");
    doc["rhs"]["x"] = "w";
    expectError(doc, {": /definitions/1/expr: ", "'z'", "is 0 at every sampled point"});
}

TEST_F(EquationErrors, NonFiniteConstantsAndNumbers) {
    json doc = validModel();
    doc["constants"]["bad"] = "1/0";
    expectError(doc, {": /constants/bad: ", "evaluates to inf"});
    doc["constants"]["bad"] = "sqrt(-1)";
    expectError(doc, {": /constants/bad: ", "evaluates to", "nan"});
    doc["constants"]["bad"] = "nan";
    expectError(doc, {": /constants/bad: ", "unknown symbol 'nan'"});
    doc["constants"]["bad"] = "bad2 + 1";
    doc["constants"]["bad2"] = "bad * 2";
    expectError(doc, {"cycle", "bad, bad2"});
}

TEST_F(EquationErrors, ConstantExpressionsResolveInDependenceOrder) {
    json doc = validModel();
    doc["constants"] = json::parse(R"({"a2": "b1 * 2", "b1": "pi / 2", "k": "a2 - pi + 2"})");
    doc["parameters"][0]["name"] = "c";
    doc["rhs"]["x"] = "c*x - y";
    const auto model = loadEquationModel(write(doc.dump()));
    Vector x(2), p(1);
    x << 0.0, 1.0;
    p << 0.0;
    EXPECT_NEAR((*model)(x, p)[1], -2.0, 1e-15);  // k = 2
}

TEST_F(EquationErrors, DuplicateNames) {
    json doc = validModel();
    doc["parameters"][0]["name"] = "x";
    expectError(doc, {": /parameters/0/name: ", "duplicate name 'x'", "/states/0/name"});
    doc = validModel();
    doc["constants"]["a"] = 1;
    expectError(doc, {"duplicate name 'a'"});
}

TEST_F(EquationErrors, UnknownUnit) {
    json doc = validModel();
    doc["states"][0]["unit"] = "furlong";
    expectError(doc, {": /states/0/unit: ", "unknown unit 'furlong'", "rad/s"});
    doc["states"][0]["unit"] = "rad";
    doc["states"][0]["display_unit"] = "grad";
    expectError(doc, {": /states/0/unit: ", "unknown display unit 'grad'", "deg"});
}

TEST_F(EquationErrors, NameClashesWithBuiltIn) {
    for (const char* name : {"sin", "exp", "min", "_pi", "pi"}) {
        json doc = validModel();
        doc["parameters"][0]["name"] = name;
        doc["rhs"]["x"] = "x";
        expectError(
            doc, {": /parameters/0/name: ", std::string("'") + name + "' clashes with a built-in"});
    }
    json doc = validModel();
    doc["states"][1]["name"] = "2y";
    expectError(doc, {": /states/1/name: ", "not a valid name"});
}

TEST_F(EquationErrors, WrongTypes) {
    json doc = validModel();
    doc["states"][0]["default"] = "zero";
    expectError(doc, {": /states/0/default: ", "expected a number, got a string"});
    doc = validModel();
    doc["states"] = json::object();
    expectError(doc, {": /states: ", "expected an array, got an object"});
    doc = validModel();
    doc["rhs"]["x"] = json::array();
    expectError(doc, {": /rhs/x: ", "expected an expression string, got an array"});
    doc = validModel();
    doc["version"] = "1";
    expectError(doc, {": /version: ", "expected an integer"});
    expectErrorText("[1, 2]", {": /: ", "expected an object"});
}

TEST_F(EquationErrors, HeaderChecks) {
    json doc = validModel();
    doc["version"] = 2;
    expectError(doc, {": /version: ", "unsupported version 2"});
    doc = validModel();
    doc["kind"] = "aircraft";
    expectError(doc, {": /kind: ", "expected \"equations\""});
    doc = validModel();
    doc.erase("format");
    expectError(doc, {": /: ", "missing required key \"format\""});
}

TEST_F(EquationErrors, RangesAndDefaults) {
    json doc = validModel();
    doc["parameters"][0]["min"] = 2;
    expectError(doc, {": /parameters/0/default: ", "outside [min, max]"});
    doc["parameters"][0]["max"] = 1;
    expectError(doc, {": /parameters/0: ", "min > max"});
}

TEST_F(EquationErrors, DefinitionUsedBeforeItIsDefined) {
    json doc = validModel();
    doc["definitions"] =
        json::parse(R"([{"name": "u", "expr": "v + 1"}, {"name": "v", "expr": "x"}])");
    expectError(doc, {": /definitions/0/expr: ", "definition 'v' is used before it is defined"});
}

TEST_F(EquationErrors, WrongExplicitJacobianEntryIsRejected) {
    json doc = validModel();
    doc["jacobian"] =
        json::parse(R"({"states": {"x": {"x": "a", "y": "1"}, "y": {"x": "1", "y": "-k"}}})");
    expectError(doc, {": /jacobian/states/x/y: ", "'1' gives 1", "d(x)/d(y) by differences is -1"});
    doc["jacobian"] = json::parse(R"({"states": {"x": {"x": "a"}, "y": {"x": "1", "y": "-k"}}})");
    expectError(doc, {": /jacobian/states/x: ", "entry for 'y' is omitted (taken as 0)"});
    doc["jacobian"] = json::parse(R"({"states": {"z": {"x": "1"}}})");
    expectError(doc, {": /jacobian/states/z: ", "unknown state 'z'"});
    doc["jacobian"] =
        json::parse(R"({"states": {"x": {"x": "a", "y": "-1"}, "y": {"x": "1", "y": "-k"}},
                                      "parameters": {"x": {"a": "y"}}})");
    expectError(doc, {": /jacobian/parameters/x/a: ", "d(x)/d(a) by differences"});
}

TEST_F(EquationErrors, RightJacobianOfALargeRhsIsAccepted) {
    // Differencing round-off grows with |f| (~3e-13 |f|); a correct entry must still pass.
    json doc = validModel();
    doc["rhs"]["x"] = "1e8 + a*x - y";
    doc["jacobian"] = json::parse(
        R"({"states": {"x": {"x": "a", "y": "-1"}, "y": {"x": "1", "y": "-k"}}})");
    EXPECT_NO_THROW(loadEquationModel(write(doc.dump())));
    doc["jacobian"]["states"]["x"]["x"] = "a + 1";  // still wrong by far more than round-off
    expectError(doc, {": /jacobian/states/x/x: ", "'a + 1' gives 2"});
}

TEST_F(EquationErrors, FalseSymmetryIsRejected) {
    json doc = validModel();
    doc["symmetries"] = json::parse(R"([{"name": "flip-x", "states": {"x": -1}}])");
    expectError(doc, {": /symmetries: ", "symmetry 'flip-x' does not hold"});
    doc["symmetries"] = json::parse(R"([{"name": "odd", "states": {"x": -1, "y": -1}}])");
    EXPECT_NO_THROW(loadEquationModel(write(doc.dump())));  // linear: f(-x) = -f(x)
    doc["symmetries"] = json::parse(R"([{"name": "half", "states": {"x": 0.5}}])");
    expectError(doc, {": /symmetries/0/states/x: ", "1 or -1"});
}

TEST_F(EquationErrors, UnknownKeysWarnButLoad) {
    json doc = validModel();
    doc["colour"] = "blue";
    doc["states"][0]["colour"] = "red";
    const auto model = loadEquationModel(write(doc.dump()));
    ASSERT_EQ(model->warnings().size(), 2u);
    EXPECT_NE(model->warnings()[0].find("/colour: unknown key ignored"), std::string::npos)
        << model->warnings()[0];
    EXPECT_NE(model->warnings()[1].find("/states/0/colour: unknown key ignored"),
              std::string::npos);
}

TEST_F(EquationErrors, UnitsConvertForDisplay) {
    json doc = validModel();
    doc["states"][0]["unit"] = "rad";
    doc["states"][1]["unit"] = "m/s";
    doc["states"][1]["display_unit"] = "ft/s";
    doc["parameters"][0]["unit"] = "furlong";
    doc["parameters"][0]["display_unit"] = "fl";
    doc["parameters"][0]["display_per_internal"] = 0.5;
    const auto model = loadEquationModel(write(doc.dump()));
    EXPECT_EQ(model->states()[0].header(), "x[deg]");
    EXPECT_DOUBLE_EQ(model->states()[0].toDisplay(kPi), 180.0);
    EXPECT_EQ(model->states()[1].display_unit, "ft/s");
    EXPECT_DOUBLE_EQ(model->states()[1].toDisplay(0.3048), 1.0);
    EXPECT_EQ(model->parameters()[0].header(), "a[fl]");
    EXPECT_DOUBLE_EQ(model->parameters()[0].fromDisplay(1.0), 2.0);
}

}  // namespace
}  // namespace spinscape::core
