#pragma once
// Where Spinscape's data (models, sessions, scenarios, meshes) live: found from the running
// executable, so an installed tree can be moved (relocatable), never from a path compiled in.

#include <filesystem>

namespace spinscape::core {

/// The running program's own file (/proc/self/exe, symlinks resolved); empty if unknown.
std::filesystem::path executablePath();

/// The resources folder: $SPINSCAPE_RESOURCE_DIR when set and not empty; else
/// <prefix>/share/spinscape/resources for the nearest <prefix> up to three folders above
/// the executable (bin/spinscape, libexec/spinscape/spinscape-studio, and the test
/// programs of the build tree, which mirrors the installed layout). Throws InputError
/// naming the places looked at when there is none.
std::filesystem::path resourceDir();

}  // namespace spinscape::core
