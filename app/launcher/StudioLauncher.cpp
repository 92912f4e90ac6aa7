#include "launcher/StudioLauncher.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>

#include "spinscape/core/io/ResourceDir.h"

#ifndef SPINSCAPE_STUDIO_FROM_BIN
#error "SPINSCAPE_STUDIO_FROM_BIN (relative path of spinscape-studio from bin/) is set by app/CMakeLists.txt"
#endif

namespace spinscape::app {

std::filesystem::path studioPath() {
    return (core::executablePath().parent_path() / SPINSCAPE_STUDIO_FROM_BIN).lexically_normal();
}

int execStudio(char** argv) {
    const std::filesystem::path studio = studioPath();
    // argv[0] stays what the user typed, so the studio's messages and Qt's name match it.
    execv(studio.c_str(), argv);
    std::cerr << "spinscape: cannot start the workstation program " << studio.string() << ": "
              << std::strerror(errno) << " (incomplete installation?)\n";
    return 3;
}

}  // namespace spinscape::app
