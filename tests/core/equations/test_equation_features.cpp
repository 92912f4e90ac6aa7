// Features of equation models beyond the right-hand side: derived outputs, definitions
// shared by rhs and Jacobian, mixed explicit/differenced Jacobian blocks, and the
// DynamicalSystem view (names, defaults, ranges) that describe and trim rely on.

#include <gtest/gtest.h>

#include <cmath>

#include "spinscape/core/equations/EquationModel.h"

namespace spinscape::core {
namespace {

using nlohmann::json;

// A damped pendulum with angle in rad (shown in deg) and a derived energy output.
json pendulum() {
    return json::parse(R"json({
      "format": "spinscape-model", "version": 1, "kind": "equations", "name": "pendulum",
      "description": "theta'' = -(g/L) sin(theta) - c theta'",
      "states": [
        {"name": "theta", "unit": "rad", "default": 0.1, "min": -4, "max": 4},
        {"name": "omega", "unit": "rad/s", "default": 0}
      ],
      "parameters": [
        {"name": "L", "unit": "m", "display_unit": "ft", "default": 1, "min": 0.1, "max": 10},
        {"name": "c", "unit": "1/s", "default": 0.1}
      ],
      "constants": {"g": 9.80665},
      "definitions": [{"name": "w2", "expr": "g / L"}],
      "rhs": {"theta": "omega", "omega": "-w2*sin(theta) - c*omega"},
      "outputs": [
        {"name": "energy", "unit": "1", "expr": "0.5*omega^2 + w2*(1 - cos(theta))"},
        {"name": "theta_deg", "unit": "1", "expr": "theta*180/pi"}
      ],
      "jacobian": {"states": {"theta": {"omega": "1"}, "omega": {"theta": "-w2*cos(theta)", "omega": "-c"}}}
    })json");
}

TEST(EquationFeatures, DescribesStatesParametersAndUnits) {
    const auto model = parseEquationModel(pendulum(), "pendulum.json");
    EXPECT_EQ(model->name(), "pendulum");
    EXPECT_EQ(model->description(), "theta'' = -(g/L) sin(theta) - c theta'");
    EXPECT_EQ(model->requireStateIndex("omega"), 1);
    EXPECT_EQ(model->requireParameterIndex("c"), 1);
    EXPECT_EQ(model->states()[0].header(), "theta[deg]");
    EXPECT_EQ(model->states()[1].header(), "omega[deg/s]");
    EXPECT_EQ(model->parameters()[0].header(), "L[ft]");
    EXPECT_DOUBLE_EQ(model->parameters()[0].toDisplay(0.3048), 1.0);
    EXPECT_DOUBLE_EQ(model->defaultState()[0], 0.1);
    EXPECT_DOUBLE_EQ(model->states()[0].lower, -4.0);
    EXPECT_TRUE(std::isinf(model->states()[1].upper));
    EXPECT_EQ(model->outputs().size(), 2u);
}

TEST(EquationFeatures, OutputsAndDefinitions) {
    const auto model = parseEquationModel(pendulum(), "pendulum.json");
    Vector x(2), p(2), f(2), y(2);
    x << 0.7, -1.3;
    p << 2.0, 0.25;
    const double w2 = 9.80665 / 2.0;
    model->evaluate(x, p, f);
    EXPECT_DOUBLE_EQ(f[0], -1.3);
    EXPECT_NEAR(f[1], -w2 * std::sin(0.7) + 0.25 * 1.3, 1e-14);
    model->evaluateOutputs(x, p, y);
    EXPECT_NEAR(y[0], 0.5 * 1.69 + w2 * (1 - std::cos(0.7)), 1e-14);
    EXPECT_NEAR(y[1], 0.7 * 180.0 / kPi, 1e-12);
}

TEST(EquationFeatures, ExplicitStateJacobianWithDifferencedParameterJacobian) {
    const auto model = parseEquationModel(pendulum(), "pendulum.json");
    EXPECT_TRUE(model->hasExactJacobian());
    EXPECT_FALSE(model->hasExactParameterJacobian());
    Vector x(2), p(2);
    x << 0.7, -1.3;
    p << 2.0, 0.25;
    Matrix J(2, 2), Jp(2, 2);
    model->jacobianState(x, p, J);
    EXPECT_EQ(J(0, 0), 0.0);  // omitted entry: exactly zero
    EXPECT_EQ(J(0, 1), 1.0);
    EXPECT_NEAR(J(1, 0), -9.80665 / 2.0 * std::cos(0.7), 1e-14);
    model->jacobianParameters(x, p, Jp);
    // d/dL of -(g/L) sin(theta) = (g/L^2) sin(theta); d/dc = -omega.
    EXPECT_NEAR(Jp(1, 0), 9.80665 / 4.0 * std::sin(0.7), 1e-10);
    EXPECT_NEAR(Jp(1, 1), 1.3, 1e-10);
    EXPECT_NEAR(Jp(0, 0), 0.0, 1e-12);
    Vector column(2);
    model->jacobianParameter(x, p, 0, column);
    EXPECT_EQ(column, Jp.col(0));
}

TEST(EquationFeatures, EvaluationLeavesNoStateBehind) {
    // Differencing perturbs the thread's buffer; a following evaluate must not see it.
    json doc = pendulum();
    doc.erase("jacobian");
    const auto model = parseEquationModel(doc, "pendulum.json");
    Vector x(2), p(2), f1(2), f2(2);
    x << 0.7, -1.3;
    p << 2.0, 0.25;
    model->evaluate(x, p, f1);
    Matrix J(2, 2);
    model->jacobianState(x, p, J);
    Vector y(2);
    model->evaluateOutputs(x, p, y);
    model->evaluate(x, p, f2);
    EXPECT_EQ(f1, f2);
}

}  // namespace
}  // namespace spinscape::core
