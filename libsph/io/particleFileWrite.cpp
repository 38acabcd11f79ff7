// writeParticleFile: a ParticleSet and its StateInfo as an HDF5 particle file, written to
// "<file>.<pid>.tmp" and renamed (case-format.md, "HDF5 particle file"); the same file from every
// rank of a parallel run, each writing its rows of the id order (writeParticleFileCollective).
#include "io/atomicFile.hpp"
#include "io/caseAttributes.hpp"
#include "io/hdf5Access.hpp"
#include "io/mpiFileAccess.hpp"
#include "io/particleChecks.hpp"
#include "io/particleFile.hpp"

#include "core/error.hpp"
#include "parallel/rankErrors.hpp"
#include "sph/version.hpp"

#include <cstring>

namespace sph::io {

namespace {

// std::vector<Vec<D>> is then a contiguous row-major N x D array of doubles.
static_assert(sizeof(Vec<2>) == 2 * sizeof(double) && sizeof(Vec<3>) == 3 * sizeof(double));

// The datasets' rows [rows.first, + rows.count) of `total`, from `particles` (rows.count of them),
// with the transfer list `transfer` (collective in a file of every rank).
struct Part {
    hdf5::Rows rows;
    hsize_t total = 0;
    hid_t transfer = H5P_DEFAULT;
};

template <int D>
void writeVectors(const hdf5::File& file, const std::string& name, const std::vector<Vec<D>>& v, const Part& part)
{
    hdf5::writeDatasetRows(file, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.empty() ? nullptr : v.data()->data(),
                           {part.total, static_cast<hsize_t>(D)}, part.rows, part.transfer);
}

void writeScalars(const hdf5::File& file, const std::string& name, const std::vector<double>& v, const Part& part)
{
    hdf5::writeDatasetRows(file, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), {part.total}, part.rows,
                           part.transfer);
}

template <class T> bool sameBits(const std::vector<T>& a, const std::vector<T>& b)
{
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

template <int D> void checkWritable(const ParticleSet<D>& particles, const StateInfo& info, const std::string& name)
{
    checkParticleSet(particles, name);
    if (info.description && (info.description->dimension != D || info.description->dx != info.dx))
        throw Error(name + ": the case description is of a " + std::to_string(info.description->dimension) +
                    "D case of dx " + std::to_string(info.description->dx) + ", the state " + std::to_string(D) +
                    "D of dx " + std::to_string(info.dx));
}

// The root attributes and every dataset (the same calls on every rank of a collective file).
template <int D>
void writeContents(const hdf5::File& h5, const ParticleSet<D>& particles, const StateInfo& info, const Part& part)
{
    // The dimension is the template's: StateInfo::dimension may be a stale default.
    hdf5::writeAttribute(h5, "time", info.time);
    hdf5::writeAttribute(h5, "step", std::int64_t{info.step});
    hdf5::writeAttribute(h5, "dimension", std::int32_t{D});
    hdf5::writeAttribute(h5, "dx", info.dx);
    hdf5::writeAttribute(h5, "model", info.model);
    hdf5::writeAttribute(h5, "version", info.version.empty() ? std::string(toolkitVersion) : info.version);
    if (info.description) writeCaseAttributes(h5, *info.description);
    if (info.hasTankState) {
        hdf5::writeAttribute(h5, "tankDisplacement", info.tankDisplacement);
        hdf5::writeAttribute(h5, "tankVelocity", info.tankVelocity);
        hdf5::writeAttribute(h5, "tankFluidForce", info.tankFluidForce);
    }

    writeVectors<D>(h5, "position", particles.position, part);
    writeVectors<D>(h5, "velocity", particles.velocity, part);
    writeScalars(h5, "density", particles.density, part);
    writeScalars(h5, "pressure", particles.pressure, part);
    writeScalars(h5, "mass", particles.mass, part);
    static_assert(sizeof(Kind) == 1);
    hdf5::writeDatasetRows(h5, "kind", H5T_STD_U8LE, H5T_NATIVE_UINT8, particles.kind.data(), {part.total}, part.rows,
                           part.transfer);
    hdf5::writeDatasetRows(h5, "id", H5T_STD_I64LE, H5T_NATIVE_INT64, particles.id.data(), {part.total}, part.rows,
                           part.transfer);
    for (const auto& [field, values] : particles.scalarFields) writeScalars(h5, field, values, part);
    for (const auto& [field, values] : particles.vectorFields) writeVectors<D>(h5, field, values, part);
}

// The file's rows read back before it is published: a write that the disk lost without an error
// (the raw data of a full disk) is found here, and the previous time folder stays the latest.
template <int D>
void verifyWritten(const std::filesystem::path& tmp, const std::string& name, const ParticleSet<D>& particles,
                   std::uint64_t first)
{
    StateInfo info;
    const ParticleSet<D> back = readParticleFileRows<D>(tmp, info, first, particles.size());
    bool same = sameBits(back.position, particles.position) && sameBits(back.velocity, particles.velocity) &&
                sameBits(back.density, particles.density) && sameBits(back.pressure, particles.pressure) &&
                sameBits(back.mass, particles.mass) && sameBits(back.kind, particles.kind) && sameBits(back.id, particles.id);
    for (const auto& [field, values] : particles.scalarFields)
        same = same && back.scalarFields.count(field) && sameBits(back.scalarFields.at(field), values);
    for (const auto& [field, values] : particles.vectorFields)
        same = same && back.vectorFields.count(field) && sameBits(back.vectorFields.at(field), values);
    if (!same) throw Error(name + ": the file read back differs from what was written (disk full or failing?)");
}

} // namespace

template <int D>
void writeParticleFile(const std::filesystem::path& file, const ParticleSet<D>& particles,
                       const StateInfo& info)
{
    static_assert(D == 2 || D == 3);
    const std::string name = file.string();
    checkWritable(particles, info, name);
    writeAtomically(file, [&](const std::filesystem::path& tmp) {
        hdf5::File h5 = hdf5::create(tmp, name);
        writeContents<D>(h5, particles, info, Part{{0, particles.size()}, particles.size(), H5P_DEFAULT});
        hdf5::close(h5);
        verifyWritten<D>(tmp, name, particles, 0);
    });
}

template <int D>
void writeParticleFileCollective(const Communicator& comm, const std::filesystem::path& file,
                                 const ParticleSet<D>& block, const IdBlock& rows, const StateInfo& info)
{
    static_assert(D == 2 || D == 3);
    const std::string name = file.string();
    onEveryRank(comm, [&] {
        checkWritable(block, info, name);
        if (block.size() != rows.count) throw Error(name + ": a block of " + std::to_string(block.size()) +
                                                    " particles for " + std::to_string(rows.count) + " rows");
    });
    std::string tmpName;
    onFirstRank(comm, [&] { tmpName = beginAtomicWrite(file).string(); });
    const std::vector<char> shared = comm.broadcast(std::vector<char>(tmpName.begin(), tmpName.end()), 0);
    const std::filesystem::path tmp(std::string(shared.begin(), shared.end()));
    // Every rank in every HDF5 call: an error is only raised once all of them have left the file.
    std::string failure;
    try {
        // One rank (a build without MPI included): the serial library's access.
        const Hid access = comm.parallel() ? collectiveFileAccess() : Hid();
        const Hid transfer = comm.parallel() ? collectiveTransfer() : Hid();
        hdf5::File h5 = hdf5::create(tmp, name, access.valid() ? access.get() : H5P_DEFAULT);
        writeContents<D>(h5, block, info,
                         Part{{rows.first, rows.count}, rows.total, transfer.valid() ? transfer.get() : H5P_DEFAULT});
        hdf5::close(h5);
    } catch (const std::exception& e) {
        failure = e.what();
    }
    try {
        onEveryRank(comm, [&] {
            if (!failure.empty()) throw Error(failure);
            verifyWritten<D>(tmp, name, block, rows.first);
        });
        onFirstRank(comm, [&] { finishAtomicWrite(file, tmp); });
    } catch (...) {
        if (comm.rank() == 0) discardAtomicWrite(tmp);
        throw;
    }
}

template void writeParticleFile<2>(const std::filesystem::path&, const ParticleSet<2>&, const StateInfo&);
template void writeParticleFile<3>(const std::filesystem::path&, const ParticleSet<3>&, const StateInfo&);
template void writeParticleFileCollective<2>(const Communicator&, const std::filesystem::path&, const ParticleSet<2>&,
                                             const IdBlock&, const StateInfo&);
template void writeParticleFileCollective<3>(const Communicator&, const std::filesystem::path&, const ParticleSet<3>&,
                                             const IdBlock&, const StateInfo&);

} // namespace sph::io
