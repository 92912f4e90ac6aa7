#pragma once
// Scratch files of one test process: ctest runs every test as its own process, several at
// once, so a fixed name under the temp folder is shared by two tests, and one removes what
// the other is writing. Everything lives under <temp>/spinscape-test-<pid>, removed at exit.

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace spinscape::testing {

namespace detail {
struct ProcessScratch {
    pid_t owner = ::getpid();
    std::filesystem::path root = std::filesystem::temp_directory_path() /
                                 ("spinscape-test-" + std::to_string(owner));
    ProcessScratch() { std::filesystem::create_directories(root); }
    ~ProcessScratch() {
        // A forked child that exits normally must not remove its parent's files;
        // SPINSCAPE_KEEP_TEST_FILES=1 keeps them to look at.
        if (::getpid() != owner || std::getenv("SPINSCAPE_KEEP_TEST_FILES")) return;
        std::error_code ignored;
        std::filesystem::remove_all(root, ignored);
    }
};
inline const std::filesystem::path& scratchRoot() {
    static const ProcessScratch scratch;
    return scratch.root;
}
}  // namespace detail

/// A path for a file of this process (removed first if it exists).
inline std::filesystem::path scratchFile(const std::string& name) {
    const std::filesystem::path p = detail::scratchRoot() / name;
    std::filesystem::remove_all(p);
    return p;
}

/// An empty folder of this process (emptied if it exists).
inline std::filesystem::path scratchFolder(const std::string& name) {
    const std::filesystem::path p = scratchFile(name);
    std::filesystem::create_directories(p);
    return p;
}

}  // namespace spinscape::testing
