// File > Export study to folder writes the panels' computations as `spinscape run` does:
// the window's export of a branch computed from the Continuation panel and the command's
// run of the exported study.json must give the same cN- files, byte for byte.
#include <gtest/gtest.h>

#include <QStandardPaths>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ProcessRunner.h"
#include "ScratchFolder.h"
#include "SpinscapeTestPaths.h"
#include "StudyWorkstation.h"
#include "gui/StudyController.h"

namespace spinscape {
namespace {

namespace fs = std::filesystem;
using namespace testing;

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(StudyExportComputations, FolderHoldsTheComputationsFilesAsTheRunCommandWritesThem) {
    QStandardPaths::setTestModeEnabled(true);
    const fs::path root = scratchFolder("export-computations");
    StudyWorkstation w(1400, 900);
    auto& window = w.window;
    auto& document = w.document;
    ASSERT_TRUE(setUpContinuation(window, "alflex", "delta_a", "-20", "20"));
    ASSERT_TRUE(setFixed(*window.continuationPanel(), "delta_e", "7"));
    const int id = runAndWait(window);
    ASSERT_GT(id, 0);

    ASSERT_EQ(document.exportStudyFolder(QString::fromStdString((root / "gui").string())), "");
    std::string branches = "c", special = "c";
    branches += std::to_string(id);
    special += std::to_string(id);
    branches += "-branches.csv";
    special += "-special.json";
    const std::vector<std::string> files{branches, special};
    for (const std::string& f : files) ASSERT_TRUE(fs::exists(root / "gui" / f)) << f;
    ASSERT_TRUE(fs::exists(root / "gui" / "study.json"));
    EXPECT_NE(readAll(root / "gui" / special).find("\"HB\""), std::string::npos)
        << "the ALFLEX branch at delta_e = 7 deg has Hopf points";

    const auto r = runProcess({SPINSCAPE_EXE, "run", (root / "gui" / "study.json").string(), "--output-dir",
                               (root / "cli").string(), "--no-figures"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("restored from the study"), std::string::npos) << "the run command computed again:\n" << r.out;
    for (const std::string& f : files)
        EXPECT_EQ(readAll(root / "gui" / f), readAll(root / "cli" / f)) << f;
}

}  // namespace
}  // namespace spinscape
