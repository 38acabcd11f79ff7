// Helpers to run applications on copies of the tutorial cases.
#include "runTool.hpp"

#include <fstream>
#include <sstream>

#include <array>
#include <cstdio>
#include <sys/wait.h>
#include <unistd.h>

namespace sphTest {

namespace fs = std::filesystem;

ToolResult runTool(const std::string& tool, const std::string& arguments)
{
    const std::string command = std::string(SPH_BIN_DIR) + "/" + tool + " " + arguments + " 2>&1";
    ToolResult result;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return {127, "popen failed"};
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe)) result.output += buffer.data();
    const int status = pclose(pipe);
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    return result;
}

fs::path copyTutorial(const std::string& name, const std::string& tag)
{
    const fs::path target = fs::temp_directory_path() / ("sphFoam-" + tag + "-" + std::to_string(::getpid())) / name;
    fs::remove_all(target.parent_path());
    fs::create_directories(target);
    const fs::path source = fs::path(SPH_SOURCE_DIR) / "tutorials" / name;
    for (const char* part : {"system", "constant"}) fs::copy(source / part, target / part, fs::copy_options::recursive);
    return target;
}

std::string readText(const std::filesystem::path& file)
{
    std::ifstream in(file);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

} // namespace sphTest
