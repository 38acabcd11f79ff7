// HDF5 particle files: exact round trip in 2D and 3D, the on-disk layout as seen through the
// HDF5 C API (types, shapes, attributes), atomic write, listDatasets.
#include "io/atomicFile.hpp"
#include "io/particleFile.hpp"
#include "ioTestSupport.hpp"

#include "sph/version.hpp"

#include <catch2/catch.hpp>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

using namespace sph;
using namespace sph::io;
using namespace sph::io::test;

namespace {

template <int D> void checkRoundTrip(const std::string& folder, std::size_t n)
{
    const auto dir = scratchDir(folder);
    const auto file = dir / "particles.h5";
    const ParticleSet<D> written = sampleParticles<D>(n);
    StateInfo info;
    info.time = 0.1 + 0.2; // not exactly 0.3
    info.step = 1234567890123LL;
    info.dx = 1.0 / 3.0;
    info.model = "wcsph-delta";
    info.version = "sphFoam test";
    writeParticleFile(file, written, info);
    CHECK_FALSE(hasTemporaries(dir));

    REQUIRE(readParticleFileDimension(file) == D);
    StateInfo back;
    const ParticleSet<D> read = readParticleFile<D>(file, back);
    REQUIRE(read.size() == n);
    CHECK(bitwiseEqual(read.position, written.position));
    CHECK(bitwiseEqual(read.velocity, written.velocity));
    CHECK(bitwiseEqual(read.density, written.density));
    CHECK(bitwiseEqual(read.pressure, written.pressure));
    CHECK(bitwiseEqual(read.mass, written.mass));
    CHECK(bitwiseEqual(read.kind, written.kind));
    CHECK(bitwiseEqual(read.id, written.id));
    REQUIRE(read.scalarFields.size() == 2);
    REQUIRE(read.vectorFields.size() == 1);
    CHECK(bitwiseEqual(read.scalarFields.at("freeSurface"), written.scalarFields.at("freeSurface")));
    CHECK(bitwiseEqual(read.scalarFields.at("eddyViscosity"), written.scalarFields.at("eddyViscosity")));
    CHECK(bitwiseEqual(read.vectorFields.at("normal"), written.vectorFields.at("normal")));

    CHECK(bitwiseEqual(back.time, info.time));
    CHECK(back.step == info.step);
    CHECK(back.dimension == D);
    CHECK(bitwiseEqual(back.dx, info.dx));
    CHECK(back.model == info.model);
    CHECK(back.version == info.version);
}

} // namespace

TEST_CASE("particle file round trip is exact in 2D", "[io][hdf5]")
{
    checkRoundTrip<2>("roundTrip2", 37);
}

TEST_CASE("particle file round trip is exact in 3D", "[io][hdf5]")
{
    checkRoundTrip<3>("roundTrip3", 41);
}

TEST_CASE("particle file with no particles round-trips", "[io][hdf5]")
{
    const auto file = scratchDir("empty") / "particles.h5";
    ParticleSet<2> none;
    none.scalarFields["freeSurface"];
    writeParticleFile(file, none, StateInfo{});
    StateInfo info;
    const auto read = readParticleFile<2>(file, info);
    CHECK(read.size() == 0);
    CHECK(read.scalarFields.count("freeSurface") == 1);
}

TEST_CASE("particle file layout seen through the HDF5 C API", "[io][hdf5]")
{
    const auto file = scratchDir("layout") / "particles.h5";
    StateInfo info;
    info.time = 2.5;
    info.step = 7;
    info.dx = 0.01;
    info.model = "wcsph";
    writeParticleFile(file, sampleParticles<3>(5), info); // version left empty

    const hid_t h5 = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(h5 >= 0);
    const auto shape = [&](const char* name) {
        const hid_t ds = H5Dopen2(h5, name, H5P_DEFAULT);
        const hid_t space = H5Dget_space(ds);
        hsize_t dims[2] = {0, 0};
        const int rank = H5Sget_simple_extent_ndims(space);
        H5Sget_simple_extent_dims(space, dims, nullptr);
        H5Sclose(space);
        H5Dclose(ds);
        return std::vector<hsize_t>(dims, dims + rank);
    };
    const auto typeIs = [&](const char* name, hid_t expected) {
        const hid_t ds = H5Dopen2(h5, name, H5P_DEFAULT);
        const hid_t type = H5Dget_type(ds);
        const bool equal = H5Tequal(type, expected) > 0;
        H5Tclose(type);
        H5Dclose(ds);
        return equal;
    };
    CHECK(shape("position") == std::vector<hsize_t>{5, 3});
    CHECK(shape("velocity") == std::vector<hsize_t>{5, 3});
    CHECK(shape("normal") == std::vector<hsize_t>{5, 3});
    for (const char* name : {"density", "pressure", "mass", "kind", "id", "freeSurface"})
        CHECK(shape(name) == std::vector<hsize_t>{5});
    CHECK(typeIs("position", H5T_IEEE_F64LE));
    CHECK(typeIs("mass", H5T_IEEE_F64LE));
    CHECK(typeIs("kind", H5T_NATIVE_UINT8));
    CHECK(typeIs("id", H5T_STD_I64LE));

    const hid_t dimension = H5Aopen(h5, "dimension", H5P_DEFAULT);
    const hid_t dimensionType = H5Aget_type(dimension);
    CHECK(H5Tequal(dimensionType, H5T_STD_I32LE) > 0);
    int d = 0;
    H5Aread(dimension, H5T_NATIVE_INT, &d);
    CHECK(d == 3);
    H5Tclose(dimensionType);
    H5Aclose(dimension);

    // Strings are fixed-length and null-padded: no global heap for a damaged byte to send a
    // reader into.
    const hid_t version = H5Aopen(h5, "version", H5P_DEFAULT);
    const hid_t fileType = H5Aget_type(version);
    CHECK(H5Tget_class(fileType) == H5T_STRING);
    CHECK(H5Tis_variable_str(fileType) == 0);
    std::string text(H5Tget_size(fileType), '\0');
    REQUIRE(H5Aread(version, fileType, text.data()) >= 0);
    CHECK(std::string(text.c_str()) == toolkitVersion);
    H5Tclose(fileType);
    H5Aclose(version);

    // Every dataset carries HDF5's Fletcher-32 checksum.
    const hid_t position = H5Dopen2(h5, "position", H5P_DEFAULT);
    const hid_t properties = H5Dget_create_plist(position);
    bool fletcher = false;
    for (int k = 0; k < H5Pget_nfilters(properties); ++k) {
        unsigned flags = 0;
        size_t n = 0;
        fletcher = fletcher || H5Pget_filter2(properties, static_cast<unsigned>(k), &flags, &n, nullptr, 0, nullptr,
                                              nullptr) == H5Z_FILTER_FLETCHER32;
    }
    CHECK(fletcher);
    H5Pclose(properties);
    H5Dclose(position);
    H5Fclose(h5);
}

