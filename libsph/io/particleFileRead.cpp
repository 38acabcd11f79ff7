// readParticleFile, readParticleFileDimension, listDatasets: particle files back into a
// ParticleSet, with the shape of every dataset checked against the `dimension` attribute.
#include "io/caseAttributes.hpp"
#include "io/hdf5Access.hpp"
#include "io/particleChecks.hpp"
#include "io/particleFile.hpp"

#include "core/error.hpp"

#include <optional>

namespace sph::io {

namespace {

static_assert(sizeof(Vec<2>) == 2 * sizeof(double) && sizeof(Vec<3>) == 3 * sizeof(double));

int dimensionOf(const hdf5::File& h5)
{
    const std::int64_t d = hdf5::readIntegerAttribute(h5, "dimension");
    if (d != 2 && d != 3)
        throw Error(h5.name + ": attribute 'dimension' is " + std::to_string(d) + ", expected 2 or 3");
    return static_cast<int>(d);
}

void checkShape(const hdf5::File& h5, const std::string& dataset, const hdf5::Shape& expected)
{
    const hdf5::Shape shape = hdf5::shapeOf(h5, dataset);
    if (shape != expected)
        throw Error(h5.name + ": dataset '" + dataset + "' has shape " + hdf5::shapeText(shape) +
                    ", expected " + hdf5::shapeText(expected));
}

template <int D> std::vector<Vec<D>> readVectors(const hdf5::File& h5, const std::string& dataset, hdf5::Rows rows)
{
    std::vector<Vec<D>> v(rows.count, Vec<D>::Zero());
    hdf5::readDatasetRows(h5, dataset, H5T_NATIVE_DOUBLE, v.empty() ? nullptr : v.data()->data(), false, rows);
    return v;
}

std::vector<double> readScalars(const hdf5::File& h5, const std::string& dataset, hdf5::Rows rows)
{
    std::vector<double> v(rows.count, 0.0);
    hdf5::readDatasetRows(h5, dataset, H5T_NATIVE_DOUBLE, v.data(), false, rows);
    return v;
}

// Kind is a uint8 enum; anything but fluid (0) and wall (1) is a damaged or foreign file.
void checkKinds(const hdf5::File& h5, const std::vector<Kind>& kinds, hsize_t firstRow)
{
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        const auto k = static_cast<unsigned>(kinds[i]);
        if (k > static_cast<unsigned>(Kind::wall))
            throw Error(h5.name + ": dataset 'kind' has value " + std::to_string(k) + " at row " +
                        std::to_string(firstRow + i) + " (0 fluid, 1 wall)");
    }
}

// Optional numeric datasets of N rows: (N) or (N x 1) is a scalar field, (N x D) a vector
// field; datasets of any other shape or type are left in the file, unread.
template <int D> void readOptionalFields(const hdf5::File& h5, ParticleSet<D>& particles, hsize_t n, hdf5::Rows rows)
{
    for (const std::string& name : hdf5::datasetNames(h5)) {
        if (isRequiredDataset(name)) continue;
        const H5T_class_t cls = hdf5::typeClassOf(h5, name);
        if (cls != H5T_FLOAT && cls != H5T_INTEGER) continue;
        const hdf5::Shape shape = hdf5::shapeOf(h5, name);
        if (shape.empty() || shape[0] != n || shape.size() > 2) continue;
        if (shape.size() == 1 || shape[1] == 1)
            particles.scalarFields[name] = readScalars(h5, name, rows);
        else if (shape[1] == static_cast<hsize_t>(D))
            particles.vectorFields[name] = readVectors<D>(h5, name, rows);
    }
}

} // namespace

int readParticleFileDimension(const std::filesystem::path& file)
{
    const hdf5::File h5 = hdf5::openForReading(file);
    return dimensionOf(h5);
}

ParticleFileHeader readParticleFileHeader(const std::filesystem::path& file)
{
    const hdf5::File h5 = hdf5::openForReading(file);
    ParticleFileHeader header;
    header.dimension = dimensionOf(h5);
    header.time = hdf5::readDoubleAttribute(h5, "time");
    header.dx = hdf5::readDoubleAttribute(h5, "dx");
    header.description = readCaseAttributes(h5, header.dimension, header.dx);
    const hdf5::Shape position = hdf5::shapeOf(h5, "position");
    header.particles = position.empty() ? 0 : position[0];
    return header;
}

