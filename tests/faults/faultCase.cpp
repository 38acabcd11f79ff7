// The fault tests' case (faultCase.hpp).
#include "faultCase.hpp"

#include "runTool.hpp"

#include <catch2/catch.hpp>

namespace sphTest {

std::filesystem::path setUpFaultCase(const std::string& tag)
{
    const std::filesystem::path c = copyTutorial("hydrostatic2D", tag);
    const ToolResult r = runTool("caseSetup", "-case " + c.string() + " -set dx=0.1");
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    return c;
}

std::vector<std::string> solverArguments(const std::filesystem::path& caseDir,
                                         const std::vector<std::string>& settings)
{
    std::vector<std::string> words{"-case", caseDir.string()};
    for (const std::string& s : settings) {
        words.push_back("-set");
        words.push_back(s);
    }
    return words;
}

std::string solverCommandLine(const std::filesystem::path& caseDir, const std::vector<std::string>& settings)
{
    std::string line;
    for (const std::string& w : solverArguments(caseDir, settings))
        line += (line.empty() ? "" : " ") + w;
    return line;
}

} // namespace sphTest
