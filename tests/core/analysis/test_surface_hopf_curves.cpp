// The Hopf curves of the ALFLEX surface over (delta_a, delta_e) (issue 10). The Hopf curve
// from a row's HB runs into the Bogdanov-Takens points of the fold curve; with the closure
// <v0, F v> = 0 it crawled there at the smallest step until max_steps (10,000 points, most
// of the surface's time) and never reached them. On the surface a Hopf curve must hold Hopf
// points only (past a BT the continuation goes on as neutral saddles, no bifurcation), end
// on the range's edge or at a BT, and meet the fold curve at that BT.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "spinscape/core/analysis/SurfaceBuilder.h"
#include "spinscape/core/models/ModelRegistry.h"

namespace spinscape::core::analysis {
namespace {

using continuation::SpecialPointType;
constexpr double kDeg = kPi / 180.0;

struct AlflexSurface {
    std::shared_ptr<const DynamicalSystem> sys = std::shared_ptr<const DynamicalSystem>(loadModel("alflex"));
    SurfaceOptions o;
    EquilibriumSurface s;
    AlflexSurface() {
        o.parameter1 = sys->requireParameterIndex("delta_a");
        o.parameter2 = sys->requireParameterIndex("delta_e");
        o.parameter1_min = -20 * kDeg;
        o.parameter1_max = 20 * kDeg;
        for (int k = 0; k < 6; ++k) o.parameter2_values.push_back((-7.0 + 4.0 * k) * kDeg);
        o.lifted_state = sys->requireStateIndex("alpha");
        o.parameters = sys->defaultParameters();
        o.parameter1_start = 0.0;
        o.discover = true;
        o.continuation.scaling = continuation::ScalingMode::Display;
        o.continuation.ds = 0.5;
        o.continuation.ds_max = 2.0;
        o.fold_curves = FoldCurveMethod::TwoParameter;
        o.hopf_curves = true;
        s = buildEquilibriumSurface(sys, o);
    }
    Vector parametersAt(double p1, double p2) const {
        Vector p = o.parameters;
        p[o.parameter1] = p1;
        p[o.parameter2] = p2;
        return p;
    }
};

const AlflexSurface& surface() {
    static const AlflexSurface s;
    return s;
}

TEST(SurfaceHopfCurves, AlflexHopfCurvesHoldHopfPointsOnly) {
    const auto& a = surface();
    int hopf_points = 0;
    for (const SurfaceCurve& c : a.s.fold_curves) {
        if (c.type != SpecialPointType::HB) continue;
        for (const SurfaceCurvePoint& q : c.points) {
            Matrix J(5, 5);
            a.sys->jacobianState(q.state, a.parametersAt(q.parameter1, q.parameter2), J);
            const Eigen::VectorXcd mu = Eigen::EigenSolver<Matrix>(J, false).eigenvalues();
            // A complex pair on the imaginary axis, or (a BT end) a double zero.
            bool hopf = false;
            int zeros = 0;
            for (Eigen::Index i = 0; i < mu.size(); ++i) {
                if (mu[i].imag() > 1e-4 && std::abs(mu[i].real()) < 1e-6 * (1 + mu[i].imag())) hopf = true;
                if (std::abs(mu[i]) < 1e-3) ++zeros;
            }
            EXPECT_TRUE(hopf || zeros >= 2) << "not a Hopf point at delta_a " << q.parameter1 / kDeg << ", delta_e "
                                            << q.parameter2 / kDeg;
            ++hopf_points;
        }
    }
    EXPECT_GT(hopf_points, 100);
}

TEST(SurfaceHopfCurves, AlflexHopfCurvesEndOnTheEdgeOrAtTheFoldCurvesBt) {
    const auto& a = surface();
    std::vector<continuation::SpecialPoint> fold_bt;
    for (const SurfaceCurve& c : a.s.fold_curves)
        if (c.type == SpecialPointType::LP)
            for (const auto& sp : c.special_points)
                if (sp.type == SpecialPointType::BT && sp.converged) fold_bt.push_back(sp);
    ASSERT_EQ(fold_bt.size(), 2u);  // mirror images at delta_a = -/+5.79 deg, delta_e = 3.97 deg
    int ends_at_bt = 0;
    for (const SurfaceCurve& c : a.s.fold_curves) {
        if (c.type != SpecialPointType::HB) continue;
        ASSERT_GE(c.points.size(), 2u);
        for (const std::size_t end : {std::size_t{0}, c.points.size() - 1}) {
            const SurfaceCurvePoint& q = c.points[end];
            const bool edge = std::abs(std::abs(q.parameter1) - 20 * kDeg) < 1e-9 ||
                              std::abs(q.parameter2 - a.o.parameter2_values.front()) < 1e-9 ||
                              std::abs(q.parameter2 - a.o.parameter2_values.back()) < 1e-9;
            const continuation::SpecialPoint* bt = nullptr;
            for (const auto& sp : c.special_points)
                if (sp.type == SpecialPointType::BT && sp.point_index == end) bt = &sp;
            EXPECT_TRUE(edge || bt) << "a Hopf curve stops inside the range at delta_a " << q.parameter1 / kDeg;
            if (!bt) continue;
            ++ends_at_bt;
            EXPECT_TRUE(bt->converged);
            double nearest = 1e9;
            for (const auto& f : fold_bt)
                nearest = std::min(nearest, (f.parameters - bt->parameters).cwiseAbs().maxCoeff());
            EXPECT_LT(nearest, 1e-7) << "the Hopf curve's BT is not the fold curve's";
        }
    }
    EXPECT_EQ(ends_at_bt, 2);
}

}  // namespace
}  // namespace spinscape::core::analysis
