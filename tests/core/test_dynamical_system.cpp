#include <gtest/gtest.h>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/Error.h"

namespace spinscape::core {
namespace {

// x' = mu - x^2, y' = x*y: small enough to check by hand.
class Quadratic final : public DynamicalSystem {
public:
    Quadratic() {
        states_ = {{"x", "1", "1"}, {"y", "1", "1"}};
        parameters_ = {{"mu", "1", "1"}};
    }
    std::string name() const override { return "quadratic"; }
    void evaluate(ConstVectorRef x, ConstVectorRef p, VectorRef f) const override {
        f[0] = p[0] - x[0] * x[0];
        f[1] = x[0] * x[1];
    }
};

TEST(DynamicalSystem, FiniteDifferenceJacobianMatchesAnalytic) {
    Quadratic sys;
    Vector x(2), p(1);
    x << 1.5, -0.7;
    p << 0.3;
    Matrix J(2, 2);
    sys.jacobianState(x, p, J);
    EXPECT_NEAR(J(0, 0), -3.0, 1e-9);
    EXPECT_NEAR(J(0, 1), 0.0, 1e-9);
    EXPECT_NEAR(J(1, 0), -0.7, 1e-9);
    EXPECT_NEAR(J(1, 1), 1.5, 1e-9);
    Matrix Jp(2, 1);
    sys.jacobianParameters(x, p, Jp);
    EXPECT_NEAR(Jp(0, 0), 1.0, 1e-9);
    EXPECT_NEAR(Jp(1, 0), 0.0, 1e-9);
}

TEST(DynamicalSystem, UnknownNamesNameTheCandidates) {
    Quadratic sys;
    EXPECT_EQ(sys.requireStateIndex("y"), 1);
    try {
        sys.requireParameterIndex("nu");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("mu"), std::string::npos) << e.what();
    }
}

TEST(Variable, DisplayConversionRoundTrips) {
    Variable alpha{"alpha", "rad", "deg", kDegPerRad};
    EXPECT_NEAR(alpha.toDisplay(kPi / 6), 30.0, 1e-12);
    EXPECT_NEAR(alpha.fromDisplay(30.0), kPi / 6, 1e-15);
    EXPECT_EQ(alpha.header(), "alpha[deg]");
}

}  // namespace
}  // namespace spinscape::core
