// Small cases for the utility tests.
#include "utilityCase.hpp"

#include "runTool.hpp"

#include <catch2/catch.hpp>

#include <hdf5.h>

#include <fstream>
#include <sstream>
#include <unistd.h>

namespace sphTest {

namespace fs = std::filesystem;

fs::path makeCase(const SmallCase& c, const std::string& tag)
{
    const fs::path dir = fs::temp_directory_path() / ("sphFoam-" + tag + "-" + std::to_string(::getpid())) / tag;
    fs::remove_all(dir.parent_path());
    fs::create_directories(dir / "system");
    fs::create_directories(dir / "constant");
    std::ofstream(dir / "system" / "caseSetupDict")
        << "dimension " << c.dimension << ";\ndx " << c.dx << ";\ndomain { " << c.domain << " }\n"
        << (c.walls ? "walls { layers auto; }\n" : "") << "regions { fluid { " << c.region << " } }\n";
    std::ofstream(dir / "constant" / "physicalProperties")
        << "rho0 1000;\nnu 0;\nc0 20;\ng " << c.gravity << ";\n";
    const ToolResult r = runTool("caseSetup", "-case " + dir.string());
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    return dir;
}

void copyTimeFolder(const fs::path& caseDir, const std::string& name)
{
    fs::create_directories(caseDir / name);
    for (const char* file : {"particles.h5", "particles.vtp"})
        fs::copy_file(caseDir / "0" / file, caseDir / name / file, fs::copy_options::overwrite_existing);
    // The copy stores the time its name says (the tools refuse a folder that does not).
    const double time = std::stod(name);
    const std::string file = (caseDir / name / "particles.h5").string();
    const hid_t h5 = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(h5 >= 0);
    const hid_t attribute = H5Aopen(h5, "time", H5P_DEFAULT);
    REQUIRE(attribute >= 0);
    REQUIRE(H5Awrite(attribute, H5T_NATIVE_DOUBLE, &time) >= 0);
    REQUIRE(H5Aclose(attribute) >= 0);
    REQUIRE(H5Fclose(h5) >= 0);
}

std::size_t lineCount(const std::string& s)
{
    std::size_t n = 0;
    for (char ch : s) n += (ch == '\n');
    return n;
}

std::string fileBytes(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

} // namespace sphTest
