// Bounded work: runs whose estimated steps, rows or cells exceed the limits are refused
// before they start, naming the inputs and the limit; --allow-large (allow_large) lifts
// them. Basin merges refuse empty, short and duplicate chunks.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "TestSystems.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/WorkLimit.h"
#include "spinscape/core/simulation/Basin.h"
#include "spinscape/core/simulation/Simulator.h"

using namespace spinscape::core;
using namespace spinscape::core::test;

namespace {

std::string refusal(const SimulationOptions& o) {
    try {
        checkSimulationWork(o, "--duration", "--dt", "--output-interval");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(WorkLimits, SimulationStepsAndRowsAreBoundedBeforeTheRun) {
    SimulationOptions o;
    EXPECT_EQ(refusal(o), "");  // 10 s at 0.01 s: 1,000 steps
    o.duration = 1e308;
    std::string e = refusal(o);
    EXPECT_NE(e.find("--duration 1e+308 s / --dt 0.01 s"), std::string::npos) << e;
    EXPECT_NE(e.find("exceed the limit of 10000000"), std::string::npos) << e;
    o.duration = 10.0;
    o.integrator.dt = 1e-300;  // t + dt == t: would never end
    EXPECT_NE(refusal(o).find("--dt"), std::string::npos);
    o.integrator.dt = 0.01;
    o.output_interval = 1e-300;
    e = refusal(o);
    EXPECT_NE(e.find("--output-interval"), std::string::npos) << e;
    EXPECT_NE(e.find("history rows"), std::string::npos) << e;
    o.record_history = false;  // no history, no rows
    EXPECT_EQ(refusal(o), "");
    // Just inside and just outside the step limit.
    o = SimulationOptions{};
    o.duration = kSimulationSteps.limit * o.integrator.dt;
    o.record_history = false;
    EXPECT_EQ(refusal(o), "");
    o.duration *= 1.01;
    EXPECT_NE(refusal(o), "");
    o.allow_large = true;
    EXPECT_EQ(refusal(o), "");
    // The simulator itself refuses too (GUI and library users are bounded as well).
    o.allow_large = false;
    EXPECT_THROW(o.validate(), InputError);
}

TEST(WorkLimits, Dp54RefusesMaxStepBelowMinStep) {
    IntegratorOptions i;
    i.kind = IntegratorKind::DormandPrince54;
    i.min_step = 0.1;
    i.max_step = 0.01;
    EXPECT_THROW(i.validate("scenario.json: /integrator"), InputError);
}

TEST(WorkLimits, CheckWorkNamesInputsAndLimit) {
    try {
        checkWork(424013, kChunkFiles, "--chunks 1000x1000", false);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "--chunks 1000x1000: 424013 chunk files exceed the limit of 1024 (--allow-large lifts the limits)");
    }
    EXPECT_NO_THROW(checkWork(424013, kChunkFiles, "--chunks", true));
    EXPECT_THROW(checkWork(std::numeric_limits<double>::quiet_NaN(), kMultiStarts, "--x", false), InputError);
}

BasinJob smallJob() {
    Bistable sys;
    BasinJob job;
    job.model = "bistable";
    job.x0 = sys.defaultState();
    job.parameters = sys.defaultParameters();
    job.x_axis = {"x", -1.5, 1.5, 4};
    job.y_axis = {"y", -1.0, 1.0, 2};
    job.duration = 5.0;
    job.integrator.dt = 0.05;
    return job;
}

TEST(WorkLimits, BasinGridsAndTheirStepsAreBounded) {
    Bistable sys;
    BasinJob job = smallJob();
    EXPECT_NO_THROW(job.validate(sys));
    job.x_axis.count = job.y_axis.count = 100000;  // 1e10 cells
    EXPECT_THROW(job.validate(sys), InputError);
    job = smallJob();
    job.duration = 1e308;
    try {
        job.validate(sys);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("duration 1e+308 s"), std::string::npos) << e.what();
    }
    job.allow_large = true;
    EXPECT_NO_THROW(job.validate(sys));
}

TEST(BasinMerge, ChunksMergeOnceAndResultsAreChecked) {
    Bistable sys;
    const BasinJob job = smallJob();
    const auto chunks = job.split(2, 1);
    ASSERT_EQ(chunks.size(), 2u);
    BasinResult a = runBasin(sys, chunks[0], 1), b = runBasin(sys, chunks[1], 1);
    // Written and read back as files are.
    a = basinResultFromJson(toJson(a, sys), "a.json", sys);
    b = basinResultFromJson(toJson(b, sys), "b.json", sys);
    BasinResult merged = a;
    merged.merge(b);
    EXPECT_EQ(merged.computedCount(), 8u);
    // The same chunk twice is an error, not "12 of 24".
    BasinResult twice = a;
    EXPECT_THROW(twice.merge(a), InputError);
    // Empty labels, short cells, labels out of range: refused with the path.
    auto bad = [&](const std::function<void(nlohmann::json&)>& edit, const std::string& expected) {
        nlohmann::json j = toJson(runBasin(sys, chunks[0], 1), sys);
        edit(j);
        try {
            basinResultFromJson(j, "chunk.json", sys);
            ADD_FAILURE() << "accepted: " << expected;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
        }
    };
    bad([](auto& j) { j["labels"] = nlohmann::json::array(); }, "chunk.json: /labels");
    bad([](auto& j) { j["cells"].erase(j["cells"].size() - 1); }, "chunk.json: /cells");
    bad([](auto& j) { j["cells"][0] = 99; }, "chunk.json: /cells/0");
    bad([](auto& j) { j["cells"][7] = 0; }, "outside the chunk");
}

}  // namespace
