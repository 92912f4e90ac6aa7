#include "launcher/MpiLauncher.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "spinscape/core/io/ResourceDir.h"

#ifndef SPINSCAPE_MPI_FROM_BIN
#error "SPINSCAPE_MPI_FROM_BIN (relative path of spinscape-mpi from bin/) is set by app/CMakeLists.txt"
#endif

namespace spinscape::app {

bool launchedByMpi() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
        if (std::getenv(v)) return true;
    return false;
}

std::filesystem::path mpiProgramPath() {
    return (core::executablePath().parent_path() / SPINSCAPE_MPI_FROM_BIN).lexically_normal();
}

int execMpiProgram(char** argv) {
    const std::filesystem::path program = mpiProgramPath();
    std::error_code ec;
    if (!std::filesystem::exists(program, ec)) {
        // Each rank would otherwise run the whole grid and race to write the same output.
        std::cerr << "spinscape: started under MPI, but this build has no MPI runner (" << program.string()
                  << " is missing; configure with -DSPINSCAPE_MPI=ON, docs/mpi.md)\n";
        return 2;
    }
    execv(program.c_str(), argv);
    std::cerr << "spinscape: cannot start " << program.string() << ": " << std::strerror(errno) << "\n";
    return 3;
}

}  // namespace spinscape::app
