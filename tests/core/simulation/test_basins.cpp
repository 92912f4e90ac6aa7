// Attractor classification and basins of attraction against known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "TestSystems.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/simulation/Basin.h"

using namespace spinscape::core;
using namespace spinscape::core::test;

namespace {
/// Root of x - x^3 + u = 0 by Newton from a guess.
double root(double u, double x) {
    for (int k = 0; k < 50; ++k) x -= (x - x * x * x + u) / (1.0 - 3.0 * x * x);
    return x;
}
Vector point(double x, double y) {
    Vector v(2);
    v << x, y;
    return v;
}
BasinJob bistableJob(double u) {
    Bistable sys;
    BasinJob job;
    job.model = "bistable";
    job.x0 = sys.defaultState();
    job.parameters = sys.defaultParameters();
    job.parameters[0] = u;
    job.x_axis = {"x", -1.5, 1.5, 31};
    job.y_axis = {"y", -1.0, 1.0, 5};
    job.duration = 20.0;
    job.integrator.dt = 0.02;
    job.output_interval = 0.1;
    job.classifier.equilibria = {{"left", point(root(u, -1.2), 0.0)},
                                 {"right", point(root(u, 1.2), 0.0)}};
    job.classifier.distance_tol = 1e-3;
    return job;
}
}  // namespace

TEST(Classifier, RecognisesALimitCycleAndItsPeriod) {
    HopfCycle sys;
    ControlledSystem rhs(sys, sys.defaultParameters(), {});
    SimulationOptions o;
    o.duration = 60.0;
    o.output_interval = 0.02;
    const auto run = Simulator(rhs, o).run(sys.defaultState());
    ClassifierOptions c;
    c.equilibria = {{"origin", point(0.0, 0.0)}};
    const Classification k = classifyRun(rhs, run, c);
    EXPECT_EQ(k.kind, AttractorKind::LimitCycle);
    EXPECT_NEAR(k.period, 2.0 * 3.14159265358979, 0.05);
}

TEST(Classifier, ALightlyDampedApproachIsCaughtByTheConvergenceTest) {
    // Hopf normal form below onset (mu = -0.02): a stable focus decaying as exp(-0.02 t), so
    // after 30 s from r = 1 the run is still ~0.5 away and circling (no recurrence either).
    HopfCycle sys;
    Vector p(1);
    p << -0.02;
    ControlledSystem rhs(sys, p, {});
    SimulationOptions o;
    o.duration = 30.0;
    o.output_interval = 0.05;
    const auto run = Simulator(rhs, o).run(point(1.0, 0.0));
    ClassifierOptions c;
    c.equilibria = {{"origin", point(0.0, 0.0)}};
    c.distance_tol = 0.01;
    c.newton_convergence_test = false;
    EXPECT_EQ(classifyRun(rhs, run, c).kind, AttractorKind::Unsettled);
    c.newton_convergence_test = true;
    const Classification k = classifyRun(rhs, run, c);
    EXPECT_EQ(k.kind, AttractorKind::KnownEquilibrium);
    EXPECT_EQ(k.label, "origin");
    EXPECT_TRUE(k.converging);
    EXPECT_LT(k.attractor.norm(), 1e-8);
    // Above onset the focus repels: a run leaving it is never "converging" to it.
    p << 0.05;
    ControlledSystem away(sys, p, {});
    const auto leaving = Simulator(away, o).run(point(0.01, 0.0));
    const Classification l = classifyRun(away, leaving, c);
    EXPECT_FALSE(l.converging);
    EXPECT_NE(l.kind, AttractorKind::KnownEquilibrium);
}

