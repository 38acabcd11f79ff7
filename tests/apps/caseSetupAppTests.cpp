// caseSetup as a user runs it: output files, summary, and one clear line for bad input.
#include "io/particleFile.hpp"
#include "runTool.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using sphTest::copyTutorial;
using sphTest::runTool;

namespace {

std::size_t lineCount(const std::string& s)
{
    std::size_t n = 0;
    for (char c : s) n += (c == '\n');
    return n;
}

void replaceInFile(const fs::path& file, const std::string& from, const std::string& to)
{
    std::ifstream in(file);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const auto pos = text.find(from);
    REQUIRE(pos != std::string::npos);
    text.replace(pos, from.size(), to);
    std::ofstream(file) << text;
}

} // namespace

TEST_CASE("caseSetup writes 0/particles.h5, 0/particles.vtp and the .pvd", "[caseSetup]")
{
    const fs::path c = copyTutorial("heaveSloshing2D", "setupOk");
    const auto r = runTool("caseSetup", "-case " + c.string());
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK(fs::exists(c / "0" / "particles.h5"));
    CHECK(fs::exists(c / "0" / "particles.vtp"));
    CHECK(fs::exists(c / "heaveSloshing2D.pvd"));
    CHECK(r.output.find("fluid particles      1250") != std::string::npos);
    sph::StateInfo info;
    const auto p = sph::io::readParticleFile<2>(c / "0" / "particles.h5", info);
    CHECK(p.count(sph::Kind::fluid) == 50 * 25);
    CHECK(info.dimension == 2);
    CHECK(info.dx == 0.002);
    CHECK(info.model == "deltaStarSPH");
    fs::remove_all(c.parent_path());
}

TEST_CASE("caseSetup -noVTK and -set", "[caseSetup]")
{
    const fs::path c = copyTutorial("damBreak2D", "setupSet");
    const auto r = runTool("caseSetup", "-case " + c.string() + " -noVTK -set dx=0.03");
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK_FALSE(fs::exists(c / "0" / "particles.vtp"));
    sph::StateInfo info;
    const auto p = sph::io::readParticleFile<2>(c / "0" / "particles.h5", info);
    CHECK(p.count(sph::Kind::fluid) == 20 * 10);
    fs::remove_all(c.parent_path());
}

TEST_CASE("caseSetup: a missing dictionary is one line naming the file, exit non-zero", "[caseSetup]")
{
    const fs::path c = copyTutorial("hydrostatic2D", "setupMissing");
    fs::remove(c / "constant" / "physicalProperties");
    const auto r = runTool("caseSetup", "-case " + c.string());
    CHECK(r.exitCode != 0);
    CHECK(lineCount(r.output) == 1);
    CHECK(r.output.find("constant/physicalProperties") != std::string::npos);
    CHECK_FALSE(fs::exists(c / "0"));
    fs::remove_all(c.parent_path());
}

TEST_CASE("caseSetup: a typo gives the suggestion, a syntax error names the line", "[caseSetup]")
{
    const fs::path c = copyTutorial("hydrostatic2D", "setupTypo");
    replaceInFile(c / "system" / "caseSetupDict", "\ndx ", "\ndz ");
    auto r = runTool("caseSetup", "-case " + c.string());
    CHECK(r.exitCode != 0);
    CHECK(lineCount(r.output) == 1);
    CHECK(r.output.find("unknown key 'dz' in system/caseSetupDict line 3; did you mean 'dx'?") != std::string::npos);

    replaceInFile(c / "system" / "caseSetupDict", "\ndz ", "\ndx ");
    replaceInFile(c / "constant" / "physicalProperties", "rho0  1000;", "rho0  1000");
    r = runTool("caseSetup", "-case " + c.string());
    CHECK(r.exitCode != 0);
    CHECK(lineCount(r.output) == 1);
    CHECK(r.output.find("constant/physicalProperties line") != std::string::npos);
    fs::remove_all(c.parent_path());
}

TEST_CASE("caseSetup: unknown model and bad option", "[caseSetup]")
{
    const fs::path c = copyTutorial("hydrostatic2D", "setupModel");
    auto r = runTool("caseSetup", "-case " + c.string() + " -set model=fooSPH");
    CHECK(r.exitCode != 0);
    CHECK(r.output.find("unknown model 'fooSPH'") != std::string::npos);
    CHECK(r.output.find("deltaStarSPH") != std::string::npos);
    r = runTool("caseSetup", "-cse " + c.string());
    CHECK(r.exitCode != 0);
    fs::remove_all(c.parent_path());
}

TEST_CASE("caseSetup on a case with results refuses, and with -overwrite removes them and writes 0/", "[caseSetup]")
{
    const fs::path c = copyTutorial("hydrostatic2D", "setupOverwrite");
    const std::string q = "-case " + c.string();
    REQUIRE(runTool("caseSetup", q + " -set dx=0.1").exitCode == 0);
    const auto run = runTool("sphFoam", q + " -set endTime=0.02 -set writeInterval=0.01");
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    REQUIRE(fs::exists(c / "0.02"));

    // Without -overwrite: one line, nothing removed.
    auto r = runTool("caseSetup", q + " -set dx=0.05");
    INFO(r.output);
    CHECK(r.exitCode == 1);
    CHECK(lineCount(r.output) == 1);
    CHECK(r.output.find("has results (time folders 0.01 0.02); run caseSetup -overwrite") != std::string::npos);
    CHECK(fs::exists(c / "0.02"));
    CHECK(fs::exists(c / "postProcessing"));

    // With it: the old times and postProcessing/ go, 0/ is the new resolution, the .pvd lists it alone.
    r = runTool("caseSetup", q + " -overwrite -set dx=0.05");
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK(r.output.find("Removed 2 time folders and postProcessing/ (-overwrite)") != std::string::npos);
    CHECK_FALSE(fs::exists(c / "0.01"));
    CHECK_FALSE(fs::exists(c / "0.02"));
    CHECK_FALSE(fs::exists(c / "postProcessing"));
    sph::StateInfo info;
    (void)sph::io::readParticleFile<2>(c / "0" / "particles.h5", info);
    CHECK(info.dx == 0.05);
    std::ifstream pvd(c / "hydrostatic2D.pvd");
    std::stringstream text;
    text << pvd.rdbuf();
    CHECK(text.str().find("0.01") == std::string::npos);
    CHECK(text.str().find("0/particles.vtp") != std::string::npos);
    fs::remove_all(c.parent_path());
}
