#pragma once
// Output files are written to a temporary beside the target and renamed into place, so a
// failure never leaves a half-written file (Standards: "nothing is lost").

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

}  // namespace spinscape::core
