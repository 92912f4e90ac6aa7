// Outputs: special files are written through and never replaced, symbolic links stay links,
// temporaries have recognisable names and are removed on SIGTERM/SIGINT.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "spinscape/core/Error.h"
#include "spinscape/core/io/AtomicFile.h"
#include "spinscape/core/io/TemporaryRegistry.h"
#include "ScratchFolder.h"

namespace spinscape::core {
namespace {

namespace fs = std::filesystem;

fs::path freshFolder(const std::string& name) {
    return spinscape::testing::scratchFolder("atomic_" + name);
}

std::string contents(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

int entries(const fs::path& d) {
    int n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++n;
    return n;
}

TEST(AtomicFile, DeviceIsWrittenThroughNotReplaced) {
    writeFileAtomically("/dev/null", std::string_view("discarded\n"));
    EXPECT_TRUE(fs::is_character_file("/dev/null"));  // still the device, not a regular file
    EXPECT_NO_THROW(checkWritable("/dev/null"));
}

TEST(AtomicFile, SymbolicLinkStaysALinkAndItsTargetIsReplaced) {
    const fs::path d = freshFolder("link");
    fs::create_directories(d / "real");
    { std::ofstream(d / "real" / "out.csv") << "old\n"; }
    fs::create_symlink(fs::path("real") / "out.csv", d / "link.csv");
    writeFileAtomically(d / "link.csv", std::string_view("new\n"));
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(d / "link.csv")));
    EXPECT_EQ(contents(d / "real" / "out.csv"), "new\n");
    EXPECT_EQ(entries(d / "real"), 1);  // no temporary left beside the target
    fs::remove_all(d);
}

TEST(AtomicFile, FifoWithoutReaderIsRefusedAtOnce) {
    const fs::path d = freshFolder("fifo");
    ASSERT_EQ(::mkfifo((d / "pipe").c_str(), 0600), 0);
    try {
        writeFileAtomically(d / "pipe", std::string_view("x"));
        FAIL() << "a FIFO with no reader must not block or be replaced";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no reader"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::is_fifo(d / "pipe"));
    fs::remove_all(d);
}

TEST(AtomicFile, EmptyNameAndFolderAreRefused) {
    EXPECT_THROW(writeFileAtomically("", std::string_view("x")), InputError);
    EXPECT_THROW(checkWritable(fs::temp_directory_path()), InputError);
}

TEST(AtomicFile, TemporaryNamesAreRecognisable) {
    EXPECT_TRUE(isTemporaryName(".history.csv.spinscape-tmp.1234.0"));
    EXPECT_FALSE(isTemporaryName("history.csv"));
    EXPECT_FALSE(isTemporaryName(".hidden"));
    // While the writer runs, its temporary is registered for the signal handler.
    const fs::path d = freshFolder("names");
    writeFileAtomically(d / "a.csv", [&](std::ostream& out) {
        EXPECT_EQ(registeredTemporaryCount(), 1);
        for (const auto& e : fs::directory_iterator(d)) EXPECT_TRUE(isTemporaryName(e.path().filename().string()));
        out << "1\n";
    });
    EXPECT_EQ(registeredTemporaryCount(), 0);
    EXPECT_EQ(entries(d), 1);
    fs::remove_all(d);
}

// A process killed by SIGTERM or SIGINT while writing leaves no temporary behind.
void expectCleanDeath(int signal) {
    const fs::path d = freshFolder("signal" + std::to_string(signal));
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        std::signal(signal, SIG_DFL);  // as in a foreground process (a background job ignores SIGINT)
        writeFileAtomically(d / "big.csv", [&](std::ostream& out) {
            out << std::string(1 << 20, 'x');
            out.flush();
            ::raise(signal);  // arrives mid-write, as a user's Ctrl-C or kill would
        });
        ::_exit(0);  // not reached: the signal ends the process
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << status;
    EXPECT_EQ(entries(d), 0) << "temporary left after signal " << signal;
    fs::remove_all(d);
}

TEST(AtomicFile, SigtermAndSigintRemoveTheTemporary) {
    expectCleanDeath(SIGTERM);
    expectCleanDeath(SIGINT);
}

}  // namespace
}  // namespace spinscape::core
