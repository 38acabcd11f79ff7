// The common command line: single- and double-dash spellings, no option guessing.
#include "case/commandLine.hpp"
#include "core/error.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

namespace {

sph::CommandLine parsed(std::vector<const char*> args, bool times = true)
{
    sph::CommandLine cl("tool", "A test tool.", {.timeSelection = times, .noVTK = true});
    args.insert(args.begin(), "tool");
    REQUIRE(cl.parse(static_cast<int>(args.size()), args.data()));
    return cl;
}

} // namespace

TEST_CASE("option -case and --case both work", "[commandLine]")
{
    const std::string tmp = std::filesystem::temp_directory_path().string();
    CHECK(parsed({"-case", tmp.c_str()}).caseDir() == tmp);
    CHECK(parsed({"--case", tmp.c_str()}).caseDir() == tmp);
    const std::string eq = "--case=" + tmp;
    CHECK(parsed({eq.c_str()}).caseDir() == tmp);
}

TEST_CASE("option -set is repeatable, -latestTime and -noVTK are flags", "[commandLine]")
{
    const std::string tmp = std::filesystem::temp_directory_path().string();
    auto cl = parsed({"-case", tmp.c_str(), "-set", "endTime=0.2", "--set", "les.Cs=0.1", "-latestTime", "-noVTK"});
    CHECK(cl.overrides() == std::vector<std::string>{"endTime=0.2", "les.Cs=0.1"});
    CHECK(cl.latestTime());
    CHECK(cl.noVTK());
}

TEST_CASE("option guessing is off and unknown options are errors", "[commandLine]")
{
    sph::CommandLine cl("tool", "A test tool.", {.timeSelection = true, .noVTK = false});
    const char* args[] = {"tool", "-ca", "x"};
    CHECK_THROWS_WITH(cl.parse(3, args), Catch::Contains("see tool -help"));
    sph::CommandLine cl2("tool", "A test tool.", {.timeSelection = false, .noVTK = false});
    const char* args2[] = {"tool", "-latestTime"};
    CHECK_THROWS_AS(cl2.parse(2, args2), sph::Error);
}

TEST_CASE("option -help returns false, a missing case directory is an error", "[commandLine]")
{
    sph::CommandLine cl("tool", "A test tool.", {});
    const char* args[] = {"tool", "-help"};
    CHECK_FALSE(cl.parse(2, args));
    sph::CommandLine cl2("tool", "A test tool.", {});
    const char* args2[] = {"tool", "-case", "/no/such/case/dir"};
    CHECK_THROWS_WITH(cl2.parse(3, args2), Catch::Contains("/no/such/case/dir"));
}

TEST_CASE("option -time and -latestTime exclude each other", "[commandLine]")
{
    sph::CommandLine cl("tool", "A test tool.", {.timeSelection = true, .noVTK = false});
    const char* args[] = {"tool", "-time", "0:1", "-latestTime"};
    CHECK_THROWS_WITH(cl.parse(4, args), Catch::Contains("exclude"));
}