TEST(Classifier, KnownOtherAndNonFinite) {
    Bistable sys;
    ControlledSystem rhs(sys, sys.defaultParameters(), {});
    SimulationOptions o;
    o.duration = 30.0;
    ClassifierOptions c;
    c.equilibria = {{"right", point(1.0, 0.0)}};
    c.distance_tol = 1e-3;
    auto k = classifyRun(rhs, Simulator(rhs, o).run(point(0.3, 0.5)), c);
    EXPECT_EQ(k.kind, AttractorKind::KnownEquilibrium);
    EXPECT_EQ(k.label, "right");
    k = classifyRun(rhs, Simulator(rhs, o).run(point(-0.3, 0.5)), c);
    EXPECT_EQ(k.kind, AttractorKind::OtherEquilibrium);  // x = -1 was not listed
    BlowUp blow;
    ControlledSystem brhs(blow, blow.defaultParameters(), {});
    k = classifyRun(brhs, Simulator(brhs, o).run(blow.defaultState()), c);
    EXPECT_EQ(k.kind, AttractorKind::NonFinite);
}

TEST(Basin, BoundaryIsTheSaddleStableManifold) {
    // x' = x - x^3 + u, y' = -y: the basin boundary is the line x = x_s, x_s the middle root.
    for (double u : {0.0, 0.2}) {
        Bistable sys;
        const BasinJob job = bistableJob(u);
        const BasinResult r = runBasin(sys, job, 2);
        ASSERT_EQ(r.computedCount(), 31u * 5u);
        const double xs = root(u, 0.0);
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 31; ++i) {
                const double x = job.x_axis.node(i);
                const std::string& label = r.labels[r.cell(i, j).label];
                if (x < xs - 1e-9) {
                    EXPECT_EQ(label, "left") << "x = " << x << " u = " << u;
                } else if (x > xs + 1e-9) {
                    EXPECT_EQ(label, "right") << "x = " << x << " u = " << u;
                }
            }
        // The boundary lies between the last "left" node and the first "right" node.
        int last_left = -1;
        for (int i = 0; i < 31; ++i)
            if (r.labels[r.cell(i, 2).label] == "left") last_left = i;
        EXPECT_LE(job.x_axis.node(last_left), xs);
        EXPECT_GE(job.x_axis.node(last_left + 1), xs);
    }
}

TEST(Basin, ChunksRunSeparatelyMergeToTheWholeGrid) {
    Bistable sys;
    const BasinJob job = bistableJob(0.2);
    const BasinResult whole = runBasin(sys, job, 2);
    const auto chunks = job.split(3, 2);
    ASSERT_EQ(chunks.size(), 6u);
    BasinResult merged = runBasin(sys, chunks[0], 1);
    for (size_t k = 1; k < chunks.size(); ++k) {
        // Each chunk goes through JSON, as it would to another machine.
        const BasinJob remote = basinJobFromJson(toJson(chunks[k], sys), "chunk.json", sys);
        merged.merge(runBasin(sys, remote, 1));
    }
    ASSERT_EQ(merged.computedCount(), whole.computedCount());
    for (size_t k = 0; k < whole.cells.size(); ++k)
        EXPECT_EQ(merged.cells[k].label, whole.cells[k].label) << k;
}

TEST(Basin, CancelStopsAndProgressCounts) {
    Bistable sys;
    const BasinJob job = bistableJob(0.0);
    std::atomic<bool> cancel{false};
    size_t last = 0;
    const BasinResult r = runBasin(sys, job, 2, [&](size_t done, size_t total) {
        last = done;
        EXPECT_EQ(total, 155u);
        if (done >= 20) cancel = true;
    }, &cancel);
    EXPECT_TRUE(r.cancelled);
    EXPECT_LT(r.computedCount(), 155u);
    EXPECT_GE(last, 20u);
}

TEST(Basin, BadJobsAreInputErrors) {
    Bistable sys;
    BasinJob job = bistableJob(0.0);
    job.x_axis.name = "zeta";
    EXPECT_THROW(runBasin(sys, job, 1), InputError);
    nlohmann::json j = toJson(bistableJob(0.0), sys);
    j["x_axis"]["cuont"] = 3;
    try {
        basinJobFromJson(j, "job.json", sys);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("job.json: /x_axis/cuont: unknown key"),
                  std::string::npos) << e.what();
    }
}
