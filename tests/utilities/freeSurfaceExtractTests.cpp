// freeSurfaceExtract on small cases: the contour of a disc (2 pi R) and a sphere (4 pi R^2), the
// flagged particles against the geometric boundary, the files (read back with VTK), the free
// surface of a tank without its wetted walls, -time, damaged input, -help.
#include "io/particleFile.hpp"
#include "runTool.hpp"
#include "utilityCase.hpp"

#include <catch2/catch.hpp>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <numbers>
#include <regex>

namespace fs = std::filesystem;
using sphTest::runTool;

namespace {

vtkSmartPointer<vtkPolyData> readVtp(const fs::path& file)
{
    REQUIRE(fs::exists(file));
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.string().c_str());
    reader->Update();
    vtkSmartPointer<vtkPolyData> poly = reader->GetOutput();
    REQUIRE(poly != nullptr);
    return poly;
}

// The number after `key` in the summary line ("contour length 1.264 m").
double summaryValue(const std::string& output, const std::string& key)
{
    std::smatch m;
    REQUIRE(std::regex_search(output, m, std::regex(key + " ([-0-9.e+]+)")));
    return std::stod(m[1]);
}

// Flagged particles lie within 1.5 dx of the boundary of the shape r < R; all within 0.5 dx are flagged.
template <int D> void checkFlagsAgainstSphere(const fs::path& c, double R, double dx)
{
    sph::StateInfo info;
    const auto p = sph::io::readParticleFile<D>(c / "0" / "particles.h5", info);
    const auto& flag = p.scalarFields.at("freeSurface");
    const auto& normal = p.vectorFields.at("normal");
    std::size_t flagged = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double depth = R - p.position[i].norm();
        if (flag[i] != 0.0) {
            ++flagged;
            CHECK(depth < 1.5 * dx);
            CHECK(normal[i].dot(p.position[i].normalized()) > 0.7);   // outward
        }
        if (depth < 0.5 * dx) CHECK(flag[i] == 1.0);
    }
    CHECK(flagged > 0);
    const auto particles = readVtp(c / "0" / "freeSurfaceParticles.vtp");
    CHECK(static_cast<std::size_t>(particles->GetNumberOfPoints()) == flagged);
    CHECK(particles->GetPointData()->GetArray("normal") != nullptr);
    CHECK(particles->GetPointData()->GetArray("id") != nullptr);
}

const sphTest::SmallCase disc{2, 0.01, "min (-0.3 -0.3); max (0.3 0.3);", "shape circle; centre (0 0); radius 0.2;",
                              false, "(0 0)"};

} // namespace

TEST_CASE("freeSurfaceExtract: the contour of a disc of radius R is 2 pi R long, on the rim", "[freeSurfaceExtract]")
{
    const fs::path c = sphTest::makeCase(disc, "fsDisc");
    const auto r = runTool("freeSurfaceExtract", "-case " + c.string());
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    const double R = 0.2, dx = 0.01;
    const double length = summaryValue(r.output, "contour length");
    CHECK(std::abs(length / (2 * std::numbers::pi * R) - 1.0) < 0.02);
    checkFlagsAgainstSphere<2>(c, R, dx);

    const auto surface = readVtp(c / "0" / "freeSurface.vtp");
    REQUIRE(surface->GetNumberOfPoints() > 100);
    CHECK(surface->GetNumberOfLines() >= 1);
    CHECK(surface->GetLines()->GetNumberOfCells() <= 2);   // joined into a polyline
    double measured = 0.0;
    for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i) {
        double x[3];
        surface->GetPoint(i, x);
        CHECK(std::abs(std::hypot(x[0], x[1]) - R) < 0.5 * dx);
        CHECK(x[2] == 0.0);
    }
    vtkNew<vtkIdList> ids;
    surface->GetLines()->InitTraversal();
    while (surface->GetLines()->GetNextCell(ids)) {
        for (vtkIdType k = 0; k + 1 < ids->GetNumberOfIds(); ++k) {
            double a[3], b[3];
            surface->GetPoint(ids->GetId(k), a);
            surface->GetPoint(ids->GetId(k + 1), b);
            measured += std::hypot(b[0] - a[0], b[1] - a[1]);
        }
    }
    CHECK(measured == Approx(length).epsilon(1e-4));
    CHECK(sphTest::fileBytes(c / "freeSurface.pvd").find("file=\"0/freeSurface.vtp\"") != std::string::npos);
    CHECK(sphTest::fileBytes(c / "freeSurfaceParticles.pvd").find("0/freeSurfaceParticles.vtp") != std::string::npos);
    fs::remove_all(c.parent_path());
}

