// Staged folders (io/stagedFolder.hpp): a folder appears only complete, replaces an old one in
// one step, and what a killed writer leaves is cleaned up or put back on the next start.
#include "io/stagedFolder.hpp"

#include "case/timeFolders.hpp"
#include "ioTestSupport.hpp"

#include <catch2/catch.hpp>

#include <fstream>

namespace fs = std::filesystem;
using sph::io::test::scratchDir;

namespace {

void writeText(const fs::path& file, const std::string& text)
{
    std::ofstream(file) << text;
}

std::string readText(const fs::path& file)
{
    std::ifstream in(file);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

} // namespace

TEST_CASE("stagedFolder: a staged folder is hidden until published", "[io][stagedFolder]")
{
    const fs::path dir = scratchDir("stagedPublish");
    const fs::path folder = dir / "0.05";
    const fs::path staging = sph::io::beginStagedFolder(folder);
    CHECK(staging == dir / ".0.05.writing");
    writeText(staging / "particles.h5", "new");
    CHECK(sph::listTimeFolders(dir).empty()); // the staging name is not a time
    sph::io::publishStagedFolder(staging, folder);
    CHECK_FALSE(fs::exists(staging));
    REQUIRE(sph::listTimeFolders(dir).size() == 1);
    CHECK(readText(folder / "particles.h5") == "new");
}

TEST_CASE("stagedFolder: publishing over an existing folder replaces it whole", "[io][stagedFolder]")
{
    const fs::path dir = scratchDir("stagedReplace");
    const fs::path folder = dir / "0.1";
    fs::create_directory(folder);
    writeText(folder / "particles.h5", "old");
    writeText(folder / "freeSurface.vtp", "output of a utility for the old state");
    const fs::path staging = sph::io::beginStagedFolder(folder);
    writeText(staging / "particles.h5", "new");
    sph::io::publishStagedFolder(staging, folder);
    CHECK(readText(folder / "particles.h5") == "new");
    CHECK_FALSE(fs::exists(folder / "freeSurface.vtp"));
    CHECK_FALSE(fs::exists(staging));
    CHECK_FALSE(fs::exists(sph::io::retiredFolder(folder)));
}

TEST_CASE("stagedFolder: beginning again discards a stale staging folder", "[io][stagedFolder]")
{
    const fs::path dir = scratchDir("stagedStale");
    const fs::path folder = dir / "0.2";
    fs::create_directory(sph::io::stagingFolder(folder));
    writeText(sph::io::stagingFolder(folder) / "particles.vtp", "half");
    const fs::path staging = sph::io::beginStagedFolder(folder);
    CHECK(fs::is_empty(staging));
}

TEST_CASE("stagedFolder: recovery removes unfinished folders and puts back an interrupted replacement",
          "[io][stagedFolder]")
{
    const fs::path dir = scratchDir("stagedRecover");
    fs::create_directory(dir / "0");
    fs::create_directory(dir / ".0.15.writing"); // killed while filling 0.15
    writeText(dir / ".0.15.writing" / "particles.vtp", "half");
    fs::create_directory(dir / ".0.1.old"); // killed between the fallback's two renames
    writeText(dir / ".0.1.old" / "particles.h5", "complete old 0.1");
    fs::create_directory(dir / ".0.1.writing");
    fs::create_directory(dir / "0.05"); // replaced, not yet removed
    fs::create_directory(dir / ".0.05.old");
    fs::create_directory(dir / ".hidden"); // not ours: left alone

    const std::vector<std::string> lines = sph::io::recoverStagedFolders(dir);
    CHECK(lines.size() == 3);
    CHECK_FALSE(fs::exists(dir / ".0.15.writing"));
    CHECK_FALSE(fs::exists(dir / ".0.1.writing"));
    CHECK(readText(dir / "0.1" / "particles.h5") == "complete old 0.1");
    CHECK_FALSE(fs::exists(dir / ".0.1.old"));
    CHECK_FALSE(fs::exists(dir / ".0.05.old"));
    CHECK(fs::exists(dir / "0.05"));
    CHECK(fs::exists(dir / ".hidden"));
    CHECK(sph::io::recoverStagedFolders(dir).empty());
}

TEST_CASE("stagedFolder: an unwritable parent is one error naming the folder", "[io][stagedFolder]")
{
    const fs::path dir = scratchDir("stagedMissingParent") / "no" / "such";
    CHECK_THROWS_WITH(sph::io::beginStagedFolder(dir / "0.3"),
                      Catch::Contains("cannot create time folder") && Catch::Contains("0.3"));
}