TEST_CASE("writing replaces an existing particle file and leaves no temporary", "[io][hdf5]")
{
    const auto dir = scratchDir("replace");
    const auto file = dir / "particles.h5";
    writeParticleFile(file, sampleParticles<2>(20), StateInfo{});
    std::filesystem::copy_file(file, dir / "particles.h5.tmp"); // as if a run was killed
    writeParticleFile(file, sampleParticles<2>(3, false), StateInfo{});
    CHECK_FALSE(hasTemporaries(dir));
    StateInfo info;
    CHECK(readParticleFile<2>(file, info).size() == 3);
}

TEST_CASE("a temporary is named for its process: a dead writer's is removed, a live one's kept", "[io][hdf5]")
{
    const auto dir = scratchDir("temporaries");
    const auto file = dir / "particles.h5";
    const std::string mine = temporaryPath(file).filename().string();
    CHECK(mine == "particles.h5." + std::to_string(::getpid()) + ".tmp");
    const pid_t child = ::fork();   // a process that has ended: its pid runs nothing
    if (child == 0) ::_exit(0);
    REQUIRE(child > 0);
    ::waitpid(child, nullptr, 0);
    const auto dead = dir / ("particles.h5." + std::to_string(child) + ".tmp");
    const auto live = dir / ("particles.h5." + std::to_string(::getppid()) + ".tmp");   // the test's parent
    const auto other = dir / "particles.h5.vtp.tmp";   // not a temporary of particles.h5
    for (const auto& p : {dead, live, other}) std::ofstream(p) << "x";
    writeParticleFile(file, sampleParticles<2>(3), StateInfo{});
    CHECK_FALSE(std::filesystem::exists(dead));
    CHECK(std::filesystem::exists(live));
    CHECK(std::filesystem::exists(other));
    CHECK_FALSE(std::filesystem::exists(temporaryPath(file)));
}

TEST_CASE("inconsistent particle sets are refused and leave the old file", "[io][hdf5]")
{
    const auto dir = scratchDir("inconsistent");
    const auto file = dir / "particles.h5";
    writeParticleFile(file, sampleParticles<2>(4), StateInfo{});
    auto bad = sampleParticles<2>(4);
    bad.pressure.pop_back();
    CHECK_THROWS_WITH(writeParticleFile(file, bad, StateInfo{}),
                      Catch::Contains("field 'pressure' has 3 entries, expected 4") &&
                          Catch::Contains(file.string()));
    auto clash = sampleParticles<2>(4);
    clash.scalarFields["mass"] = std::vector<double>(4, 1.0);
    CHECK_THROWS_WITH(writeParticleFile(file, clash, StateInfo{}),
                      Catch::Contains("'mass' is a required dataset"));
    CHECK_FALSE(hasTemporaries(dir));
    StateInfo info;
    CHECK(readParticleFile<2>(file, info).scalarFields.size() == 2);
}

TEST_CASE("listDatasets gives every dataset, sorted", "[io][hdf5]")
{
    const auto file = scratchDir("list") / "particles.h5";
    writeParticleFile(file, sampleParticles<2>(6), StateInfo{});
    CHECK(listDatasets(file) == std::vector<std::string>{"density", "eddyViscosity", "freeSurface", "id",
                                                         "kind", "mass", "normal", "position", "pressure",
                                                         "velocity"});
}
