#pragma once
// Output files are written to a temporary beside the target and renamed into place, so a
// failure never leaves a half-written file (Standards: "nothing is lost"). What is already
// at the path is respected: a symbolic link stays a link (its target is replaced), a device
// or FIFO (/dev/stdout, /dev/null, a pipe) is written through, never replaced by a file.
// Temporaries are named ".NAME.spinscape-tmp.PID.N" and removed on SIGINT and SIGTERM too.

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string_view>

namespace spinscape::core {

/// Calls write(stream) on a temporary file in path's folder, then renames it to path.
/// Throws InputError naming the path when the folder is not writable or writing fails;
/// the temporary is removed and an existing file at path is left untouched.
void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write);

/// Same, for a ready buffer of bytes.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

/// Throws InputError unless a file could be created at path (folder exists and is writable).
/// Lets a command fail before a long computation rather than after it.
void checkWritable(const std::filesystem::path& path);

/// True for a name writeFileAtomically gives its temporaries (".x.csv.spinscape-tmp.12.3"),
/// so stale ones left by a killed process (SIGKILL) can be found and removed.
bool isTemporaryName(const std::string& filename);

}  // namespace spinscape::core
