// One sphFoam per case (libsph/case/caseLock): a second solver started on a case that is running
// stops at once with one line naming the first one's pid, and touches nothing; the first runs on to
// the straight run's end state. The lock goes with its holder, also when it is killed.
#include "case/caseLock.hpp"
#include "caseState.hpp"
#include "faultCase.hpp"
#include "runTool.hpp"
#include "toolProcess.hpp"

#include <catch2/catch.hpp>

#include <csignal>
#include <string>

namespace fs = std::filesystem;
using namespace sphTest;

TEST_CASE("a second sphFoam on a running case stops with one line naming the first, which is unharmed",
          "[faults][lock]")
{
    const fs::path straight = setUpFaultCase("lockStraight"), c = setUpFaultCase("lock");
    REQUIRE(runTool("sphFoam", solverCommandLine(straight, longRun)).exitCode == 0);

    const fs::path out = c.parent_path() / "log.stdout", err = c.parent_path() / "log.stderr";
    ToolProcess first("sphFoam", solverArguments(c, longRun), out, err);
    REQUIRE(waitForText(out, "Wrote time 0.05 ", std::chrono::seconds(20)));
    const std::string pid = readText(sph::CaseLock::file(c));
    const ToolResult second = runTool("sphFoam", solverCommandLine(c, longRun));
    INFO("second sphFoam:\n" << second.output);
    CHECK(second.exitCode == 1);
    CHECK(second.output.find("another sphFoam (pid " + pid.substr(0, pid.find('\n')) + ") is running on this case") !=
          std::string::npos);
    CHECK(second.output.find("Starting from") == std::string::npos);   // it did not start
    REQUIRE(first.wait() == 0);
    for (const std::string& problem : incompleteTimeFolders(c))
        FAIL_CHECK(problem);
    CHECK(stateDifference(straight / "1" / "particles.h5", c / "1" / "particles.h5").empty());

    // Killed, the holder leaves the file but not the lock: a restart is not blocked.
    ToolProcess killed("sphFoam", solverArguments(c, {"endTime=2", "writeInterval=0.05"}), out, err);
    REQUIRE(waitForText(out, "Wrote time 1.05 ", std::chrono::seconds(20)));
    killed.signal(SIGKILL);
    CHECK(killed.wait() == 128 + SIGKILL);
    const ToolResult restart = runTool("sphFoam", solverCommandLine(c, {"endTime=1.2", "writeInterval=0.05"}));
    INFO("restart:\n" << restart.output);
    CHECK(restart.exitCode == 0);
    fs::remove_all(straight.parent_path());
    fs::remove_all(c.parent_path());
}
