#pragma once
// The MPI side of runGrid (compiled only with SPINSCAPE_MPI): rank 0 coordinates and also
// computes, the other ranks ask it for chunks and send the numbers back (docs/mpi.md).

#include "cli/grid/GridRun.h"

namespace spinscape::app {

bool runGridMpi(const GridTask& task, const GridRunOptions& options);
/// This process's rank in MPI_COMM_WORLD (MPI is started on first use, finalised at exit).
int mpiRank();

}  // namespace spinscape::app
