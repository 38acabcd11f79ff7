// Checked access to HDF5 files for the particle-file code: open/create, datasets and root
// attributes, each failure an sph::Error naming the file and the dataset or attribute.
#pragma once
#include "io/hdf5Handle.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sph::io::hdf5 {

// An open file and the name used in messages (the target, also when `id` is a temporary).
struct File {
    Hid id;
    std::string name;
};

using Shape = std::vector<hsize_t>;

// Throws sph::Error("<name>: <what> (<innermost HDF5 message>)").
[[noreturn]] void fail(const std::string& name, const std::string& what);

// Checks the file exists and is HDF5 (H5Fis_hdf5) before opening it.
[[nodiscard]] File openForReading(const std::filesystem::path& path);
[[nodiscard]] File openForUpdate(const std::filesystem::path& path, const std::string& name);
[[nodiscard]] File create(const std::filesystem::path& path, const std::string& name);
// The same with a file-access property list (io/mpiFileAccess.hpp: one file from every rank).
[[nodiscard]] File create(const std::filesystem::path& path, const std::string& name, hid_t fileAccess);
// Closes (and so flushes) the file; throws when HDF5 reports a failure.
void close(File& file);

[[nodiscard]] bool hasDataset(const File& file, const std::string& dataset);
// Throws "missing dataset 'x'" when absent.
[[nodiscard]] Shape shapeOf(const File& file, const std::string& dataset);
[[nodiscard]] H5T_class_t typeClassOf(const File& file, const std::string& dataset);
// "10 x 3", "10", "scalar".
[[nodiscard]] std::string shapeText(const Shape& shape);
// Sorted names of the datasets in the root group.
[[nodiscard]] std::vector<std::string> datasetNames(const File& file);

// Creates `dataset` (fileType, shape) and writes `data` (memType). An existing dataset of the
// same shape and type is overwritten in place; any other is unlinked and recreated.
void writeDataset(const File& file, const std::string& dataset, hid_t fileType, hid_t memType,
                  const void* data, const Shape& shape);
// Reads the whole dataset, converted to memType; `out` must hold all its elements. The file
// type must be an integer (integerOnly) or an integer/float type.
void readDataset(const File& file, const std::string& dataset, hid_t memType, void* out, bool integerOnly);

// Rows [first, first + count) along a dataset's first axis.
struct Rows {
    hsize_t first = 0;
    hsize_t count = 0;
};
// Creates `dataset` (fileType, shape; chunked and checksummed as writeDataset does) in a file that
// does not hold it, and writes `rows` of it from `data` (rows.count rows, row-major) with the
// transfer property list `transfer`. In a file every rank opened together each rank calls it with
// the same dataset, types and shape, each with its own rows (none: count 0), and a collective list.
void writeDatasetRows(const File& file, const std::string& dataset, hid_t fileType, hid_t memType,
                      const void* data, const Shape& shape, Rows rows, hid_t transfer);
// Reads `rows` of the dataset (all its columns), converted to memType, into `out`.
void readDatasetRows(const File& file, const std::string& dataset, hid_t memType, void* out, bool integerOnly,
                     Rows rows);
void deleteDataset(const File& file, const std::string& dataset);

void writeAttribute(const File& file, const std::string& attribute, double value);
void writeAttribute(const File& file, const std::string& attribute, std::int64_t value);
void writeAttribute(const File& file, const std::string& attribute, std::int32_t value);
void writeAttribute(const File& file, const std::string& attribute, const std::string& value);
// One-dimensional numeric array attributes (the case description's domain, periodic axes, faces).
void writeAttribute(const File& file, const std::string& attribute, const std::vector<double>& values);
void writeAttribute(const File& file, const std::string& attribute, const std::vector<std::int32_t>& values);
// A variable-length string attribute on a dataset (replaced when present).
void writeDatasetAttribute(const File& file, const std::string& dataset, const std::string& attribute,
                           const std::string& value);

[[nodiscard]] bool hasAttribute(const File& file, const std::string& attribute);
// Readers throw "missing attribute 'x'" or a type error.
[[nodiscard]] double readDoubleAttribute(const File& file, const std::string& attribute);
[[nodiscard]] std::int64_t readIntegerAttribute(const File& file, const std::string& attribute);
[[nodiscard]] std::string readStringAttribute(const File& file, const std::string& attribute);
// A numeric array attribute of exactly `count` values (a scalar when count is 1).
[[nodiscard]] std::vector<double> readDoubleArrayAttribute(const File& file, const std::string& attribute,
                                                           std::size_t count);

} // namespace sph::io::hdf5
