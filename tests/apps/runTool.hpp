// Running an application of the toolkit from a test: exit code and captured output.
#pragma once
#include <filesystem>
#include <string>

namespace sphTest {

struct ToolResult {
    int exitCode = 0;
    std::string output;   // stdout and stderr together
};

// Runs "<bin>/<tool> <arguments>" in a shell; arguments are passed as written.
ToolResult runTool(const std::string& tool, const std::string& arguments);

// A fresh copy of tutorials/<name> in a temporary folder (without any generated output).
std::filesystem::path copyTutorial(const std::string& name, const std::string& tag);

// The whole text of a file ("" if it cannot be read).
std::string readText(const std::filesystem::path& file);

} // namespace sphTest
