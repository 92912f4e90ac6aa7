// Input files and numbers as a hostile user writes them: special files, oversized files,
// table paths leaving the model's folder, duplicate JSON keys, numbers cut short or in hex.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "spinscape/core/Error.h"
#include "spinscape/core/io/InputFile.h"
#include "spinscape/core/io/JsonInput.h"
#include "spinscape/core/io/NumberText.h"
#include "ScratchFolder.h"

namespace spinscape::core {
namespace {

namespace fs = std::filesystem;

fs::path freshFolder(const std::string& name) {
    return spinscape::testing::scratchFolder("io_" + name);
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(NumberText, OneDecimalGrammar) {
    for (const char* good : {"12", "-0.5", "+3", "2.5e-3", "1E6", ".5", "-.25", "0", "1e-400"})
        EXPECT_TRUE(parseNumberText(good).has_value()) << good;
    EXPECT_DOUBLE_EQ(*parseNumberText("2.5e-3"), 2.5e-3);
    EXPECT_DOUBLE_EQ(*parseNumberText("-.25"), -0.25);
    // Hex, padding, cut short, non-finite, overflow, words: all refused.
    for (const char* bad : {"0x10", " 5", "5 ", "5.", ".", "", "-", "1e", "1e+", "nan", "inf",
                            "-inf", "1e999", "1,5", "abc", "5abc", "0.5.1", "--1"})
        EXPECT_FALSE(parseNumberText(bad).has_value()) << "'" << bad << "'";
}

TEST(NumberText, ExcerptKeepsMessagesShortAndOnOneLine) {
    const std::string huge(1 << 20, 'x');
    const std::string e = excerpt(huge);
    EXPECT_LT(e.size(), 100u);
    EXPECT_NE(e.find("1048576 characters"), std::string::npos) << e;
    EXPECT_EQ(excerpt("a\nb"), "a?b");
    EXPECT_EQ(excerpt("short"), "short");
}

TEST(InputFile, RefusesDevicesFifosAndFolders) {
    EXPECT_NE(errorOf([] { readInputFile("/dev/zero", "the model file"); }).find("character device"),
              std::string::npos);
    const fs::path d = freshFolder("fifo");
    const fs::path fifo = d / "pipe.json";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    // Would block forever if opened: refused before opening.
    EXPECT_NE(errorOf([&] { readInputFile(fifo, "the model file"); }).find("FIFO"), std::string::npos);
    EXPECT_NE(errorOf([&] { readInputFile(d, "the model file"); }).find("a folder"), std::string::npos);
    EXPECT_NE(errorOf([&] { readInputFile(d / "missing.json", "the model file"); })
                  .find("missing.json: cannot open the model file"),
              std::string::npos);
    fs::remove_all(d);
}

TEST(InputFile, RefusesFilesAboveTheLimitWithoutReadingThem) {
    const fs::path d = freshFolder("big");
    const fs::path big = d / "big.csv";
    { std::ofstream(big) << "x"; }
    fs::resize_file(big, kMaxInputFileBytes + 1);  // sparse: no 64 MiB written
    const std::string e = errorOf([&] { checkInputFile(big, "the table file"); });
    EXPECT_NE(e.find("larger than the limit of 64 MiB"), std::string::npos) << e;
    fs::resize_file(big, 10);
    EXPECT_EQ(readInputFile(big, "the table file").size(), 10u);
    fs::remove_all(d);
}

TEST(InputFile, TablePathsStayInTheModelFolder) {
    const fs::path d = freshFolder("tables");
    fs::create_directories(d / "model" / "tables");
    EXPECT_EQ(modelRelativePath(d / "model", "tables/Cl.csv", "m.json: /t"), (d / "model" / "tables" / "Cl.csv"));
    for (const char* bad : {"../../etc/passwd", "/etc/passwd", "tables/../../x.csv", ""}) {
        const std::string e = errorOf([&] { modelRelativePath(d / "model", bad, "m.json: /aerodynamics/tables/Cl/file"); });
        EXPECT_NE(e.find("m.json: /aerodynamics/tables/Cl/file"), std::string::npos) << bad << ": " << e;
        EXPECT_NE(e.find("outside the model file's folder"), std::string::npos) << bad << ": " << e;
    }
    // A link inside the folder that points out of it leaves it too.
    fs::create_symlink("/etc", d / "model" / "tables" / "out");
    EXPECT_NE(errorOf([&] { modelRelativePath(d / "model", "tables/out/passwd", "m.json"); }).find("outside"),
              std::string::npos);
    allowPathsOutsideModelFolder(true);
    EXPECT_NO_THROW(modelRelativePath(d / "model", "../x.csv", "m.json"));
    allowPathsOutsideModelFolder(false);
    fs::remove_all(d);
}

TEST(JsonInput, DuplicateKeysAreErrorsNamingTheirPointer) {
    EXPECT_EQ(parseJsonText(R"({"a": 1, "b": {"c": [1, {"d": 2}]}})", "f.json")["b"]["c"][1]["d"], 2);
    std::string e = errorOf([] { parseJsonText(R"({"a": 1, "a": 2})", "f.json"); });
    EXPECT_NE(e.find("f.json: /a: duplicate key 'a'"), std::string::npos) << e;
    e = errorOf([] { parseJsonText(R"({"x": [0, {"u": 1}, {"unit": "deg", "v": 1, "unit": "rad"}]})", "m.json"); });
    EXPECT_NE(e.find("m.json: /x/2/unit: duplicate key 'unit'"), std::string::npos) << e;
    // The same key in different objects is fine.
    EXPECT_NO_THROW(parseJsonText(R"({"a": {"k": 1}, "b": {"k": 2}, "c": [{"k": 1}, {"k": 2}]})", "f.json"));
}

TEST(JsonInput, SyntaxErrorsGiveLineAndColumn) {
    const std::string e = errorOf([] { parseJsonText("{\n  \"a\": 1,\n}", "f.json"); });
    EXPECT_NE(e.find("f.json:3:1: malformed JSON"), std::string::npos) << e;
    EXPECT_NE(errorOf([] { parseJsonText("{\"a\": 1e400}", "f.json"); }).find("malformed JSON"), std::string::npos);
    EXPECT_NE(errorOf([] { parseJsonText("{\"a\": [1, 2", "f.json"); }).find("f.json:1:"), std::string::npos);
}

}  // namespace
}  // namespace spinscape::core
