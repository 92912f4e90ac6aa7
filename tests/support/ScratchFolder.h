#pragma once
// Scratch files of one test process: ctest runs every test as its own process, several at
// once, so a fixed name under the temp folder is shared by two tests, and one removes what
// the other is writing. Everything lives under <temp>/spinscape-test-<pid>, removed at exit.

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace spinscape::testing {

namespace detail {
struct ProcessScratch {
    std::filesystem::path root = std::filesystem::temp_directory_path() /
                                 ("spinscape-test-" + std::to_string(::getpid()));
    ProcessScratch() { std::filesystem::create_directories(root); }
    ~ProcessScratch() {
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
