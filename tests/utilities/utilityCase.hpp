// Small cases for the utility tests: a fluid region (circle, sphere or box) written into a fresh
// temporary case, set up with caseSetup; time folders copied from 0 for the -time tests.
#pragma once
#include <filesystem>
#include <string>

namespace sphTest {

struct SmallCase {
    int dimension = 2;
    double dx = 0.01;
    std::string domain;      // e.g. "min (-0.3 -0.3); max (0.3 0.3);"
    std::string region;      // e.g. "shape circle; centre (0 0); radius 0.2;"
    bool walls = false;
    std::string gravity;     // e.g. "(0 0)"
};

// Writes system/caseSetupDict and constant/physicalProperties into <tmp>/sphFoam-<tag>-<pid>/<tag>,
// runs caseSetup (REQUIREs success) and returns the case folder.
std::filesystem::path makeCase(const SmallCase& c, const std::string& tag);

// Copies the time folder 0 to the folder `name` (particles.h5 and particles.vtp), with the time
// attribute of particles.h5 set to the time of the name.
void copyTimeFolder(const std::filesystem::path& caseDir, const std::string& name);

// Number of lines of text.
std::size_t lineCount(const std::string& s);

// The whole file as bytes.
std::string fileBytes(const std::filesystem::path& file);

} // namespace sphTest
