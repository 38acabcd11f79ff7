// .vtp read back with vtkXMLPolyDataReader (points, VERTEX cells, arrays, TimeValue) and the
// .pvd collection checked as text.
#include "io/atomicFile.hpp"
#include "io/timeFolderWriter.hpp"
#include "io/vtkOutput.hpp"
#include "ioTestSupport.hpp"

#include "core/error.hpp"

#include <catch2/catch.hpp>

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkType.h>
#include <vtkXMLPolyDataReader.h>

#include <fstream>
#include <regex>

using namespace sph;
using namespace sph::io;
using namespace sph::io::test;

namespace {

// Equal, or both NaN (the sample values contain NaN).
bool same(double a, double b)
{
    return a == b || (std::isnan(a) && std::isnan(b));
}

template <int D> void checkVtp(const std::string& folder)
{
    const auto dir = scratchDir(folder);
    const auto file = dir / "particles.vtp";
    const std::size_t n = 23;
    const auto p = sampleParticles<D>(n);
    const double time = 0.1 + 0.2;
    writeParticlesVtp(file, p, time);
    CHECK_FALSE(hasTemporaries(dir));
    {
        std::ifstream in(file, std::ios::binary);
        const std::string head((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        CHECK(head.find("compressor=\"vtkZLibDataCompressor\"") != std::string::npos);
        CHECK(head.find("format=\"appended\"") != std::string::npos);
        CHECK(head.find("encoding=\"raw\"") != std::string::npos);
    }

    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    REQUIRE(reader->GetErrorCode() == 0);
    vtkPolyData* poly = reader->GetOutput();
    REQUIRE(poly->GetNumberOfPoints() == static_cast<vtkIdType>(n));
    REQUIRE(poly->GetNumberOfVerts() == static_cast<vtkIdType>(n));
    CHECK(poly->GetNumberOfCells() == static_cast<vtkIdType>(n));
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(n); ++i) {
        CHECK(poly->GetCellType(i) == VTK_VERTEX);
        double x[3];
        poly->GetPoint(i, x);
        for (int c = 0; c < 3; ++c)
            CHECK(same(x[c], c < D ? p.position[i][c] : 0.0));
    }
    vtkPointData* data = poly->GetPointData();
    const auto array = [&](const char* name, int components) {
        vtkDataArray* a = data->GetArray(name);
        INFO("array " << name);
        REQUIRE(a != nullptr);
        CHECK(a->GetNumberOfComponents() == components);
        CHECK(a->GetNumberOfTuples() == static_cast<vtkIdType>(n));
        return a;
    };
    const auto checkScalars = [&](const char* name, const std::vector<double>& values) {
        vtkDataArray* a = array(name, 1);
        for (std::size_t i = 0; i < n; ++i)
            CHECK(same(a->GetComponent(static_cast<vtkIdType>(i), 0), values[i]));
    };
    const auto checkVectors = [&](const char* name, const std::vector<Vec<D>>& values) {
        vtkDataArray* a = array(name, 3);
        for (std::size_t i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c)
                CHECK(same(a->GetComponent(static_cast<vtkIdType>(i), c), c < D ? values[i][c] : 0.0));
    };
    checkVectors("velocity", p.velocity);
    checkVectors("normal", p.vectorFields.at("normal"));
    checkScalars("density", p.density);
    checkScalars("pressure", p.pressure);
    checkScalars("mass", p.mass);
    checkScalars("freeSurface", p.scalarFields.at("freeSurface"));
    checkScalars("eddyViscosity", p.scalarFields.at("eddyViscosity"));

    vtkDataArray* kind = array("kind", 1);
    CHECK(kind->GetDataType() == VTK_UNSIGNED_CHAR);
    vtkDataArray* id = array("id", 1);
    CHECK(id->GetDataType() == VTK_TYPE_INT64);
    for (std::size_t i = 0; i < n; ++i) {
        CHECK(kind->GetComponent(static_cast<vtkIdType>(i), 0) == static_cast<double>(p.kind[i]));
        // Sample ids are about 1e12: exact in a double.
        CHECK(id->GetComponent(static_cast<vtkIdType>(i), 0) == static_cast<double>(p.id[i]));
    }

    vtkDataArray* timeValue = poly->GetFieldData()->GetArray("TimeValue");
    REQUIRE(timeValue != nullptr);
    CHECK(timeValue->GetNumberOfTuples() == 1);
    CHECK(timeValue->GetComponent(0, 0) == time);
}

std::string contents(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

} // namespace

TEST_CASE(".vtp of 2D particles reads back with vtkXMLPolyDataReader", "[io][vtk]")
{
    checkVtp<2>("vtp2");
}

TEST_CASE(".vtp of 3D particles reads back with vtkXMLPolyDataReader", "[io][vtk]")
{
    checkVtp<3>("vtp3");
}

TEST_CASE(".vtp with no particles reads back", "[io][vtk]")
{
    const auto file = scratchDir("vtpEmpty") / "particles.vtp";
    writeParticlesVtp(file, ParticleSet<2>{}, 0.0);
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    CHECK(reader->GetErrorCode() == 0);
    CHECK(reader->GetOutput()->GetNumberOfPoints() == 0);
}

TEST_CASE(".vtp errors name the file and leave no temporary", "[io][vtk]")
{
    const auto dir = scratchDir("vtpErrors");
    const auto missing = dir / "missing" / "particles.vtp";
    CHECK_THROWS_WITH(writeParticlesVtp(missing, sampleParticles<2>(3), 0.0),
                      Catch::StartsWith(missing.string() + ": cannot write, folder") &&
                          Catch::EndsWith("does not exist"));
    CHECK_THROWS_WITH(writePvd(dir / "missing" / "case.pvd", {}), Catch::Contains("does not exist"));
    auto bad = sampleParticles<3>(3);
    bad.id.pop_back();
    CHECK_THROWS_WITH(writeParticlesVtp(dir / "particles.vtp", bad, 0.0),
                      Catch::Contains("field 'id' has 2 entries, expected 3"));
    CHECK_FALSE(hasTemporaries(dir));

    // A directory in the way of the temporary: VTK itself fails, reported in one line.
    const auto blocked = scratchDir("vtpBlocked") / "particles.vtp";
    std::filesystem::create_directories(sph::io::temporaryPath(blocked) / "keep");
    CHECK_THROWS_WITH(writeParticlesVtp(blocked, sampleParticles<2>(3), 0.0),
                      Catch::StartsWith(blocked.string() + ": cannot write VTK file") &&
                          !Catch::Contains("\n"));
    CHECK_FALSE(std::filesystem::exists(blocked));
}

TEST_CASE(".pvd lists the entries in time order with round-trip times", "[io][vtk]")
{
    const auto dir = scratchDir("pvd");
    const auto file = dir / "case.pvd";
    const double third = 1.0 / 3.0;
    writePvd(file, {{0.1, "0.1/particles.vtp"},
                    {0.0, "0/particles.vtp"},
                    {third, "0.333/particles.vtp"},
                    {0.05, "0.05/a&b.vtp"}});
    CHECK_FALSE(hasTemporaries(dir));
    const std::string text = contents(file);
    CHECK(text.rfind("<?xml version=\"1.0\"?>", 0) == 0);
    CHECK(text.find("<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">") !=
          std::string::npos);
    CHECK(text.find("<Collection>") < text.find("<DataSet"));
    CHECK(text.find("</Collection>") < text.find("</VTKFile>"));

    const std::regex dataSet(R"re(<DataSet timestep="([^"]*)" group="" part="0" file="([^"]*)"/>)re");
    std::vector<std::pair<double, std::string>> entries;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), dataSet); it != std::sregex_iterator();
         ++it)
        entries.emplace_back(std::stod((*it)[1].str()), (*it)[2].str());
    REQUIRE(entries.size() == 4);
    CHECK(entries[0] == std::pair<double, std::string>{0.0, "0/particles.vtp"});
    CHECK(entries[1] == std::pair<double, std::string>{0.05, "0.05/a&amp;b.vtp"});
    CHECK(entries[2] == std::pair<double, std::string>{0.1, "0.1/particles.vtp"});
    CHECK(entries[3] == std::pair<double, std::string>{third, "0.333/particles.vtp"});
    CHECK(text.find("timestep=\"0.1\"") != std::string::npos);

