#pragma once
// Temporaries that a SIGINT or SIGTERM must not orphan: while a TemporaryFile lives, its
// path is in a fixed table that the signal handler unlinks (async-signal-safe) before the
// process ends with the signal's default action.

#include <filesystem>

namespace spinscape::core {

class TemporaryFile {
public:
    /// Registers path (installs the SIGINT/SIGTERM handlers once, where they are default).
    explicit TemporaryFile(std::filesystem::path path);
    ~TemporaryFile();
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
    int slot_ = -1;  ///< -1: the table was full (the file is then only removed on errors)
};

/// Paths registered now (for tests).
int registeredTemporaryCount();

}  // namespace spinscape::core
