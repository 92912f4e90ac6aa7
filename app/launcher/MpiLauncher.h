#pragma once
// Under mpirun or srun, bin/spinscape hands the command to spinscape-mpi (the numeric
// commands with the MPI grid runner, built with SPINSCAPE_MPI), so no other program links
// Open MPI and every other start stays free of its libraries (docs/mpi.md).

#include <filesystem>

namespace spinscape::app {

/// True when an MPI launcher started this process: Open MPI's mpirun, PMIx (srun
/// --mpi=pmix) or PMI/PMI-2 set their own variables.
bool launchedByMpi();

/// <folder of this executable>/SPINSCAPE_MPI_FROM_BIN, e.g. ../libexec/spinscape/spinscape-mpi.
std::filesystem::path mpiProgramPath();

/// Replaces this process by spinscape-mpi with the same argv. Returns only on failure,
/// after a one-line message on stderr, with exit status 2 (no MPI runner in this build) or
/// 3 (it could not be started).
int execMpiProgram(char** argv);

}  // namespace spinscape::app
