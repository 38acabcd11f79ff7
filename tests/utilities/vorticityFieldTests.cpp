// vorticityField on small cases: dataset shapes, vorticity of a rigid rotation (2 Omega = 4 with
// Omega = 2) in 2D and 3D, walls 0, -time / -latestTime, damaged input, -help.
#include "io/particleFile.hpp"
#include "runTool.hpp"
#include "utilityCase.hpp"

#include <catch2/catch.hpp>
#include <hdf5.h>

#include <cmath>
#include <vector>

namespace fs = std::filesystem;
using sphTest::runTool;

namespace {

std::vector<hsize_t> datasetShape(const fs::path& file, const std::string& name)
{
    const hid_t f = H5Fopen(file.string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(f >= 0);
    const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
    REQUIRE(d >= 0);
    const hid_t s = H5Dget_space(d);
    std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(s)));
    H5Sget_simple_extent_dims(s, dims.data(), nullptr);
    H5Sclose(s);
    H5Dclose(d);
    H5Fclose(f);
    return dims;
}

bool hasDataset(const fs::path& file, const std::string& name)
{
    for (const std::string& d : sph::io::listDatasets(file))
        if (d == name) return true;
    return false;
}

const sphTest::SmallCase rotatingDisc{2, 0.01, "min (-0.3 -0.3); max (0.3 0.3);",
                                      "shape circle; centre (0 0); radius 0.2; velocity (\"-2*y\" \"2*x\");", false,
                                      "(0 0)"};

} // namespace

TEST_CASE("vorticityField: rigid rotation of a 2D disc gives omega_z = 4 (N x 1) and enstrophy 8", "[vorticityField]")
{
    const fs::path c = sphTest::makeCase(rotatingDisc, "vortDisc");
    const auto r = runTool("vorticityField", "-case " + c.string());
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK(r.output.find("Time 0: max |omega| 4 1/s") != std::string::npos);
    const fs::path file = c / "0" / "particles.h5";
    sph::StateInfo info;
    const auto p = sph::io::readParticleFile<2>(file, info);
    CHECK(datasetShape(file, "vorticity") == std::vector<hsize_t>{p.size(), 1});
    CHECK(datasetShape(file, "enstrophy") == std::vector<hsize_t>{p.size()});
    const auto& omega = p.scalarFields.at("vorticity");
    const auto& enstrophy = p.scalarFields.at("enstrophy");
    std::size_t interior = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.position[i].norm() > 0.2 - 4 * 0.01) continue;   // support 2h = 4 dx inside the rim
        ++interior;
        CHECK(omega[i] == Approx(4.0).margin(1e-9));
        CHECK(enstrophy[i] == Approx(8.0).margin(1e-8));
    }
    CHECK(interior > 500);
    // The .vtp is rewritten with the new arrays (and the required ones untouched in the .h5).
    CHECK(sphTest::fileBytes(c / "0" / "particles.vtp").find("Name=\"vorticity\"") != std::string::npos);
    CHECK(sphTest::fileBytes(c / "0" / "particles.vtp").find("Name=\"enstrophy\"") != std::string::npos);
    fs::remove_all(c.parent_path());
}

TEST_CASE("vorticityField: rigid rotation of a 3D sphere gives omega = (0 0 4) (N x 3)", "[vorticityField]")
{
    const sphTest::SmallCase sphere{3, 0.02, "min (-0.2 -0.2 -0.2); max (0.2 0.2 0.2);",
                                    "shape sphere; centre (0 0 0); radius 0.16; velocity (\"-2*y\" \"2*x\" 0);",
                                    false, "(0 0 0)"};
    const fs::path c = sphTest::makeCase(sphere, "vortSphere");
    const auto r = runTool("vorticityField", "-case " + c.string() + " -noVTK");
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    const fs::path file = c / "0" / "particles.h5";
    sph::StateInfo info;
    const auto p = sph::io::readParticleFile<3>(file, info);
    CHECK(datasetShape(file, "vorticity") == std::vector<hsize_t>{p.size(), 3});
    const auto& omega = p.vectorFields.at("vorticity");
    std::size_t interior = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.position[i].norm() > 0.16 - 4 * 0.02) continue;
        ++interior;
        CHECK((omega[i] - sph::Vec<3>(0, 0, 4)).norm() < 1e-9);
    }
    CHECK(interior > 100);
    CHECK(sphTest::fileBytes(c / "0" / "particles.vtp").find("Name=\"vorticity\"") == std::string::npos);   // -noVTK
    fs::remove_all(c.parent_path());
}

