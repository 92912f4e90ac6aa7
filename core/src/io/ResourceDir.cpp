#include "spinscape/core/io/ResourceDir.h"

#include <cstdlib>
#include <string>
#include <system_error>

#include "spinscape/core/Error.h"

// Relative to an installation prefix ("share/spinscape/resources"), set by CMake from
// GNUInstallDirs; relative, so the same in every checkout and in every prefix.
#ifndef SPINSCAPE_RESOURCE_SUBDIR
#error "SPINSCAPE_RESOURCE_SUBDIR is set by the top-level CMakeLists.txt"
#endif

namespace spinscape::core {

namespace fs = std::filesystem;

fs::path executablePath() {
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : exe;
}

fs::path resourceDir() {
    const char* env = std::getenv("SPINSCAPE_RESOURCE_DIR");
    if (env && *env) return env;
    const fs::path exe = executablePath();
    fs::path prefix = exe.parent_path();
    for (int up = 0; up < 3 && prefix.has_relative_path(); ++up) {
        prefix = prefix.parent_path();
        const fs::path candidate = prefix / SPINSCAPE_RESOURCE_SUBDIR;
        std::error_code ec;
        if (fs::is_directory(candidate / "models", ec)) return candidate;
    }
    throw InputError("cannot find Spinscape's resources: no " + std::string(SPINSCAPE_RESOURCE_SUBDIR) +
                     " up to three folders above " + exe.string() +
                     " (incomplete installation? SPINSCAPE_RESOURCE_DIR names the folder)");
}

}  // namespace spinscape::core