TEST_CASE("freeSurfaceExtract: the surface of a sphere of radius R has area 4 pi R^2", "[freeSurfaceExtract]")
{
    const sphTest::SmallCase sphere{3, 0.01, "min (-0.15 -0.15 -0.15); max (0.15 0.15 0.15);",
                                    "shape sphere; centre (0 0 0); radius 0.1;", false, "(0 0 0)"};
    const fs::path c = sphTest::makeCase(sphere, "fsSphere");
    const auto r = runTool("freeSurfaceExtract", "-case " + c.string());
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    const double R = 0.1, dx = 0.01;
    CHECK(std::abs(summaryValue(r.output, "contour area") / (4 * std::numbers::pi * R * R) - 1.0) < 0.03);
    checkFlagsAgainstSphere<3>(c, R, dx);
    const auto surface = readVtp(c / "0" / "freeSurface.vtp");
    CHECK(surface->GetNumberOfPolys() > 500);
    for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i) {
        double x[3];
        surface->GetPoint(i, x);
        CHECK(std::abs(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - R) < 0.5 * dx);
    }
    fs::remove_all(c.parent_path());
}

TEST_CASE("freeSurfaceExtract: in a tank the contour is the free surface only, not the wetted walls",
          "[freeSurfaceExtract]")
{
    const sphTest::SmallCase tank{2, 0.005, "min (0 0); max (0.2 0.15);", "shape box; min (0 0); max (0.2 0.1);",
                                  true, "(0 -9.81)"};
    const fs::path c = sphTest::makeCase(tank, "fsTank");
    const auto r = runTool("freeSurfaceExtract", "-case " + c.string());
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    const double dx = 0.005;
    const double length = summaryValue(r.output, "contour length");
    CHECK(length > 0.2 - 3 * dx);
    CHECK(length < 0.2 + dx);
    const auto surface = readVtp(c / "0" / "freeSurface.vtp");
    REQUIRE(surface->GetNumberOfPoints() > 10);
    for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i) {
        double x[3];
        surface->GetPoint(i, x);
        CHECK(std::abs(x[1] - 0.1) < 0.5 * dx);
    }
    // The flags: the top layer is surface; walls never are.
    sph::StateInfo info;
    const auto p = sph::io::readParticleFile<2>(c / "0" / "particles.h5", info);
    const auto& flag = p.scalarFields.at("freeSurface");
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] == sph::Kind::wall) CHECK(flag[i] == 0.0);
        else if (p.position[i][1] > 0.1 - 0.5 * dx) CHECK(flag[i] == 1.0);
        else if (p.position[i][1] < 0.1 - 1.5 * dx) CHECK(flag[i] == 0.0);
    }
    fs::remove_all(c.parent_path());
}

TEST_CASE("freeSurfaceExtract: -time selection, a damaged particles.h5 stops before writing anything",
          "[freeSurfaceExtract]")
{
    const fs::path c = sphTest::makeCase(disc, "fsTime");
    sphTest::copyTimeFolder(c, "0.1");
    sphTest::copyTimeFolder(c, "0.2");
    auto r = runTool("freeSurfaceExtract", "-case " + c.string() + " -time 0.1:0.2");
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK(sphTest::lineCount(r.output) == 2);
    CHECK_FALSE(fs::exists(c / "0" / "freeSurface.vtp"));
    CHECK(fs::exists(c / "0.1" / "freeSurface.vtp"));
    CHECK(fs::exists(c / "0.2" / "freeSurface.vtp"));

    const fs::path bad = c / "0.2" / "particles.h5";
    fs::resize_file(bad, fs::file_size(bad) / 3);
    const std::string before = sphTest::fileBytes(c / "0" / "particles.h5");
    r = runTool("freeSurfaceExtract", "-case " + c.string());
    CHECK(r.exitCode != 0);
    CHECK(sphTest::lineCount(r.output) == 1);
    CHECK(r.output.find("freeSurfaceExtract: error: " + bad.string()) == 0);
    CHECK_FALSE(fs::exists(c / "0" / "freeSurface.vtp"));
    CHECK(sphTest::fileBytes(c / "0" / "particles.h5") == before);
    fs::remove_all(c.parent_path());
}

TEST_CASE("freeSurfaceExtract -help", "[freeSurfaceExtract]")
{
    const auto r = runTool("freeSurfaceExtract", "-help");
    CHECK(r.exitCode == 0);
    CHECK(r.output.find("Usage: freeSurfaceExtract") != std::string::npos);
    CHECK(r.output.find("-time") != std::string::npos);
}
