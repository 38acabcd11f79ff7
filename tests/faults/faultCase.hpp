// The small case of the fault tests: tutorials/hydrostatic2D at dx = 0.1 (200 fluid particles,
// a few steps per write), set up with caseSetup in a fresh temporary folder.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace sphTest {

// The run the stop-signal and case-lock tests interrupt: long enough to be caught while running.
inline const std::vector<std::string> longRun{"endTime=1", "writeInterval=0.05"};

// A fresh set-up copy of the case; REQUIREs caseSetup to succeed.
std::filesystem::path setUpFaultCase(const std::string& tag);

// "-case DIR" followed by "-set key=value" for each setting, as separate arguments.
std::vector<std::string> solverArguments(const std::filesystem::path& caseDir,
                                         const std::vector<std::string>& settings);

// The same as one command-line string for runTool.
std::string solverCommandLine(const std::filesystem::path& caseDir, const std::vector<std::string>& settings);

} // namespace sphTest
