#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "spinscape/core/Error.h"
#include "spinscape/core/models/ModelRegistry.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"

namespace spinscape::core {
namespace {

TEST(ModelRegistry, ListsTheBuiltInModels) {
    const auto models = listModels();
    auto find = [&](const std::string& n) -> const ModelInfo* {
        for (const auto& m : models)
            if (m.name == n) return &m;
        return nullptr;
    };
    for (const char* n : {"alflex", "f111a", "fold", "cusp", "butterfly", "hopf", "pitchfork"})
        EXPECT_NE(find(n), nullptr) << n;
    ASSERT_NE(find("alflex"), nullptr);
    EXPECT_EQ(find("alflex")->formulations.front(), "alflex5");
    ASSERT_NE(find("f111a"), nullptr);
    EXPECT_EQ(find("f111a")->formulations.front(), "wind8");
    EXPECT_EQ(find("fold")->kind, "equations");
}

TEST(ModelRegistry, LoadsByNameWithFormulations) {
    EXPECT_EQ(loadModel("alflex")->stateCount(), 5);
    EXPECT_EQ(loadModel("alflex", "alflex7")->stateCount(), 7);
    EXPECT_EQ(loadModel("f111a")->stateCount(), 8);
    EXPECT_EQ(loadModel("f111a", "body12")->stateCount(), 12);
    EXPECT_EQ(loadModel("f111a", "wind6")->stateCount(), 6);
    auto w5 = loadModel("f111a", "wind5");
    EXPECT_EQ(w5->stateCount(), 5);
    EXPECT_TRUE(w5->parameterIndex("V").has_value());
    EXPECT_EQ(loadModel("fold")->stateCount(), 1);
}

TEST(ModelRegistry, ErrorsNameTheModel) {
    try {
        loadModel("f112");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("f112"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("alflex"), std::string::npos);  // lists candidates
    }
    EXPECT_THROW(loadModel("alflex", "wind8"), InputError);
    EXPECT_THROW(loadModel("fold", "wind8"), InputError);
    EXPECT_THROW(loadModel("/nonexistent/model.json"), InputError);
}

TEST(ModelRegistry, DispatchesUserFilesOnTheirKind) {
    const auto dir = spinscape::testing::scratchFolder("registry_test");
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(std::filesystem::path(SPINSCAPE_RESOURCE_DIR) / "models/alflex/alflex.json",
                               dir / "my_glider.json", std::filesystem::copy_options::overwrite_existing);
    EXPECT_EQ(loadModel((dir / "my_glider.json").string(), "alflex7")->stateCount(), 7);
    std::ofstream(dir / "weird.json") << R"({"kind": "rocket"})";
    try {
        loadModel((dir / "weird.json").string());
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("weird.json"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("rocket"), std::string::npos) << e.what();
    }
    std::filesystem::remove_all(dir);
}

TEST(ModelRegistry, LinearDerivativeAircraftFile) {
    // An aircraft model file whose aerodynamics are linear derivatives (per deg in a deg file).
    const auto dir = spinscape::testing::scratchFolder("linear_test");
    std::filesystem::create_directories(dir);
    std::ifstream in(std::filesystem::path(SPINSCAPE_RESOURCE_DIR) / "models/f111a/f111a.json");
    nlohmann::json j = nlohmann::json::parse(in);
    j["name"] = "linear";
    j["aerodynamics"] = {{"model", "linear-derivatives"},
                         {"coefficients", {{"Cz", {{"0", -0.1}, {"alpha", -0.08}}},
                                           {"Cm", {{"alpha", -0.01}, {"q", -5.0}}},
                                           {"Cl", {{"beta", -0.002}}}}}};
    std::ofstream(dir / "linear.json") << j.dump(2);
    auto sys = loadModel((dir / "linear.json").string());
    EXPECT_EQ(sys->name(), "linear-wind8");
    j["aerodynamics"]["coefficients"]["Cm"]["gamma"] = 1.0;
    std::ofstream(dir / "bad.json") << j.dump(2);
    try {
        loadModel((dir / "bad.json").string());
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/aerodynamics/coefficients/Cm/gamma"), std::string::npos) << e.what();
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace spinscape::core
