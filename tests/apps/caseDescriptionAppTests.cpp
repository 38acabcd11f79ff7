// Time folders that describe their case: caseSetup writes the description into 0/particles.h5,
// sphFoam copies it into every folder it writes, and sphFoam and every utility work on a case
// copied without system/caseSetupDict; a folder without a description is refused with the fix,
// and `caseSetup -upgrade` supplies it. Also sphFoam's machine-readable run summary.
#include "io/particleFile.hpp"
#include "runTool.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <hdf5.h>
#include <regex>

namespace fs = std::filesystem;
using sphTest::copyTutorial;
using sphTest::readText;
using sphTest::runTool;

namespace {

sph::CaseDescription descriptionOf(const fs::path& file)
{
    const sph::io::ParticleFileHeader header = sph::io::readParticleFileHeader(file);
    REQUIRE(header.description.has_value());
    return *header.description;
}

void removeCaseFormat(const fs::path& file)
{
    const hid_t h5 = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(h5 >= 0);
    REQUIRE(H5Adelete(h5, "caseFormat") >= 0);
    REQUIRE(H5Fclose(h5) >= 0);
}

// The heave tutorial at dx = 0.005 (20 x 10 fluid particles), run to 0.02 s with deltaSPH.
fs::path heaveCase(const std::string& tag)
{
    const fs::path c = copyTutorial("heaveSloshing2D", tag);
    const std::string q = "-case '" + c.string() + "'";
    REQUIRE(runTool("caseSetup", q + " -set dx=0.005").exitCode == 0);
    const auto r = runTool("sphFoam", q + " -set endTime=0.02 -set writeInterval=0.01 -set model=deltaSPH");
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    return c;
}

} // namespace

TEST_CASE("caseSetup describes the case in 0/particles.h5 and sphFoam copies it into every time folder",
          "[apps][caseDescription]")
{
    const fs::path c = heaveCase("describe");
    const sph::CaseDescription d = descriptionOf(c / "0/particles.h5");
    CHECK(d.format == sph::CaseDescription::currentFormat);
    CHECK(d.dimension == 2);
    CHECK(d.dx == 0.005);   // the -set value, not the dictionary's
    CHECK(d.hdx == 2.0);
    CHECK(d.domainMin[0] == 0.0);
    CHECK(d.domainMax[0] == 0.1);
    CHECK(d.domainMax[1] == 0.1);
    CHECK(d.periodic == std::array<bool, 3>{false, false, false});
    CHECK(d.wallLayers == 4);   // auto: 2h = 4 dx
    CHECK(d.wallFaces == std::array<bool, 6>{true, true, true, true, false, false});
    // The tank of dE: L = 0.1, W = 1 m in 2D, H = the water depth 0.05.
    CHECK(d.tankLength == Approx(0.1).epsilon(1e-12));
    CHECK(d.tankWidth == 1.0);
    CHECK(d.fluidHeight == Approx(0.05).epsilon(1e-12));
    for (const char* t : {"0.01", "0.02"}) {
        const sph::CaseDescription later = descriptionOf(c / t / "particles.h5");
        CHECK(sph::geometryDifference(later, d).empty());
        CHECK(later.fluidHeight == d.fluidHeight);
    }
    fs::remove_all(c.parent_path());
}

TEST_CASE("a case copied without system/caseSetupDict runs and post-processes with every utility",
          "[apps][caseDescription]")
{
    const fs::path c = heaveCase("noSetupDict");
    fs::remove(c / "system/caseSetupDict");
    const std::string q = "-case '" + c.string() + "'";
    const auto more = runTool("sphFoam", q + " -set endTime=0.03 -set writeInterval=0.01 -set model=deltaSPH");
    INFO(more.output);
    CHECK(more.exitCode == 0);
    CHECK(fs::exists(c / "0.03/particles.h5"));
    for (const char* tool : {"vorticityField", "freeSurfaceExtract", "energyBudget"}) {
        const auto r = runTool(tool, q + (std::string(tool) == "energyBudget" ? " -noPlot" : ""));
        INFO(tool << ": " << r.output);
        CHECK(r.exitCode == 0);
    }
    const std::string budget = readText(c / "postProcessing/energyBudget/0/energyBudget.dat");
    CHECK(budget.find("from 0.03/particles.h5") != std::string::npos);
    fs::remove_all(c.parent_path());
}