    writePvd(file, {});
    CHECK(contents(file).find("<DataSet") == std::string::npos);
}

TEST_CASE("the case's .pvd lists each folder at the time its particles.h5 stores", "[io][vtk]")
{
    const auto dir = scratchDir("pvdStored") / "tank";
    std::filesystem::create_directories(dir);
    const sph::CaseDirectory caseDir(dir);
    StateInfo info;
    for (double t : {0.1, 0.2}) {
        info.time = t;
        writeTimeFolder<2>(caseDir, sampleParticles<2>(3), info, true);
    }
    std::filesystem::copy(dir / "0.1", dir / "0.3");   // named 0.3, stores 0.1
    refreshPvd(caseDir);
    const std::string text = contents(caseDir.pvdFile());
    CHECK(text.find(R"(timestep="0.1" group="" part="0" file="0.3/particles.vtp")") != std::string::npos);
    CHECK(text.find(R"(timestep="0.3")") == std::string::npos);
    CHECK(text.find(R"(timestep="0.2" group="" part="0" file="0.2/particles.vtp")") != std::string::npos);
    CHECK(storedTime(sph::TimeFolder{0.3, "0.3", dir / "0.3"}) == 0.1);
    CHECK(storedTime(sph::TimeFolder{0.4, "0.4", dir / "0.4"}) == 0.4);   // no file: the name's time
}
