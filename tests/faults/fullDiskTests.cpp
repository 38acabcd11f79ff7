// sphFoam on a real full file system (a small tmpfs, ENOSPC): the run stops with one message
// naming the disk-full cause, exits non-zero, and every time folder it published is a complete,
// valid state of the case at the time its name says. Skipped with a message where no tmpfs can
// be mounted (it needs root or a user namespace).
#include "case/timeFolders.hpp"
#include "case/timeMatch.hpp"
#include "io/particleChecks.hpp"
#include "io/particleFile.hpp"
#include "runTool.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <unistd.h>

namespace fs = std::filesystem;
using sphTest::runTool;

namespace {

struct SmallDisk {
    fs::path mountPoint;
    bool mounted = false;
    explicit SmallDisk(const std::string& size)
        : mountPoint(fs::temp_directory_path() / ("sphFoam-fullDisk-" + std::to_string(::getpid())))
    {
        fs::create_directories(mountPoint);
        const std::string command = "mount -t tmpfs -o size=" + size + " tmpfs '" + mountPoint.string() + "' 2>/dev/null";
        mounted = std::system(command.c_str()) == 0;
    }
    ~SmallDisk()
    {
        if (mounted) (void)std::system(("umount '" + mountPoint.string() + "'").c_str());
        std::error_code ec;
        fs::remove_all(mountPoint, ec);
    }
};

} // namespace

TEST_CASE("sphFoam on a full file system stops with one message and publishes only good time folders",
          "[faults][fullDisk]")
{
    for (const char* size : {"400k", "1100k"}) {
        SmallDisk disk(size);
        if (!disk.mounted) {
            WARN("skipped: no tmpfs can be mounted here (needs root or a user namespace)");
            return;
        }
        const fs::path c = disk.mountPoint / "c";
        fs::copy(fs::path(SPH_SOURCE_DIR) / "tutorials" / "heaveSloshing2D", c, fs::copy_options::recursive);
        const std::string q = "-case '" + c.string() + "'";
        REQUIRE(runTool("caseSetup", q + " -set dx=0.005").exitCode == 0);
        const auto r = runTool("sphFoam", q + " -set endTime=0.5 -set writeInterval=0.01 -set model=deltaSPH");
        INFO("tmpfs of " << size << ": " << r.output);
        CHECK(r.exitCode == 1);
        CHECK(r.output.find("No space left on device") != std::string::npos);
        const std::vector<sph::TimeFolder> folders = sph::listTimeFolders(c);
        REQUIRE(folders.size() >= 2);
        const std::size_t count = sph::io::readParticleFileHeader(c / "0" / "particles.h5").dimension == 2
                                      ? [&] { sph::StateInfo i; return sph::io::readParticleFile<2>(c / "0" / "particles.h5", i).size(); }()
                                      : 0;
        for (const sph::TimeFolder& t : folders) {
            INFO("time folder " << t.name);
            sph::StateInfo info;
            const auto particles = sph::io::readParticleFile<2>(t.path / "particles.h5", info);
            CHECK_NOTHROW(sph::io::checkStoredValues<2>(particles, t.name));
            CHECK(particles.size() == count);   // fluid and walls, as set up
            CHECK(sph::sameTime(info.time, t.time));
            CHECK(info.description.has_value());
        }
        // The latest published folder is a state sphFoam starts from (here to its own time: no room
        // is needed for that).
        const auto again = runTool("sphFoam", q + " -set endTime=" + folders.back().name + " -set model=deltaSPH");
        INFO(again.output);
        CHECK(again.exitCode == 0);
    }
}
