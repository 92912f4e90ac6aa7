#!/usr/bin/env bash
# Configures and builds Spinscape into build/ (or $SPINSCAPE_BUILD_DIR).
# Usage: scripts/build.sh [--core-only] [--sanitize] [--werror] [--no-mpi] [--type Release|Debug|RelWithDebInfo]
# The default build has the MPI runner (SPINSCAPE_MPI); its tests run the grid commands both
# alone and under mpirun. --no-mpi builds without it into build-nompi (the build a machine
# without Open MPI gets); --core-only needs no MPI either way.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${SPINSCAPE_BUILD_DIR:-$here/build}"
type=Release
flags=()
mpi=ON
while [[ $# -gt 0 ]]; do
  case "$1" in
    --core-only) flags+=(-DSPINSCAPE_CORE_ONLY=ON); build_dir="${build_dir}-core" ;;
    # -O1 -g1 keeps the sanitizer build quick to compile and its reports readable; asserts
    # (Eigen's bounds checks among them) stay on.
    --sanitize) flags+=(-DSPINSCAPE_SANITIZE=ON "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1")
                type=RelWithDebInfo; build_dir="${build_dir}-asan" ;;
    --werror) flags+=(-DSPINSCAPE_WERROR=ON) ;;
    --no-mpi) mpi=OFF; build_dir="${build_dir}-nompi" ;;
    --type) type="$2"; shift ;;
    *) echo "build.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S "$here" -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE="$type" -DSPINSCAPE_MPI="$mpi" "${flags[@]}"
cmake --build "$build_dir" -j "$(nproc)"
echo "$build_dir" > "$here/.last-build-dir"