TEST_CASE("vorticityField: wall particles get 0 vorticity", "[vorticityField]")
{
    const sphTest::SmallCase tank{2, 0.01, "min (0 0); max (0.2 0.2);",
                                  "shape box; min (0 0); max (0.2 0.1); velocity (\"-2*(y-0.05)\" \"2*(x-0.1)\");",
                                  true, "(0 -9.81)"};
    const fs::path c = sphTest::makeCase(tank, "vortTank");
    const auto r = runTool("vorticityField", "-case " + c.string());
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    sph::StateInfo info;
    const auto p = sph::io::readParticleFile<2>(c / "0" / "particles.h5", info);
    const auto& omega = p.scalarFields.at("vorticity");
    std::size_t walls = 0, far = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] == sph::Kind::wall) {
            ++walls;
            CHECK(omega[i] == 0.0);
        } else if (p.position[i][0] > 0.05 && p.position[i][0] < 0.15 && p.position[i][1] > 0.04 &&
                   p.position[i][1] < 0.06) {
            ++far;   // 4 dx from walls and surface: the rotation is seen exactly
            CHECK(omega[i] == Approx(4.0).margin(1e-9));
        }
    }
    CHECK(walls > 0);
    CHECK(far > 10);
    fs::remove_all(c.parent_path());
}

TEST_CASE("vorticityField: -time and -latestTime act on the selected folders only", "[vorticityField]")
{
    const fs::path c = sphTest::makeCase(rotatingDisc, "vortTime");
    sphTest::copyTimeFolder(c, "0.1");
    sphTest::copyTimeFolder(c, "0.2");
    auto r = runTool("vorticityField", "-case " + c.string() + " -time 0.1");
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK(sphTest::lineCount(r.output) == 1);
    CHECK_FALSE(hasDataset(c / "0" / "particles.h5", "vorticity"));
    CHECK(hasDataset(c / "0.1" / "particles.h5", "vorticity"));
    CHECK_FALSE(hasDataset(c / "0.2" / "particles.h5", "vorticity"));
    r = runTool("vorticityField", "-case " + c.string() + " -latestTime");
    REQUIRE(r.exitCode == 0);
    CHECK(r.output.find("Time 0.2:") != std::string::npos);
    CHECK_FALSE(hasDataset(c / "0" / "particles.h5", "vorticity"));
    CHECK(hasDataset(c / "0.2" / "particles.h5", "vorticity"));
    fs::remove_all(c.parent_path());
}

TEST_CASE("vorticityField: a truncated or missing particles.h5 is one line naming it, nothing is written",
          "[vorticityField]")
{
    const fs::path c = sphTest::makeCase(rotatingDisc, "vortBad");
    sphTest::copyTimeFolder(c, "0.1");
    sphTest::copyTimeFolder(c, "0.2");
    const std::string before0 = sphTest::fileBytes(c / "0" / "particles.h5");
    const std::string bytes = sphTest::fileBytes(c / "0.1" / "particles.h5");
    fs::resize_file(c / "0.1" / "particles.h5", bytes.size() / 2);
    auto r = runTool("vorticityField", "-case " + c.string());
    CHECK(r.exitCode != 0);
    CHECK(sphTest::lineCount(r.output) == 1);
    CHECK(r.output.find("vorticityField: error: ") == 0);
    CHECK(r.output.find((c / "0.1" / "particles.h5").string()) != std::string::npos);
    CHECK(sphTest::fileBytes(c / "0" / "particles.h5") == before0);
    CHECK_FALSE(hasDataset(c / "0.2" / "particles.h5", "vorticity"));

    fs::remove(c / "0.1" / "particles.h5");
    r = runTool("vorticityField", "-case " + c.string());
    CHECK(r.exitCode != 0);
    CHECK(sphTest::lineCount(r.output) == 1);
    CHECK(r.output.find((c / "0.1" / "particles.h5").string()) != std::string::npos);
    CHECK(sphTest::fileBytes(c / "0" / "particles.h5") == before0);
    fs::remove_all(c.parent_path());
}

