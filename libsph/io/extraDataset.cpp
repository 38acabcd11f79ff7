// writeExtraDataset(s): adds or replaces optional datasets of a particle file, copy-on-write
// (copy to "<file>.tmp", modify the copy, rename over), so a failure leaves the original intact.
#include "io/atomicFile.hpp"
#include "io/caseAttributes.hpp"
#include "io/hdf5Access.hpp"
#include "io/particleChecks.hpp"
#include "io/particleFile.hpp"

#include "core/error.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <vector>

namespace sph::io {

namespace {

// A byte copy whose failure names the system's reason (std::filesystem::copy_file reports a
// full disk as "Input/output error").
void copyFile(const std::filesystem::path& from, const std::filesystem::path& to, const std::string& name)
{
    std::ifstream in(from, std::ios::binary);
    if (!in) throw Error(name + ": cannot read it: " + std::strerror(errno));
    errno = 0;
    std::ofstream out(to, std::ios::binary | std::ios::trunc);
    std::vector<char> buffer(1 << 16);
    while (out && in) {
        in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        out.write(buffer.data(), in.gcount());
    }
    out.close();
    if (!out || in.bad())
        throw Error(name + ": cannot copy it to " + to.string() + ": " + (errno != 0 ? std::strerror(errno) : "write failed"));
}

} // namespace

void writeExtraDatasets(const std::filesystem::path& file, const std::vector<ExtraDataset>& datasets)
{
    const std::string fileName = file.string();
    for (const ExtraDataset& d : datasets) {
        checkOptionalFieldName(d.name, fileName);
        if (d.components < 1)
            throw Error(fileName + ": dataset '" + d.name + "' needs at least 1 component, got " +
                        std::to_string(d.components));
    }
    hsize_t n = 0;
    {
        // The particle count comes from the (validated) original, opened read-only.
        const hdf5::File original = hdf5::openForReading(file);
        const std::int64_t dimension = hdf5::readIntegerAttribute(original, "dimension");
        const hdf5::Shape position = hdf5::shapeOf(original, "position");
        if (position.size() != 2 || position[1] != static_cast<hsize_t>(dimension))
            throw Error(fileName + ": dataset 'position' has shape " + hdf5::shapeText(position) +
                        ", expected N x " + std::to_string(dimension));
        n = position[0];
    }
    for (const ExtraDataset& d : datasets) {
        if (d.values.size() != n * static_cast<hsize_t>(d.components))
            throw Error(fileName + ": dataset '" + d.name + "' has " + std::to_string(d.values.size()) +
                        " values, expected " + std::to_string(n) + " x " + std::to_string(d.components));
    }
    writeAtomically(file, [&](const std::filesystem::path& tmp) {
        copyFile(file, tmp, fileName);
        hdf5::File h5 = hdf5::openForUpdate(tmp, fileName);
        for (const ExtraDataset& d : datasets) {
            const auto columns = static_cast<hsize_t>(d.components);
            const hdf5::Shape shape = d.components == 1 && !d.column ? hdf5::Shape{n} : hdf5::Shape{n, columns};
            hdf5::writeDataset(h5, d.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.values.data(), shape);
            if (!d.description.empty()) hdf5::writeDatasetAttribute(h5, d.name, "description", d.description);
        }
        hdf5::close(h5);
    });
}

void writeCaseDescription(const std::filesystem::path& file, const CaseDescription& description)
{
    const std::string fileName = file.string();
    {
        const hdf5::File original = hdf5::openForReading(file);
        const std::int64_t dimension = hdf5::readIntegerAttribute(original, "dimension");
        const double dx = hdf5::readDoubleAttribute(original, "dx");
        if (dimension != description.dimension || dx != description.dx)
            throw Error(fileName + ": a " + std::to_string(dimension) + "D state of dx " + std::to_string(dx) +
                        ", the case description is of a " + std::to_string(description.dimension) + "D case of dx " +
                        std::to_string(description.dx));
    }
    writeAtomically(file, [&](const std::filesystem::path& tmp) {
        copyFile(file, tmp, fileName);
        hdf5::File h5 = hdf5::openForUpdate(tmp, fileName);
        writeCaseAttributes(h5, description);
        hdf5::close(h5);
    });
}

void writeExtraDataset(const std::filesystem::path& file, const std::string& name,
                       const std::vector<double>& values, int components)
{
    writeExtraDatasets(file, {ExtraDataset{name, values, components, false, {}}});
}

} // namespace sph::io