namespace {

// The rows of the file (all of them: no `part`), the attributes into `info`.
template <int D>
ParticleSet<D> readRows(const std::filesystem::path& file, StateInfo& info, std::optional<hdf5::Rows> part)
{
    static_assert(D == 2 || D == 3);
    const hdf5::File h5 = hdf5::openForReading(file);
    const int dimension = dimensionOf(h5);
    if (dimension != D)
        throw Error(h5.name + ": particle file of dimension " + std::to_string(dimension) + ", expected " +
                    std::to_string(D));
    StateInfo read;
    read.dimension = dimension;
    read.time = hdf5::readDoubleAttribute(h5, "time");
    read.step = hdf5::readIntegerAttribute(h5, "step");
    read.dx = hdf5::readDoubleAttribute(h5, "dx");
    read.model = hdf5::readStringAttribute(h5, "model");
    read.version = hdf5::readStringAttribute(h5, "version");
    read.description = readCaseAttributes(h5, dimension, read.dx);
    read.hasTankState = hdf5::hasAttribute(h5, "tankDisplacement");
    if (read.hasTankState) {
        read.tankDisplacement = hdf5::readDoubleAttribute(h5, "tankDisplacement");
        read.tankVelocity = hdf5::readDoubleAttribute(h5, "tankVelocity");
        read.tankFluidForce = hdf5::readDoubleAttribute(h5, "tankFluidForce");
    }

    // Check every shape first, so a damaged file fails before anything is read.
    const hdf5::Shape positionShape = hdf5::shapeOf(h5, "position");
    const hsize_t n = positionShape.empty() ? 0 : positionShape[0];
    for (std::string_view dataset : requiredDatasets) {
        const bool vector = dataset == "position" || dataset == "velocity";
        checkShape(h5, std::string(dataset),
                   vector ? hdf5::Shape{n, static_cast<hsize_t>(D)} : hdf5::Shape{n});
    }
    const hdf5::Rows rows = part ? *part : hdf5::Rows{0, n};
    if (rows.first + rows.count > n)
        throw Error(h5.name + ": rows " + std::to_string(rows.first) + " to " + std::to_string(rows.first + rows.count) +
                    " asked of a file of " + std::to_string(n) + " particles");

    ParticleSet<D> particles;
    particles.position = readVectors<D>(h5, "position", rows);
    particles.velocity = readVectors<D>(h5, "velocity", rows);
    particles.density = readScalars(h5, "density", rows);
    particles.pressure = readScalars(h5, "pressure", rows);
    particles.mass = readScalars(h5, "mass", rows);
    particles.kind.assign(rows.count, Kind::fluid);
    hdf5::readDatasetRows(h5, "kind", H5T_NATIVE_UINT8, particles.kind.data(), true, rows);
    checkKinds(h5, particles.kind, rows.first);
    particles.id.assign(rows.count, 0);
    hdf5::readDatasetRows(h5, "id", H5T_NATIVE_INT64, particles.id.data(), true, rows);
    readOptionalFields(h5, particles, n, rows);
    info = read;
    return particles;
}

} // namespace

template <int D> ParticleSet<D> readParticleFile(const std::filesystem::path& file, StateInfo& info)
{
    return readRows<D>(file, info, std::nullopt);
}

template <int D>
ParticleSet<D> readParticleFileRows(const std::filesystem::path& file, StateInfo& info, std::uint64_t first,
                                    std::uint64_t count)
{
    return readRows<D>(file, info, hdf5::Rows{first, count});
}

template ParticleSet<2> readParticleFile<2>(const std::filesystem::path&, StateInfo&);
template ParticleSet<3> readParticleFile<3>(const std::filesystem::path&, StateInfo&);
template ParticleSet<2> readParticleFileRows<2>(const std::filesystem::path&, StateInfo&, std::uint64_t, std::uint64_t);
template ParticleSet<3> readParticleFileRows<3>(const std::filesystem::path&, StateInfo&, std::uint64_t, std::uint64_t);

std::vector<std::string> listDatasets(const std::filesystem::path& file)
{
    const hdf5::File h5 = hdf5::openForReading(file);
    return hdf5::datasetNames(h5);
}

} // namespace sph::io
