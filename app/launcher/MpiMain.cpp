// spinscape-mpi: the numeric commands with the MPI grid runner (docs/mpi.md). Users do not
// call it directly: bin/spinscape execs it with its own argv when mpirun or srun started it.

#include <string>
#include <vector>

#include "launcher/CommandLine.h"

int main(int argc, char** argv) {
    return spinscape::app::runCommand(std::vector<std::string>(argv + 1, argv + argc));
}