TEST_CASE("vorticityField -help", "[vorticityField]")
{
    const auto r = runTool("vorticityField", "-help");
    CHECK(r.exitCode == 0);
    CHECK(r.output.find("Usage: vorticityField") != std::string::npos);
    CHECK(r.output.find("-latestTime") != std::string::npos);
    CHECK(r.output.find("0.5 |omega|^2") != std::string::npos);
}

TEST_CASE("vorticityField: walls enter with the solver's ghost velocity (no-slip shears a flow along the floor, "
          "free-slip does not)",
          "[vorticityField]")
{
    // u = (0.1, 0) m/s everywhere in a tank, dx = 0.01 m. The renormalised gradient is linear in
    // u_j - u_i, and the fluid pairs give 0, so omega of the first layer above the floor is
    // proportional to u_wall - U: no-slip ghosts (-u~ = (-0.1, 0)) give omega_z = -du_x/dy < 0.
    // Free-slip ghosts show (0.1, 0) below the floor, so away from the side walls (whose ghosts
    // reverse u_x) every particle has omega = 0. The walls come from the time folder's case
    // description: without system/caseSetupDict the result is the same to the bit.
    const sphTest::SmallCase tank{2, 0.01, "min (0 0); max (0.2 0.2);",
                                  "shape box; min (0 0); max (0.2 0.1); velocity (0.1 0);", true, "(0 -9.81)"};
    const fs::path c = sphTest::makeCase(tank, "vortWallRule");
    auto firstLayer = [&](const std::string& extra) {
        const auto r = runTool("vorticityField", "-case " + c.string() + extra);
        INFO(r.output);
        REQUIRE(r.exitCode == 0);
        sph::StateInfo info;
        const auto p = sph::io::readParticleFile<2>(c / "0" / "particles.h5", info);
        const auto& omega = p.scalarFields.at("vorticity");
        double nearFloor = 0.0, aboveMax = 0.0;
        std::size_t n = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (p.kind[i] != sph::Kind::fluid || p.position[i][0] < 0.05 || p.position[i][0] > 0.15) continue;
            if (p.position[i][1] < 0.01) {
                nearFloor += omega[i];
                ++n;
            } else if (p.position[i][1] > 0.05) {
                aboveMax = std::max(aboveMax, std::abs(omega[i]));   // beyond the floor's reach (2h = 4 dx)
            }
        }
        REQUIRE(n > 5);
        CHECK(aboveMax < 1e-9);
        return nearFloor / static_cast<double>(n);
    };
    const double noSlip = firstLayer("");
    const double freeSlip = firstLayer(" -set wallVelocity=freeSlip");
    fs::rename(c / "system" / "caseSetupDict", c / "system" / "caseSetupDict.off");
    const double withoutSetupDict = firstLayer("");
    INFO("first-layer omega_z: no-slip " << noSlip << ", free-slip " << freeSlip << ", without caseSetupDict "
                                         << withoutSetupDict << " 1/s");
    CHECK(noSlip < -2.0);
    CHECK(withoutSetupDict == noSlip);
    CHECK(std::abs(freeSlip) < 1e-9);
    fs::remove_all(c.parent_path());
}
