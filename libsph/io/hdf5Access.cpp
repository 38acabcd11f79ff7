// Checked HDF5 access (files, datasets, root attributes) behind the particle-file code.
#include "io/hdf5Access.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <system_error>

namespace sph::io::hdf5 {

namespace {

// HDF5 prints its error stack to stderr by default; we report through sph::Error instead.
// Before the library starts: no clean-up at exit. HDF5 1.10 crashes in it (H5F__close_cb) when
// a file failed to close, e.g. on a full disk, which would turn one clear error line into a
// segmentation fault; every file is closed explicitly, so the clean-up has nothing to save.
void silenceErrorStack()
{
    static const bool once = [] {
        H5dont_atexit();
        return true;
    }();
    (void)once;
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

herr_t innermostMessage(unsigned n, const H5E_error2_t* error, void* data) noexcept
{
    if (n != 0 || error->desc == nullptr) return 0;
    // One line: HDF5's write-failure text carries ctime()'s newline.
    std::string& out = *static_cast<std::string*>(data);
    out.clear();
    for (const char* c = error->desc; *c != '\0'; ++c) {
        if (*c == '\n' || *c == '\r') {
            if (!out.empty() && out.back() != ' ') out += ' ';
        } else {
            out += *c;
        }
    }
    return 0;
}

// The most specific message of the current error stack ("truncated file: eof = ...").
std::string hdf5Reason()
{
    std::string reason;
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermostMessage, &reason);
    return reason;
}

herr_t collectDataset(hid_t group, const char* name, const H5L_info_t*, void* data) noexcept
{
    const Hid object(H5Oopen(group, name, H5P_DEFAULT), H5Oclose);
    if (!object.valid()) return 0; // dangling soft link
    try {
        if (H5Iget_type(object.get()) == H5I_DATASET)
            static_cast<std::vector<std::string>*>(data)->push_back(name);
    } catch (...) {
        return -1;
    }
    return 0;
}

Hid openDataset(const File& file, const std::string& dataset)
{
    if (!hasDataset(file, dataset)) fail(file.name, "missing dataset '" + dataset + "'");
    Hid id(H5Dopen2(file.id.get(), dataset.c_str(), H5P_DEFAULT), H5Dclose);
    if (!id.valid()) fail(file.name, "cannot open dataset '" + dataset + "'");
    return id;
}

Hid openAttribute(const File& file, const std::string& attribute)
{
    const htri_t exists = H5Aexists(file.id.get(), attribute.c_str());
    if (exists < 0) fail(file.name, "cannot look up attribute '" + attribute + "'");
    if (exists == 0) fail(file.name, "missing attribute '" + attribute + "' (not a particle file?)");
    Hid id(H5Aopen(file.id.get(), attribute.c_str(), H5P_DEFAULT), H5Aclose);
    if (!id.valid()) fail(file.name, "cannot open attribute '" + attribute + "'");
    return id;
}

// Reads a numeric scalar attribute converted to memType.
void readScalarAttribute(const File& file, const std::string& attribute, hid_t memType, void* out)
{
    const Hid id = openAttribute(file, attribute);
    const Hid type(H5Aget_type(id.get()), H5Tclose);
    const Hid space(H5Aget_space(id.get()), H5Sclose);
    const H5T_class_t cls = H5Tget_class(type.get());
    if ((cls != H5T_INTEGER && cls != H5T_FLOAT) || H5Sget_simple_extent_npoints(space.get()) != 1)
        fail(file.name, "attribute '" + attribute + "' is not a number");
    if (H5Aread(id.get(), memType, out) < 0) fail(file.name, "cannot read attribute '" + attribute + "'");
}

void writeAttributeOfShape(const File& file, const std::string& attribute, hid_t fileType, hid_t memType,
                           const void* value, const Hid& space)
{
    if (H5Aexists(file.id.get(), attribute.c_str()) > 0) H5Adelete(file.id.get(), attribute.c_str());
    const Hid id(
        H5Acreate2(file.id.get(), attribute.c_str(), fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose);
    if (!id.valid() || H5Awrite(id.get(), memType, value) < 0)
        fail(file.name, "cannot write attribute '" + attribute + "'");
}

// The type of a string attribute: fixed length and null-padded, so the value lives in the
// attribute itself, not in a global heap that a damaged byte can send a reader into without end.
Hid fixedStringType(const std::string& value)
{
    Hid type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), std::max<std::size_t>(1, value.size()));
    H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
    return type;
}

void writeScalarAttribute(const File& file, const std::string& attribute, hid_t fileType, hid_t memType,
                          const void* value)
{
    writeAttributeOfShape(file, attribute, fileType, memType, value, Hid(H5Screate(H5S_SCALAR), H5Sclose));
}

void writeArrayAttribute(const File& file, const std::string& attribute, hid_t fileType, hid_t memType,
                         const void* values, std::size_t count)
{
    const hsize_t n = count;
    writeAttributeOfShape(file, attribute, fileType, memType, values, Hid(H5Screate_simple(1, &n, nullptr), H5Sclose));
}

} // namespace

