// Scenario/schedule files: display units, channels and events, and errors that name the
// file and the JSON path.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "TestSystems.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/simulation/ScenarioFile.h"
#include "SpinscapeTestPaths.h"

using namespace spinscape::core;
using namespace spinscape::core::test;
using nlohmann::json;

namespace {
/// beta' = delta_a, p' = 0 with degree display units, to check the conversions.
class AngleSystem : public DynamicalSystem {
public:
    AngleSystem() {
        states_ = {Variable{"beta", "rad", "deg", kDegPerRad}, Variable{"p", "rad/s", "deg/s", kDegPerRad}};
        parameters_ = {Variable{"delta_a", "rad", "deg", kDegPerRad, 0.0, -0.5, 0.5},
                       Variable{"delta_r", "rad", "deg", kDegPerRad}};
    }
    std::string name() const override { return "angles"; }
    void evaluate(ConstVectorRef, ConstVectorRef p, VectorRef f) const override {
        f[0] = p[0];
        f[1] = 0.0;
    }
};

std::string errorOf(const json& doc, const DynamicalSystem& sys) {
    try {
        const ScenarioFile s = parseScenario(doc, "s.json");
        buildSchedule(s, sys);
        EventOptions e;
        applyEvents(s, sys, e);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(ScenarioFile, ConvertsDisplayUnitsAndBuildsChannels) {
    AngleSystem sys;
    const json doc = json::parse(R"({
      "format": "spinscape-scenario", "version": 1, "duration": 12, "output_interval": 0.5,
      "integrator": {"method": "dp54", "rtol": 1e-8},
      "controls": {
        "delta_a": {"inputs": [{"type": "step", "time": 1, "amplitude": 2}],
                    "feedback": [{"of": "p", "gain": 0.5}],
                    "limits": {"min": -10, "max": 10, "rate": 40}},
        "delta_r": {"base": 3, "inputs": [{"type": "ramp", "start": 0, "end": 4, "change": 8}]}
      },
      "events": {"departure": {"start_time": 2}, "heading_change": false,
                 "thresholds": [{"of": "beta", "abs": true, "above": 30, "stop": true}]}
    })");
    const ScenarioFile s = parseScenario(doc, "s.json");
    EXPECT_EQ(*s.duration, 12.0);
    EXPECT_EQ(s.integrator->kind, IntegratorKind::DormandPrince54);
    const ControlSchedule sched = buildSchedule(s, sys);
    ASSERT_EQ(sched.channels.size(), 2u);
    const ControlChannel& a = sched.channels[0];
    EXPECT_EQ(a.parameter, "delta_a");
    EXPECT_NEAR(a.command.value(2.0), 2.0 / kDegPerRad, 1e-15);
    EXPECT_NEAR(a.feedback[0].gain, 0.5, 1e-15);  // deg per deg/s = rad per rad/s
    EXPECT_NEAR(a.max, 10.0 / kDegPerRad, 1e-15);
    EXPECT_NEAR(a.rate_limit, 40.0 / kDegPerRad, 1e-15);
    EXPECT_TRUE(a.hasActuator());
    const ControlChannel& r = sched.channels[1];
    EXPECT_FALSE(r.base_is_initial);
    EXPECT_NEAR(r.base, 3.0 / kDegPerRad, 1e-15);
    EXPECT_NEAR(r.command.value(2.0), 4.0 / kDegPerRad, 1e-15);  // 8 deg over 4 s, half way
    EventOptions e;
    applyEvents(s, sys, e);
    EXPECT_TRUE(e.beta_derivatives.enabled);
    EXPECT_EQ(e.beta_derivatives.start_time, 2.0);
    EXPECT_EQ(e.heading_change, 0.0);
    ASSERT_EQ(e.thresholds.size(), 1u);
    EXPECT_NEAR(e.thresholds[0].limit, 30.0 / kDegPerRad, 1e-15);
}

TEST(ScenarioFile, ErrorsNameTheFileAndThePath) {
    AngleSystem sys;
    auto expectError = [&](const char* text, const std::string& fragment) {
        const std::string message = errorOf(json::parse(text), sys);
        EXPECT_NE(message.find(fragment), std::string::npos) << "got: " << message;
    };
    expectError(R"({"controls": {"delta_a": {"inputs": [{"type": "stpe"}]}}})",
                "s.json: /controls/delta_a/inputs/0/type: unknown input type 'stpe'");
    expectError(R"({"controls": {"delta_q": {}}})", "s.json: /controls/delta_q: unknown parameter");
    expectError(R"({"controls": {"delta_a": {"inputs": [{"type": "step", "time": 1}]}}})",
                "s.json: /controls/delta_a/inputs/0: missing key 'amplitude'");
    expectError(R"({"controls": {"delta_a": {"inputs": [{"type": "sine", "period": 0, "amplitude": 1}]}}})",
                "s.json: /controls/delta_a/inputs/0/period: must be > 0 s");
    expectError(R"({"controls": {"delta_a": {"inputs": [{"type": "table", "points": [[0, 1], [0, 2]]}]}}})",
                "/controls/delta_a/inputs/0/points/1: x values must increase strictly");
    expectError(R"({"duraton": 5})", "s.json: /duraton: unknown key 'duraton'");
    expectError(R"({"duration": "long"})", "s.json: /duration: expected a number");
    expectError(R"({"integrator": {"method": "euler"}})", "s.json: /integrator/method:");
    expectError(R"({"events": {"thresholds": [{"of": "beta", "above": 1, "below": 2}]}})",
                "s.json: /events/thresholds/0: give exactly one of above or below");
    expectError(R"({"controls": {"delta_a": {"limits": {"min": 5, "max": 1}}}})",
                "s.json: /controls/delta_a/limits: min > max");
}

TEST(ScenarioFile, MissingOrMalformedFileIsAnInputError) {
    EXPECT_THROW(readScenarioFile("/nonexistent/scenario.json"), InputError);
    const std::string bad = std::string(SPINSCAPE_BINARY_DIR) + "/bad-scenario.json";
    { std::ofstream(bad) << "{ \"duration\": 5,, }"; }
    try {
        readScenarioFile(bad);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("bad-scenario.json:1:17: malformed JSON"), std::string::npos) << e.what();
    }
}

TEST(ScenarioFile, ShippedScenariosParse) {
    for (const char* name : {"alflex_roll_jump", "alflex_reversed_roll", "alflex_aileron_ramp_fold",
                             "f111a_pullup_departure", "f111a_pullup_tv50", "f111a_pullup_tv100",
                             "f111a_spin_recovery"}) {
        const std::string path = std::string(SPINSCAPE_RESOURCE_DIR) + "/scenarios/" + name + ".json";
        EXPECT_NO_THROW(readScenarioFile(path)) << path;
    }
}
