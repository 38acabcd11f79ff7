// One HDF5 file from every rank of a parallel run (docs/parallel.md, "Output"): the property lists
// of the parallel HDF5 library's MPI-IO driver on the job's ranks (MPI_COMM_WORLD, the ranks of
// Communicator::world()). Datasets are written collectively: HDF5 writes checksummed (filtered)
// chunks from several ranks only in collective transfers.
#pragma once
#include "io/hdf5Handle.hpp"

namespace sph::io {

// File access through MPI-IO on every rank of the job; throws sph::Error when unavailable.
[[nodiscard]] Hid collectiveFileAccess();
// A transfer property list of collective reads and writes.
[[nodiscard]] Hid collectiveTransfer();

} // namespace sph::io