void fail(const std::string& name, const std::string& what)
{
    const std::string reason = hdf5Reason();
    throw Error(name + ": " + what + (reason.empty() ? "" : " (" + reason + ")"));
}

File openForReading(const std::filesystem::path& path)
{
    silenceErrorStack();
    const std::string name = path.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw Error(name + ": no such particle file");
    const htri_t isHdf5 = H5Fis_hdf5(name.c_str());
    if (isHdf5 < 0) fail(name, "cannot read file");
    if (isHdf5 == 0) throw Error(name + ": not an HDF5 file");
    File file{Hid(H5Fopen(name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose), name};
    if (!file.id.valid()) fail(name, "cannot open HDF5 file (truncated or damaged?)");
    return file;
}

File openForUpdate(const std::filesystem::path& path, const std::string& name)
{
    silenceErrorStack();
    File file{Hid(H5Fopen(path.string().c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose), name};
    if (!file.id.valid()) fail(name, "cannot open HDF5 file " + path.string() + " for writing");
    return file;
}

File create(const std::filesystem::path& path, const std::string& name) { return create(path, name, H5P_DEFAULT); }

File create(const std::filesystem::path& path, const std::string& name, hid_t fileAccess)
{
    silenceErrorStack();
    File file{Hid(H5Fcreate(path.string().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fileAccess), H5Fclose), name};
    if (!file.id.valid()) fail(name, "cannot create HDF5 file " + path.string());
    return file;
}

void close(File& file)
{
    if (!file.id.close()) fail(file.name, "cannot close (flush) HDF5 file");
}

bool hasDataset(const File& file, const std::string& dataset)
{
    if (dataset.empty() || dataset.find('/') != std::string::npos) return false;
    const htri_t link = H5Lexists(file.id.get(), dataset.c_str(), H5P_DEFAULT);
    if (link <= 0) return false;
    const Hid object(H5Oopen(file.id.get(), dataset.c_str(), H5P_DEFAULT), H5Oclose);
    return object.valid() && H5Iget_type(object.get()) == H5I_DATASET;
}

Shape shapeOf(const File& file, const std::string& dataset)
{
    const Hid id = openDataset(file, dataset);
    const Hid space(H5Dget_space(id.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 0) fail(file.name, "cannot read the shape of dataset '" + dataset + "'");
    Shape shape(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(space.get(), shape.data(), nullptr);
    return shape;
}

H5T_class_t typeClassOf(const File& file, const std::string& dataset)
{
    const Hid id = openDataset(file, dataset);
    const Hid type(H5Dget_type(id.get()), H5Tclose);
    return H5Tget_class(type.get());
}

std::string shapeText(const Shape& shape)
{
    if (shape.empty()) return "scalar";
    std::string text;
    for (std::size_t i = 0; i < shape.size(); ++i)
        text += (i ? " x " : "") + std::to_string(shape[i]);
    return text;
}

std::vector<std::string> datasetNames(const File& file)
{
    std::vector<std::string> names;
    hsize_t index = 0;
    if (H5Literate(file.id.get(), H5_INDEX_NAME, H5_ITER_INC, &index, collectDataset, &names) < 0)
        fail(file.name, "cannot list the datasets");
    std::sort(names.begin(), names.end());
    return names;
}

namespace {

bool isEmpty(const Shape& shape)
{
    return std::any_of(shape.begin(), shape.end(), [](hsize_t n) { return n == 0; });
}

Hid createDataset(const File& file, const std::string& dataset, hid_t fileType, const Shape& shape)
{
    const Hid space(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr), H5Sclose);
    // Chunked with HDF5's Fletcher-32 checksum, so that a damaged byte of the data is a read
    // error naming the dataset instead of a wrong number (an empty dataset stays contiguous).
    const Hid properties(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    if (!isEmpty(shape)) {
        Shape chunk = shape;
        const hsize_t rowBytes = H5Tget_size(fileType) * (shape.size() > 1 ? shape[1] : 1);
        chunk[0] = std::min<hsize_t>(shape[0], std::max<hsize_t>(1, (1u << 20) / std::max<hsize_t>(1, rowBytes)));
        if (H5Pset_chunk(properties.get(), static_cast<int>(chunk.size()), chunk.data()) < 0 ||
            H5Pset_fletcher32(properties.get()) < 0)
            fail(file.name, "cannot set the checksum of dataset '" + dataset + "'");
    }
    Hid id(H5Dcreate2(file.id.get(), dataset.c_str(), fileType, space.get(), H5P_DEFAULT, properties.get(),
                      H5P_DEFAULT),
           H5Dclose);
    if (!id.valid()) fail(file.name, "cannot create dataset '" + dataset + "'");
    return id;
}

// The file's rows [first, first + count) and a memory space of as many rows; nothing selected in
// either when count is 0.
struct RowSelection {
    Hid file, memory;
};
RowSelection selectRows(const File& file, const std::string& dataset, const Hid& id, Rows rows)
{
    RowSelection s{Hid(H5Dget_space(id.get()), H5Sclose), Hid()};
    const int rank = H5Sget_simple_extent_ndims(s.file.get());
    Shape shape(static_cast<std::size_t>(std::max(rank, 0)));
    if (rank < 1 || H5Sget_simple_extent_dims(s.file.get(), shape.data(), nullptr) < 0)
        fail(file.name, "cannot read the shape of dataset '" + dataset + "'");
    if (rows.first + rows.count > shape[0])
        fail(file.name, "rows " + std::to_string(rows.first) + " + " + std::to_string(rows.count) +
                            " beyond the " + std::to_string(shape[0]) + " rows of dataset '" + dataset + "'");
    Shape block = shape;
    block[0] = std::max<hsize_t>(rows.count, 1);
    s.memory = Hid(H5Screate_simple(rank, block.data(), nullptr), H5Sclose);
    if (rows.count == 0) {
        H5Sselect_none(s.file.get());
        H5Sselect_none(s.memory.get());
        return s;
    }
    Shape start(shape.size(), 0);
    start[0] = rows.first;
    block[0] = rows.count;
    if (H5Sselect_hyperslab(s.file.get(), H5S_SELECT_SET, start.data(), nullptr, block.data(), nullptr) < 0)
        fail(file.name, "cannot select rows of dataset '" + dataset + "'");
    return s;
}

} // namespace

void writeDataset(const File& file, const std::string& dataset, hid_t fileType, hid_t memType,
                  const void* data, const Shape& shape)
{
    Hid id;
    if (hasDataset(file, dataset)) {
        id = openDataset(file, dataset);
        const Hid type(H5Dget_type(id.get()), H5Tclose);
        // In place only when nothing would be converted (a float32 dataset is recreated).
        if (shapeOf(file, dataset) != shape || H5Tequal(type.get(), fileType) <= 0) {
            id.close();
            deleteDataset(file, dataset);
        }
    }
    if (!id.valid()) id = createDataset(file, dataset, fileType, shape);
    if (!isEmpty(shape) && H5Dwrite(id.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
        fail(file.name, "cannot write dataset '" + dataset + "'");
}

void writeDatasetRows(const File& file, const std::string& dataset, hid_t fileType, hid_t memType,
                      const void* data, const Shape& shape, Rows rows, hid_t transfer)
{
    const Hid id = createDataset(file, dataset, fileType, shape);
    if (isEmpty(shape)) return;
    const RowSelection s = selectRows(file, dataset, id, rows);
    static const double nothing = 0.0;   // a rank without rows still takes part
    if (H5Dwrite(id.get(), memType, s.memory.get(), s.file.get(), transfer, rows.count ? data : &nothing) < 0)
        fail(file.name, "cannot write dataset '" + dataset + "'");
}

void readDatasetRows(const File& file, const std::string& dataset, hid_t memType, void* out, bool integerOnly,
                     Rows rows)
{
    const H5T_class_t cls = typeClassOf(file, dataset);
    if (cls != H5T_INTEGER && (integerOnly || cls != H5T_FLOAT))
        fail(file.name, "dataset '" + dataset + "' is not " + (integerOnly ? "integer" : "numeric"));
    if (rows.count == 0) return;
    const Hid id = openDataset(file, dataset);
    const RowSelection s = selectRows(file, dataset, id, rows);
    if (H5Dread(id.get(), memType, s.memory.get(), s.file.get(), H5P_DEFAULT, out) < 0)
        fail(file.name, "cannot read dataset '" + dataset + "'");
}

void readDataset(const File& file, const std::string& dataset, hid_t memType, void* out, bool integerOnly)
{
    const H5T_class_t cls = typeClassOf(file, dataset);
    if (cls != H5T_INTEGER && (integerOnly || cls != H5T_FLOAT))
        fail(file.name, "dataset '" + dataset + "' is not " + (integerOnly ? "integer" : "numeric"));
    const Hid id = openDataset(file, dataset);
    const Hid space(H5Dget_space(id.get()), H5Sclose);
    if (H5Sget_simple_extent_npoints(space.get()) == 0) return;
    if (H5Dread(id.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0)
        fail(file.name, "cannot read dataset '" + dataset + "'");
}

void deleteDataset(const File& file, const std::string& dataset)
{
    if (H5Ldelete(file.id.get(), dataset.c_str(), H5P_DEFAULT) < 0)
        fail(file.name, "cannot delete dataset '" + dataset + "'");
}

void writeAttribute(const File& file, const std::string& attribute, double value)
{
    writeScalarAttribute(file, attribute, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void writeAttribute(const File& file, const std::string& attribute, std::int64_t value)
{
    writeScalarAttribute(file, attribute, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

void writeAttribute(const File& file, const std::string& attribute, std::int32_t value)
{
    writeScalarAttribute(file, attribute, H5T_STD_I32LE, H5T_NATIVE_INT32, &value);
}

void writeAttribute(const File& file, const std::string& attribute, const std::vector<double>& values)
{
    writeArrayAttribute(file, attribute, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(), values.size());
}

void writeAttribute(const File& file, const std::string& attribute, const std::vector<std::int32_t>& values)
{
    writeArrayAttribute(file, attribute, H5T_STD_I32LE, H5T_NATIVE_INT32, values.data(), values.size());
}

// ASCII character set: h5py reads it as bytes or str, h5dump prints it, and C readers using plain
// H5T_C_S1 can read it (HDF5 has no ASCII <-> UTF-8 conversion path).
void writeAttribute(const File& file, const std::string& attribute, const std::string& value)
{
    const Hid type = fixedStringType(value);
    writeScalarAttribute(file, attribute, type.get(), type.get(), value.c_str());
}

bool hasAttribute(const File& file, const std::string& attribute)
{
    const htri_t exists = H5Aexists(file.id.get(), attribute.c_str());
    if (exists < 0) fail(file.name, "cannot look up attribute '" + attribute + "'");
    return exists > 0;
}

void writeDatasetAttribute(const File& file, const std::string& dataset, const std::string& attribute,
                           const std::string& value)
{
    const Hid object = openDataset(file, dataset);
    if (H5Aexists(object.get(), attribute.c_str()) > 0) H5Adelete(object.get(), attribute.c_str());
    const Hid type = fixedStringType(value);
    const Hid space(H5Screate(H5S_SCALAR), H5Sclose);
    const Hid id(H5Acreate2(object.get(), attribute.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                 H5Aclose);
    if (!id.valid() || H5Awrite(id.get(), type.get(), value.c_str()) < 0)
        fail(file.name, "cannot write attribute '" + attribute + "' of dataset '" + dataset + "'");
}

double readDoubleAttribute(const File& file, const std::string& attribute)
{
    double value = 0.0;
    readScalarAttribute(file, attribute, H5T_NATIVE_DOUBLE, &value);
    return value;
}

std::int64_t readIntegerAttribute(const File& file, const std::string& attribute)
{
    std::int64_t value = 0;
    readScalarAttribute(file, attribute, H5T_NATIVE_INT64, &value);
    return value;
}

std::vector<double> readDoubleArrayAttribute(const File& file, const std::string& attribute, std::size_t count)
{
    const Hid id = openAttribute(file, attribute);
    const Hid type(H5Aget_type(id.get()), H5Tclose);
    const Hid space(H5Aget_space(id.get()), H5Sclose);
    const H5T_class_t cls = H5Tget_class(type.get());
    const hssize_t points = H5Sget_simple_extent_npoints(space.get());
    if ((cls != H5T_INTEGER && cls != H5T_FLOAT) || points != static_cast<hssize_t>(count))
        fail(file.name, "attribute '" + attribute + "' is not " + std::to_string(count) + " number" +
                            (count == 1 ? "" : "s"));
    std::vector<double> values(count);
    if (H5Aread(id.get(), H5T_NATIVE_DOUBLE, values.data()) < 0)
        fail(file.name, "cannot read attribute '" + attribute + "'");
    return values;
}

// Accepts fixed-length and variable-length strings (h5py writes either).
std::string readStringAttribute(const File& file, const std::string& attribute)
{
    const Hid id = openAttribute(file, attribute);
    const Hid fileType(H5Aget_type(id.get()), H5Tclose);
    const Hid space(H5Aget_space(id.get()), H5Sclose);
    if (H5Tget_class(fileType.get()) != H5T_STRING || H5Sget_simple_extent_npoints(space.get()) != 1)
        fail(file.name, "attribute '" + attribute + "' is not a string");
    const Hid memType(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_cset(memType.get(), H5Tget_cset(fileType.get())); // HDF5 converts no ASCII <-> UTF-8
    std::string value;
    if (H5Tis_variable_str(fileType.get()) > 0) {
        H5Tset_size(memType.get(), H5T_VARIABLE);
        char* text = nullptr;
        if (H5Aread(id.get(), memType.get(), &text) < 0)
            fail(file.name, "cannot read attribute '" + attribute + "'");
        if (text != nullptr) value = text;
        H5free_memory(text);
        return value;
    }
    const std::size_t size = H5Tget_size(fileType.get());
    if (size == 0 || size > (1u << 20))
        fail(file.name, "attribute '" + attribute + "' is a string of " + std::to_string(size) + " bytes (damaged?)");
    H5Tset_size(memType.get(), size);
    H5Tset_strpad(memType.get(), H5T_STR_NULLPAD);
    std::string buffer(size, '\0');
    if (H5Aread(id.get(), memType.get(), buffer.data()) < 0)
        fail(file.name, "cannot read attribute '" + attribute + "'");
    value = buffer.c_str();
    if (H5Tget_strpad(fileType.get()) == H5T_STR_SPACEPAD) value.erase(value.find_last_not_of(' ') + 1);
    return value;
}

} // namespace sph::io::hdf5
