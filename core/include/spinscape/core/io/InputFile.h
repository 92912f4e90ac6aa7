#pragma once
// Reading the files a user names (models, tables, scenarios, sessions, state and result
// files): only regular files, only up to a documented size, so /dev/zero, a FIFO or a
// 10 GB file fails at once with a message instead of blocking or eating memory. Table
// paths of a model file stay inside the model's folder unless the user allows otherwise.

#include <cstdint>
#include <filesystem>
#include <string>

namespace spinscape::core {

/// Largest input file read [bytes]: 64 MiB (the F-111A tables are 40 kB; docs/model-format.md).
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{64} << 20;

/// Throws InputError "<path>: cannot open <what> (missing or unreadable)", "<path>: not a
/// regular file (...)" or "<path>: ... larger than the 64 MiB limit" unless path is a
/// readable regular file within the limit (symbolic links are followed).
void checkInputFile(const std::filesystem::path& path, const std::string& what);

/// The whole file, after checkInputFile; reading stops at the limit even if the file grows.
std::string readInputFile(const std::filesystem::path& path, const std::string& what);

/// folder / relative for a file a model file names (a table CSV). Absolute paths and paths
/// leaving folder ("../../etc/passwd") throw InputError naming `where`, unless
/// allowPathsOutsideModelFolder(true) was called (the command line's --allow-outside-paths).
std::filesystem::path modelRelativePath(const std::filesystem::path& folder,
                                        const std::string& relative, const std::string& where);
void allowPathsOutsideModelFolder(bool allow);

}  // namespace spinscape::core
