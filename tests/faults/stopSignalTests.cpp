// sphFoam stopped by SIGINT, SIGTERM, SIGHUP or SIGPIPE: it writes the current state as a time folder, says so in
// one line, exits 128 + signal, and a restart ends in the straight run's state bit for bit; a
// second signal during that write leaves only complete folders.
#include "caseState.hpp"
#include "faultCase.hpp"
#include "runTool.hpp"
#include "toolProcess.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;
using namespace sphTest;

namespace {

// The time of the last data row of a .dat file.
std::string lastRowTime(const fs::path& file)
{
    std::ifstream in(file);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty() && line[0] != '#') last = line;
    return last.substr(0, last.find(' '));
}

struct Stopped {
    int exitCode = 0;
    std::string err, folder;
};

// Starts the long run, waits for its first written folder, sends `signal` `count` times.
Stopped stopRun(const fs::path& c, int signal, int count)
{
    const fs::path out = c.parent_path() / "log.stdout", err = c.parent_path() / "log.stderr";
    ToolProcess run("sphFoam", solverArguments(c, longRun), out, err);
    REQUIRE(waitForText(out, "Wrote time 0.05 ", std::chrono::seconds(20)));
    for (int k = 0; k < count; ++k)
        run.signal(signal);
    Stopped s;
    s.exitCode = run.wait();
    s.err = readText(err);
    std::smatch m;
    if (std::regex_search(s.err, m, std::regex(R"(the state is in time folder (\S+),)")))
        s.folder = m[1].str();
    return s;
}

void restartToEnd(const fs::path& c, const std::string& from, const fs::path& straight)
{
    const ToolResult r = runTool("sphFoam", solverCommandLine(c, longRun));
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    if (!from.empty()) CHECK(r.output.find("Starting from time " + from + " ") != std::string::npos);
    CHECK(stateDifference(straight / "1" / "particles.h5", c / "1" / "particles.h5").empty());
}

void checkStopBySignal(int signal, const std::string& name, const std::string& tag)
{
    const fs::path straight = setUpFaultCase(tag + "Straight"), c = setUpFaultCase(tag);
    REQUIRE(runTool("sphFoam", solverCommandLine(straight, longRun)).exitCode == 0);

    const Stopped s = stopRun(c, signal, 1);
    INFO("stderr:\n" << s.err);
    CHECK(s.exitCode == 128 + signal);
    CHECK(std::count(s.err.begin(), s.err.end(), '\n') == 1);
    const std::regex line(
        "^sphFoam: stopped by " + name +
        R"( at time (\S+) \(step \d+, \d+ steps in [0-9.]+ s wall time\); the state is in time folder (\S+), startFrom latestTime continues from it\n$)");
    std::smatch m;
    REQUIRE(std::regex_match(s.err, m, line));
    CHECK(m[1].str() == s.folder);
    CHECK(s.folder != "1");
    CHECK(latestTimeName(c) == s.folder);
    for (const std::string& problem : incompleteTimeFolders(c))
        FAIL_CHECK(problem);
    // The function objects' output reaches the stop: the conservation log's last row is its time.
    CHECK(std::stod(lastRowTime(c / "postProcessing" / "conservation" / "0" / "conservation.dat")) ==
          Approx(std::stod(s.folder)).epsilon(1e-12));
    restartToEnd(c, s.folder, straight);
    fs::remove_all(straight.parent_path());
    fs::remove_all(c.parent_path());
}

} // namespace

TEST_CASE(
    "sphFoam stopped by SIGINT writes its state, exits 130 and continues to the straight run's end state",
    "[faults][signal]")
{
    checkStopBySignal(SIGINT, "SIGINT", "sigint");
}

TEST_CASE(
    "sphFoam stopped by SIGTERM writes its state, exits 143 and continues to the straight run's end state",
    "[faults][signal]")
{
    checkStopBySignal(SIGTERM, "SIGTERM", "sigterm");
}

TEST_CASE(
    "sphFoam stopped by SIGHUP (its terminal closed) writes its state, exits 129 and continues to the straight run's end state",
    "[faults][signal]")
{
    checkStopBySignal(SIGHUP, "SIGHUP", "sighup");
}

TEST_CASE("sphFoam whose stdout reader is gone (sphFoam | head) stops as for SIGTERM: state written, exit 141",
          "[faults][signal]")
{
    const fs::path c = setUpFaultCase("sigpipe");
    const fs::path err = c.parent_path() / "log.stderr", status = c.parent_path() / "status";
    // bash's PIPESTATUS gives sphFoam's own exit code, not head's.
    const std::string pipeline = std::string(SPH_BIN_DIR) + "/sphFoam " + solverCommandLine(c, longRun) + " 2>" +
                                 err.string() + " | head -n 3 > /dev/null; echo ${PIPESTATUS[0]} > " + status.string();
    REQUIRE(std::system(("bash -c '" + pipeline + "'").c_str()) == 0);
    const std::string e = readText(err);
    INFO("stderr:\n" << e);
    CHECK(std::stoi(readText(status)) == 128 + SIGPIPE);
    CHECK(std::count(e.begin(), e.end(), '\n') == 1);
    std::smatch m;
    REQUIRE(std::regex_search(e, m, std::regex(R"(^sphFoam: stopped by SIGPIPE at time (\S+) .*the state is in time folder (\S+),)")));
    CHECK(m[1].str() == m[2].str());
    CHECK(latestTimeName(c) == m[2].str());
    for (const std::string& problem : incompleteTimeFolders(c))
        FAIL_CHECK(problem);
    fs::remove_all(c.parent_path());
}

TEST_CASE("sphFoam given a second SIGINT while it writes leaves only complete time folders",
          "[faults][signal]")
{
    const fs::path straight = setUpFaultCase("twiceStraight"), c = setUpFaultCase("twice");
    REQUIRE(runTool("sphFoam", solverCommandLine(straight, longRun)).exitCode == 0);
    const Stopped s = stopRun(c, SIGINT, 2);
    INFO("stderr:\n" << s.err);
    CHECK(s.exitCode == 130);
    // Either line: the first signal's (the write finished first) or the second's (it cut the write short).
    CHECK(std::regex_search(
        s.err, std::regex("sphFoam: (stopped by SIGINT at time|second stop signal: exiting now)")));
    for (const std::string& problem : incompleteTimeFolders(c))
        FAIL_CHECK(problem);
    restartToEnd(c, "", straight);
    CHECK(stagingFolders(c).empty());
    fs::remove_all(straight.parent_path());
    fs::remove_all(c.parent_path());
}
