// MPI-IO property lists (mpiFileAccess.hpp). The parallel HDF5 library's hdf5.h brings mpi.h with
// it (H5_HAVE_PARALLEL); nothing here calls MPI itself.
#include "io/mpiFileAccess.hpp"

#include "core/error.hpp"

namespace sph::io {

Hid collectiveFileAccess()
{
#ifdef H5_HAVE_PARALLEL
    Hid list(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    if (!list.valid() || H5Pset_fapl_mpio(list.get(), MPI_COMM_WORLD, MPI_INFO_NULL) < 0)
        throw Error("parallel HDF5: cannot set up MPI-IO file access");
    // Metadata (the datasets, the attributes) written by all ranks together as well.
    if (H5Pset_coll_metadata_write(list.get(), true) < 0) throw Error("parallel HDF5: cannot set collective metadata");
    return list;
#else
    throw Error("this build has serial HDF5 only: one file from several ranks needs SPH_WITH_MPI");
#endif
}

Hid collectiveTransfer()
{
#ifdef H5_HAVE_PARALLEL
    Hid list(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
    if (!list.valid() || H5Pset_dxpl_mpio(list.get(), H5FD_MPIO_COLLECTIVE) < 0)
        throw Error("parallel HDF5: cannot set up collective transfers");
    return list;
#else
    throw Error("this build has serial HDF5 only: one file from several ranks needs SPH_WITH_MPI");
#endif
}

} // namespace sph::io