TEST_CASE("a time folder without a case description is refused with the fix, and caseSetup -upgrade adds it",
          "[apps][caseDescription]")
{
    const fs::path c = heaveCase("upgrade");
    const std::string q = "-case '" + c.string() + "'";
    for (const char* t : {"0", "0.01", "0.02"}) removeCaseFormat(c / t / "particles.h5");
    const auto refused = runTool("sphFoam", q + " -set endTime=0.03");
    CHECK(refused.exitCode == 1);
    CHECK(refused.output.find("sphFoam: error: 0.02/particles.h5: no case description") != std::string::npos);
    CHECK(refused.output.find("caseSetup -upgrade") != std::string::npos);
    const auto post = runTool("vorticityField", q + " -latestTime");
    CHECK(post.exitCode == 1);
    CHECK(post.output.find("0.02/particles.h5: no case description") != std::string::npos);

    // The description must match the states: a dx other than theirs is refused, file by file.
    const auto wrongDx = runTool("caseSetup", q + " -upgrade");   // the dictionary's dx 0.002
    CHECK(wrongDx.exitCode == 1);
    CHECK(wrongDx.output.find("0/particles.h5: a 2D state of dx 0.005") != std::string::npos);
    const auto up = runTool("caseSetup", q + " -upgrade -set dx=0.005");
    INFO(up.output);
    REQUIRE(up.exitCode == 0);
    CHECK(up.output.find("3 time folders upgraded") != std::string::npos);
    CHECK(descriptionOf(c / "0.02/particles.h5").wallLayers == 4);
    const auto again = runTool("caseSetup", q + " -upgrade -set dx=0.005");
    CHECK(again.output.find("0 time folders upgraded") != std::string::npos);
    const auto runs = runTool("sphFoam", q + " -set endTime=0.03 -set model=deltaSPH");
    INFO(runs.output);
    CHECK(runs.exitCode == 0);
    fs::remove_all(c.parent_path());
}

TEST_CASE("sphFoam writes a run summary (postProcessing/solverPerformance/<startTime>/runSummary.json)",
          "[apps][caseDescription]")
{
    const fs::path c = heaveCase("summary");
    const std::string json = readText(c / "postProcessing/solverPerformance/0/runSummary.json");
    INFO(json);
    CHECK(json.find("\"status\": \"finished\"") != std::string::npos);
    CHECK(json.find("\"model\": \"deltaSPH\"") != std::string::npos);
    CHECK(json.find("\"fluidParticles\": 200") != std::string::npos);
    CHECK(json.find("\"lastTimeFolder\": \"0.02\"") != std::string::npos);
    std::smatch m;
    REQUIRE(std::regex_search(json, m, std::regex("\"steps\": (\\d+)")));
    const std::string log = readText(c / "log.sphFoam");   // copyTutorial's case has no log: none expected
    CHECK(std::stoll(m[1]) > 0);
    REQUIRE(std::regex_search(json, m, std::regex("\"step\": (\\d+)")));
    CHECK(std::stoll(m[1]) > 0);
    // The time folders it wrote (one per written time after the start) and the time they took.
    std::size_t written = 0;
    for (const auto& e : fs::directory_iterator(c))
        if (e.is_directory() && fs::exists(e.path() / "particles.h5") && e.path().filename() != "0") ++written;
    CHECK(json.find("\"writes\": " + std::to_string(written) + ",") != std::string::npos);
    REQUIRE(std::regex_search(json, m, std::regex("\"writeTime\": ([0-9.e+-]+)")));
    const double writeTime = std::stod(m[1]);
    REQUIRE(std::regex_search(json, m, std::regex("\"wallTime\": ([0-9.e+-]+)")));
    CHECK(writeTime > 0.0);
    CHECK(writeTime < std::stod(m[1]));

    // Continued from 0.02 and stopped by nothing: a second summary for the second segment.
    const auto r = runTool("sphFoam", "-case '" + c.string() + "' -set endTime=0.03 -set model=deltaSPH");
    REQUIRE(r.exitCode == 0);
    const std::string second = readText(c / "postProcessing/solverPerformance/0.02/runSummary.json");
    CHECK(second.find("\"startTime\": 0.02") != std::string::npos);
    CHECK(second.find("\"time\": 0.03") != std::string::npos);
    // Its step count is the End: line's.
    REQUIRE(std::regex_search(r.output, m, std::regex("End: (\\d+) steps")));
    CHECK(second.find("\"steps\": " + m[1].str() + ",") != std::string::npos);
    fs::remove_all(c.parent_path());
}
