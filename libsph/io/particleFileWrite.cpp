// writeParticleFile: a ParticleSet and its StateInfo as an HDF5 particle file, written to
// "<file>.tmp" and renamed (case-format.md, "HDF5 particle file").
#include "io/atomicFile.hpp"
#include "io/caseAttributes.hpp"
#include "io/hdf5Access.hpp"
#include "io/particleChecks.hpp"
#include "io/particleFile.hpp"

#include "core/error.hpp"
#include "sph/version.hpp"

#include <cstring>

namespace sph::io {

namespace {

// std::vector<Vec<D>> is then a contiguous row-major N x D array of doubles.
static_assert(sizeof(Vec<2>) == 2 * sizeof(double) && sizeof(Vec<3>) == 3 * sizeof(double));

template <int D>
void writeVectors(const hdf5::File& file, const std::string& name, const std::vector<Vec<D>>& v)
{
    hdf5::writeDataset(file, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.empty() ? nullptr : v.data()->data(),
                       {v.size(), static_cast<hsize_t>(D)});
}

void writeScalars(const hdf5::File& file, const std::string& name, const std::vector<double>& v)
{
    hdf5::writeDataset(file, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), {v.size()});
}

template <class T> bool sameBits(const std::vector<T>& a, const std::vector<T>& b)
{
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// The file read back before it is published: a write that the disk lost without an error (the
// raw data of a full disk) is found here, and the previous time folder stays the latest.
template <int D>
void verifyWritten(const std::filesystem::path& tmp, const std::string& name, const ParticleSet<D>& particles)
{
    StateInfo info;
    const ParticleSet<D> back = readParticleFile<D>(tmp, info);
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
    checkParticleSet(particles, name);
    if (info.description && (info.description->dimension != D || info.description->dx != info.dx))
        throw Error(name + ": the case description is of a " + std::to_string(info.description->dimension) +
                    "D case of dx " + std::to_string(info.description->dx) + ", the state " + std::to_string(D) +
                    "D of dx " + std::to_string(info.dx));
    writeAtomically(file, [&](const std::filesystem::path& tmp) {
        hdf5::File h5 = hdf5::create(tmp, name);
        // The dimension is the template's: StateInfo::dimension may be a stale default.
        hdf5::writeAttribute(h5, "time", info.time);
        hdf5::writeAttribute(h5, "step", std::int64_t{info.step});
        hdf5::writeAttribute(h5, "dimension", std::int32_t{D});
        hdf5::writeAttribute(h5, "dx", info.dx);
        hdf5::writeAttribute(h5, "model", info.model);
        hdf5::writeAttribute(h5, "version",
                             info.version.empty() ? std::string(toolkitVersion) : info.version);
        if (info.description) writeCaseAttributes(h5, *info.description);
        if (info.hasTankState) {
            hdf5::writeAttribute(h5, "tankDisplacement", info.tankDisplacement);
            hdf5::writeAttribute(h5, "tankVelocity", info.tankVelocity);
            hdf5::writeAttribute(h5, "tankFluidForce", info.tankFluidForce);
        }

        writeVectors<D>(h5, "position", particles.position);
        writeVectors<D>(h5, "velocity", particles.velocity);
        writeScalars(h5, "density", particles.density);
        writeScalars(h5, "pressure", particles.pressure);
        writeScalars(h5, "mass", particles.mass);
        static_assert(sizeof(Kind) == 1);
        hdf5::writeDataset(h5, "kind", H5T_STD_U8LE, H5T_NATIVE_UINT8, particles.kind.data(),
                           {particles.size()});
        hdf5::writeDataset(h5, "id", H5T_STD_I64LE, H5T_NATIVE_INT64, particles.id.data(),
                           {particles.size()});
        for (const auto& [field, values] : particles.scalarFields)
            writeScalars(h5, field, values);
        for (const auto& [field, values] : particles.vectorFields)
            writeVectors<D>(h5, field, values);
        hdf5::close(h5);
        verifyWritten<D>(tmp, name, particles);
    });
}

template void writeParticleFile<2>(const std::filesystem::path&, const ParticleSet<2>&, const StateInfo&);
template void writeParticleFile<3>(const std::filesystem::path&, const ParticleSet<3>&, const StateInfo&);

} // namespace sph::io
