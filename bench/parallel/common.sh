# shellcheck shell=bash
# Sourced by the scripts of bench/parallel: strict mode, the folders, the applications (SPH_BIN,
# default build/bin), the MPI launcher (MPIEXEC, default mpiexec) and a work folder removed at exit.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[1]}")" && pwd)
root=$(cd "$here/../.." && pwd)
bin=${SPH_BIN:-$root/build/bin}
mpirun=${MPIEXEC:-mpiexec}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
