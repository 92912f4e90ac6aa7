#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "spinscape/core/Error.h"
#include "spinscape/core/session/Session.h"
#include "ScratchFolder.h"

namespace spinscape::core {
namespace {

namespace fs = std::filesystem;

fs::path writeTemp(const std::string& name, const std::string& text) {
    const fs::path dir = spinscape::testing::scratchFolder("session-tests");
    fs::create_directories(dir);
    const fs::path path = dir / name;
    std::ofstream(path) << text;
    return path;
}

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

const char* kValid = R"({
  "format": "spinscape-session", "version": 1, "title": "t",
  "figures": [{"id": "fig", "type": "branch-plot", "run": "roll", "x": "delta_a", "y": "p"}],
  "runs": [{"id": "roll", "type": "continuation", "model": "alflex", "free": "delta_a"}],
  "view": {"camera": [1, 2, 3]}
})";

TEST(Session, RoundTripsThroughJsonAndFile) {
    const Session s = parseSession(nlohmann::json::parse(kValid), "valid.json");
    ASSERT_EQ(s.runs.size(), 1u);
    EXPECT_EQ(s.runs[0].spec.at("model"), "alflex");
    EXPECT_EQ(s.figures[0].spec.at("run"), "roll");  // resolved though listed before the run
    const fs::path path = spinscape::testing::scratchFile("session-roundtrip.json");
    saveSession(s, path);
    const Session back = loadSession(path);
    EXPECT_EQ(toJson(back), toJson(s));
    EXPECT_EQ(back.view.at("camera")[2], 3);
}

TEST(Session, MalformedJsonNamesFileLineAndColumn) {
    const fs::path path = writeTemp("broken.json", "{\n  \"format\": \"spinscape-session\",\n  \"version\" 1\n}\n");
    const std::string msg = messageOf([&] { loadSession(path); });
    EXPECT_NE(msg.find("broken.json:3:"), std::string::npos) << msg;
}

TEST(Session, ReferencesAndIdsAreChecked) {
    auto j = nlohmann::json::parse(kValid);
    j["figures"][0]["run"] = "missing";
    std::string msg = messageOf([&] { parseSession(j, "s.json"); });
    EXPECT_NE(msg.find("/figures/0/run"), std::string::npos) << msg;
    EXPECT_NE(msg.find("missing"), std::string::npos) << msg;

    j = nlohmann::json::parse(kValid);
    j["runs"].push_back(j["runs"][0]);
    msg = messageOf([&] { parseSession(j, "s.json"); });
    EXPECT_NE(msg.find("/runs/1/id: duplicate"), std::string::npos) << msg;

    j = nlohmann::json::parse(kValid);
    j["version"] = 7;
    msg = messageOf([&] { parseSession(j, "s.json"); });
    EXPECT_NE(msg.find("/version"), std::string::npos) << msg;
}

TEST(Session, UnknownKeysWarnInsteadOfFailing) {
    auto j = nlohmann::json::parse(kValid);
    j["colour_scheme"] = "dark";
    const Session s = parseSession(j, "s.json");
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_NE(s.warnings[0].find("colour_scheme"), std::string::npos);
}

TEST(Session, FailedSaveKeepsTheOldFile) {
    const fs::path path = writeTemp("keep.json", kValid);
    const Session s = parseSession(nlohmann::json::parse(kValid), "valid.json");
    EXPECT_THROW(saveSession(s, path.parent_path() / "no-such-folder" / "x.json"), InputError);
    EXPECT_NO_THROW(loadSession(path));
    for (const auto& entry : fs::directory_iterator(path.parent_path()))
        EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos);
}

}  // namespace
}  // namespace spinscape::core
