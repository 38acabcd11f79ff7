// writeExtraDataset: adding and replacing optional datasets, refusing required ones, and
// never damaging the original file.
#include "io/atomicFile.hpp"
#include "io/particleFile.hpp"
#include "ioTestSupport.hpp"

#include "core/error.hpp"

#include <catch2/catch.hpp>
#include <hdf5.h>

#include <fstream>

using namespace sph;
using namespace sph::io;
using namespace sph::io::test;

namespace {

std::string contents(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

} // namespace

TEST_CASE("writeExtraDataset adds a dataset and keeps the others intact", "[io][hdf5]")
{
    const auto dir = scratchDir("extraAdd");
    const auto file = dir / "particles.h5";
    const auto written = sampleParticles<2>(12);
    StateInfo info;
    info.time = 0.75;
    info.model = "wcsph";
    writeParticleFile(file, written, info);

    std::vector<double> vorticity(12), shifting(24);
    for (std::size_t i = 0; i < vorticity.size(); ++i)
        vorticity[i] = sample(i, 8);
    for (std::size_t i = 0; i < shifting.size(); ++i)
        shifting[i] = sample(i, 9);
    writeExtraDataset(file, "vorticity", vorticity, 1);
    writeExtraDataset(file, "shiftingVelocity", shifting, 2);
    CHECK_FALSE(hasTemporaries(dir));

    StateInfo back;
    const auto read = readParticleFile<2>(file, back);
    CHECK(bitwiseEqual(read.position, written.position));
    CHECK(bitwiseEqual(read.pressure, written.pressure));
    CHECK(bitwiseEqual(read.id, written.id));
    CHECK(bitwiseEqual(read.scalarFields.at("freeSurface"), written.scalarFields.at("freeSurface")));
    CHECK(bitwiseEqual(read.vectorFields.at("normal"), written.vectorFields.at("normal")));
    CHECK(bitwiseEqual(read.scalarFields.at("vorticity"), vorticity));
    REQUIRE(read.vectorFields.count("shiftingVelocity") == 1);
    const auto& s = read.vectorFields.at("shiftingVelocity");
    CHECK(bitwiseEqual(s[5][1], shifting[11]));
    CHECK(back.time == 0.75);
    CHECK(back.model == "wcsph");
    CHECK(listDatasets(file).size() == 12);
}

TEST_CASE("writeExtraDataset replaces a dataset, also with another shape", "[io][hdf5]")
{
    const auto file = scratchDir("extraReplace") / "particles.h5";
    writeParticleFile(file, sampleParticles<3>(4), StateInfo{});
    writeExtraDataset(file, "freeSurface", {1, 1, 1, 1}, 1);           // same shape: in place
    writeExtraDataset(file, "normal", std::vector<double>(4, 2.0), 1); // vector -> scalar
    StateInfo info;
    const auto read = readParticleFile<3>(file, info);
    CHECK(read.scalarFields.at("freeSurface") == std::vector<double>{1, 1, 1, 1});
    CHECK(read.scalarFields.at("normal") == std::vector<double>(4, 2.0));
    CHECK(read.vectorFields.count("normal") == 0);

    // A float32 dataset of the same shape (written by another tool) becomes float64.
    const hid_t h5 = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hsize_t n = 4;
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    H5Dclose(H5Dcreate2(h5, "vorticity", H5T_IEEE_F32LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    H5Sclose(space);
    H5Fclose(h5);
    const std::vector<double> third(4, 1.0 / 3.0);
    writeExtraDataset(file, "vorticity", third, 1);
    CHECK(bitwiseEqual(readParticleFile<3>(file, info).scalarFields.at("vorticity"), third));
}

TEST_CASE("writeExtraDataset refuses required datasets and bad sizes, leaving the file", "[io][hdf5]")
{
    const auto dir = scratchDir("extraRefuse");
    const auto file = dir / "particles.h5";
    writeParticleFile(file, sampleParticles<2>(5), StateInfo{});
    const std::string before = contents(file);

    CHECK_THROWS_MATCHES(
        writeExtraDataset(file, "pressure", std::vector<double>(5, 0.0), 1), Error,
        Catch::Message(file.string() + ": 'pressure' is a required dataset, not an optional field"));
    CHECK_THROWS_WITH(writeExtraDataset(file, "position", std::vector<double>(10, 0.0), 2),
                      Catch::Contains("required dataset"));
    CHECK_THROWS_WITH(writeExtraDataset(file, "vorticity", std::vector<double>(4, 0.0), 1),
                      Catch::Contains("dataset 'vorticity' has 4 values, expected 5 x 1"));
    CHECK_THROWS_WITH(writeExtraDataset(file, "a/b", std::vector<double>(5, 0.0), 1),
                      Catch::Contains("invalid field name 'a/b'"));
    CHECK_THROWS_WITH(writeExtraDataset(file, "x", {}, 0), Catch::Contains("at least 1 component"));
    CHECK_THROWS_WITH(writeExtraDataset(dir / "none.h5", "x", {}, 1), Catch::Contains("none.h5: no such"));
    CHECK((contents(file) == before)); // not decomposed: binary
    CHECK_FALSE(hasTemporaries(dir));

    // A failure after the checks (here: the temporary cannot be made) leaves the file too.
    std::filesystem::create_directories(sph::io::temporaryPath(file) / "keep");
    CHECK_THROWS_WITH(writeExtraDataset(file, "vorticity", std::vector<double>(5, 0.0), 1),
                      Catch::StartsWith(file.string() + ": "));
    CHECK((contents(file) == before)); // not decomposed: binary
}
