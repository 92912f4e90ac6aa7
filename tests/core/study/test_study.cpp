// The study model: computations with stable ids and provenance, and the one runner the GUI
// and batch callers share - results equal the plain drivers', partial results stream,
// cancel keeps the points so far, failures come back as data.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/core/study/ComputationRunner.h"
#include "spinscape/core/study/Study.h"

namespace {

using namespace spinscape::core;
using namespace spinscape::core::study;
namespace cont = spinscape::core::continuation;

// ALFLEX at delta_e = 7 deg (Delta delta_e = 4 deg, seed 002), delta_a free over +-20 deg.
Computation alflexBranch(Study& study, bool discover) {
    Computation c;
    c.name = "roll";
    c.model = {"alflex", ""};
    c.system = study.model(c.model);
    Vector p = c.system->defaultParameters();
    const auto de = c.system->requireParameterIndex("delta_e");
    p[de] = c.system->parameters()[static_cast<std::size_t>(de)].fromDisplay(7.0);
    c.continuation.problem = cont::makeProblem(c.system, "delta_a", p, c.system->defaultState(),
                                               -20.0 / kDegPerRad, 20.0 / kDegPerRad);
    c.continuation.discover = discover;
    return c;
}

void expectSameBranch(const cont::Branch& a, const cont::Branch& b) {
    ASSERT_EQ(a.points.size(), b.points.size());
    for (std::size_t i = 0; i < a.points.size(); ++i) {
        EXPECT_EQ(a.points[i].parameter, b.points[i].parameter) << i;
        EXPECT_EQ(a.points[i].state, b.points[i].state) << i;
        EXPECT_EQ(a.points[i].stability.label, b.points[i].stability.label) << i;
    }
    ASSERT_EQ(a.special_points.size(), b.special_points.size());
    for (std::size_t i = 0; i < a.special_points.size(); ++i)
        EXPECT_EQ(a.special_points[i].parameters, b.special_points[i].parameters);
    EXPECT_EQ(a.stop_forward, b.stop_forward);
    EXPECT_EQ(a.stop_backward, b.stop_backward);
}

TEST(StudyRunner, ContinuationEqualsTheDriverBitForBit) {
    Study study;
    const Computation c = alflexBranch(study, false);
    const Result r = runComputation(c);
    ASSERT_EQ(r.status, ResultStatus::Finished) << r.message;
    ASSERT_EQ(r.branches.size(), 1u);
    expectSameBranch(r.branches[0], cont::continueBothDirections(c.continuation.problem, c.options));
    EXPECT_EQ(r.branches[0].stop_forward, cont::StopReason::BoundReached);
    EXPECT_EQ(r.branches[0].stop_backward, cont::StopReason::BoundReached);
}

TEST(StudyRunner, DiscoveryFindsTheRollingBranchesWithTheirHopfPoints) {
    Study study;
    RunControl control;
    int partials = 0;
    control.on_partial = [&partials](const Result&) { ++partials; };
    const Result r = runComputation(alflexBranch(study, true), control);
    EXPECT_GE(partials, 1);
    ASSERT_EQ(r.status, ResultStatus::Finished) << r.message;
    ASSERT_GE(r.branches.size(), 3u);
    ASSERT_EQ(r.branch_origins.size(), r.branches.size());
    // The rolling pair loses stability at a Hopf point at |delta_a| = 2.163 deg (validated
    // against seed 002 in the continuation tests); both mirror images must be there.
    int near_plus = 0, near_minus = 0;
    for (const auto& b : r.branches)
        for (const auto& sp : b.special_points) {
            if (sp.type != cont::SpecialPointType::HB || !sp.converged) continue;
            const double da = sp.parameters[b.free_parameter] * kDegPerRad;
            if (std::abs(da - 2.163) < 0.01) ++near_plus;
            if (std::abs(da + 2.163) < 0.01) ++near_minus;
        }
    EXPECT_GE(near_plus, 1);
    EXPECT_GE(near_minus, 1);
    // The partial result sent before discovery must not leave the final one "running".
    EXPECT_EQ(r.status, ResultStatus::Finished);
    EXPECT_NE(r.summary().find("branches"), std::string::npos) << r.summary();
}

TEST(StudyRunner, PartialResultsGrowAndEndBelowTheFinalCount) {
    Study study;
    std::vector<std::size_t> counts;
    RunControl control;
    control.partial_interval_s = 0.0;  // every point
    control.on_partial = [&](const Result& partial) {
        EXPECT_EQ(partial.status, ResultStatus::Running);
        counts.push_back(partial.pointCount());
    };
    const Result r = runComputation(alflexBranch(study, false), control);
    ASSERT_GT(counts.size(), 10u);
    // The backward run grows, then the forward run is shown joined to it: never shrinks.
    for (std::size_t i = 1; i < counts.size(); ++i) EXPECT_GE(counts[i], counts[i - 1]) << i;
    EXPECT_LE(counts.back(), r.pointCount());
}

TEST(StudyRunner, CancelStopsTheRunAndKeepsItsPoints) {
    Study study;
    std::atomic<bool> cancel{false};
    RunControl control;
    control.cancel = &cancel;
    control.partial_interval_s = 0.0;
    int partials = 0;
    control.on_partial = [&](const Result&) {
        if (++partials == 20) cancel = true;
    };
    const Computation c = alflexBranch(study, true);
    const Result full = runComputation(c);
    const Result r = runComputation(c, control);
    EXPECT_EQ(r.status, ResultStatus::Cancelled);
    ASSERT_EQ(r.branches.size(), 1u);  // discovery is not started after a cancel
    EXPECT_GE(r.branches[0].points.size(), 20u);
    EXPECT_LT(r.branches[0].points.size(), full.branches[0].points.size());
    EXPECT_TRUE(r.branches[0].stop_forward == cont::StopReason::Cancelled ||
                r.branches[0].stop_backward == cont::StopReason::Cancelled);
    EXPECT_EQ(r.summary().rfind("cancelled", 0), 0u) << r.summary();
}

TEST(StudyRunner, BadInputIsAFailedResultNotAnException) {
    Study study;
    Computation c = alflexBranch(study, false);
    c.continuation.problem.free_parameter = 99;
    const Result r = runComputation(c);
    EXPECT_EQ(r.status, ResultStatus::Failed);
    EXPECT_FALSE(r.message.empty());
    c = alflexBranch(study, false);
    c.options.ds_min = -1;
    EXPECT_EQ(runComputation(c).status, ResultStatus::Failed);
}

TEST(StudyRunner, HopfCurveFromTheBranchsHopfPointStartsThere) {
    Study study;
    const Computation branch = alflexBranch(study, true);
    const Result r = runComputation(branch);
    const cont::Branch* with_hb = nullptr;
    const cont::SpecialPoint* hb = nullptr;
    for (const auto& b : r.branches)
        for (const auto& sp : b.special_points)
            if (!hb && sp.type == cont::SpecialPointType::HB && sp.converged) hb = &sp, with_hb = &b;
    ASSERT_NE(hb, nullptr);
    Computation curve;
    curve.kind = ComputationKind::Curve;
    curve.model = branch.model;
    curve.system = branch.system;
    const auto de = curve.system->requireParameterIndex("delta_e");
    curve.curve.problem = cont::curveProblemFrom(*with_hb, curve.system, *hb, de);
    curve.curve.problem.parameter_min = {-20 / kDegPerRad, -7 / kDegPerRad};
    curve.curve.problem.parameter_max = {20 / kDegPerRad, 13 / kDegPerRad};
    const Result cr = runComputation(curve);
    ASSERT_EQ(cr.status, ResultStatus::Finished) << cr.message;
    ASSERT_EQ(cr.curves.size(), 1u);
    const auto& c0 = cr.curves[0];
    ASSERT_GT(c0.points.size(), 10u);
    const auto& start = c0.points[c0.start_index];
    EXPECT_NEAR(start.parameters[0], hb->parameters[with_hb->free_parameter], 1e-6);
    EXPECT_NEAR(start.parameters[1], hb->parameters[de], 1e-9);
    // Along a Hopf curve omega^2 > 0 away from BT points: the start is a real Hopf point.
    EXPECT_GT(start.kappa, 0.0);
}

TEST(StudyRunner, SimulationFromAStableEquilibriumStaysThere) {
    Study study;
    const Computation branch = alflexBranch(study, true);
    const Result r = runComputation(branch);
    // A stable point of a rolling branch (|p| > 50 deg/s), well away from its Hopf point.
    const auto ip = branch.system->requireStateIndex("p");
    const cont::BranchPoint* stable = nullptr;
    const cont::Branch* owner = nullptr;
    for (const auto& b : r.branches)
        for (const auto& pt : b.points)
            if (!stable && pt.stability.label == "S" && std::abs(pt.parameter * kDegPerRad - 6.0) < 0.5 &&
                std::abs(pt.state[ip] * kDegPerRad) > 50.0)
                stable = &pt, owner = &b;
    ASSERT_NE(stable, nullptr);
    Computation sim;
    sim.kind = ComputationKind::Simulation;
    sim.model = branch.model;
    sim.system = branch.system;
    sim.simulation.parameters = owner->parameters;
    sim.simulation.parameters[owner->free_parameter] = stable->parameter;
    sim.simulation.initial_state = stable->state;
    sim.simulation.duration_s = 10;
    const Result s = runComputation(sim);
    ASSERT_EQ(s.status, ResultStatus::Finished) << s.message;
    ASSERT_TRUE(s.simulation);
    EXPECT_LT((s.simulation->x_end - stable->state).norm(), 1e-6);
    std::atomic<bool> cancel{true};
    RunControl control;
    control.cancel = &cancel;
    EXPECT_EQ(runComputation(sim, control).status, ResultStatus::Cancelled);
}

TEST(StudyRunner, AlflexSurfaceRowAtDeltaE7HasTheBranchsHopfPoint) {
    Study study;
    const Computation branch = alflexBranch(study, true);
    Computation c;
    c.kind = ComputationKind::Surface;
    c.model = branch.model;
    c.system = branch.system;
    auto& o = c.surface;
    o.parameter1 = c.system->requireParameterIndex("delta_a");
    o.parameter2 = c.system->requireParameterIndex("delta_e");
    o.parameter1_min = -20 / kDegPerRad;
    o.parameter1_max = 20 / kDegPerRad;
    for (double de : {3.0, 7.0, 11.0}) o.parameter2_values.push_back(de / kDegPerRad);
    o.lifted_state = c.system->requireStateIndex("p");
    o.parameters = c.system->defaultParameters();
    o.parameters[o.parameter2] = o.parameter2_values.front();
    o.seeds = {c.system->defaultState()};
    o.discover = true;
    const Result r = runComputation(c);
    ASSERT_EQ(r.status, ResultStatus::Finished) << r.message;
    ASSERT_TRUE(r.surface);
    EXPECT_EQ(r.surface->parameter2_values.size(), 3u);
    EXPECT_FALSE(r.surface->triangles.empty());
    // Row 1 (delta_e = 7 deg) is the one-parameter run above: its rolling branch has the
    // Hopf point at delta_a = 2.163 deg.
    bool found = false;
    for (std::size_t b = 0; b < r.surface->branches.size(); ++b) {
        if (r.surface->branch_row[b] != 1) continue;
        for (const auto& sp : r.surface->branches[b].special_points)
            found = found || (sp.type == cont::SpecialPointType::HB &&
                              std::abs(sp.parameters[o.parameter1] * kDegPerRad - 2.163) < 0.01);
    }
    EXPECT_TRUE(found);
    EXPECT_NE(r.summary().find("3 rows"), std::string::npos) << r.summary();
}

TEST(Study, IdsStayStableAndModelsAreShared) {
    Study study;
    const int a = study.add(alflexBranch(study, false));
    const int b = study.add(alflexBranch(study, false));
    EXPECT_NE(a, b);
    EXPECT_EQ(study.find(a)->system, study.find(b)->system);  // one model load
    EXPECT_EQ(study.models().size(), 1u);
    EXPECT_EQ(study.result(a).status, ResultStatus::Queued);
    EXPECT_TRUE(study.remove(a));
    EXPECT_EQ(study.find(a), nullptr);
    const int c = study.add(alflexBranch(study, false));
    EXPECT_GT(c, b);  // never reused
    EXPECT_EQ(study.ids(), (std::vector<int>{b, c}));
    Provenance p{b, 1, -1, 0, "HB"};
    EXPECT_EQ(p.describe(), "started from HB 1 of branch 2 of computation " + std::to_string(b));
    EXPECT_THROW(study.result(a), std::out_of_range);
}

}  // namespace
