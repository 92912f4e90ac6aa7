#pragma once
// The numeric `spinscape` hands every command it does not hold (gui, render, run, and no
// command at all) to spinscape-studio, the program that links Qt, VTK and OSMesa. It lies
// at a fixed place relative to bin/spinscape, in the build tree as in an installed prefix.

#include <filesystem>

namespace spinscape::app {

/// <folder of this executable>/SPINSCAPE_STUDIO_FROM_BIN, e.g. ../libexec/spinscape/spinscape-studio.
std::filesystem::path studioPath();

/// Replaces this process by spinscape-studio with the same argv. Returns only on failure,
/// after a one-line message on stderr, with exit status 3.
int execStudio(char** argv);

}  // namespace spinscape::app
