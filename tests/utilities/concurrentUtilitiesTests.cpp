// Two post-processing utilities run at once on one case (two terminals, or one script that
// starts both in the background): each time folder is locked while a utility reads it and writes
// its fields, and temporaries are named for their process, so both finish and both keep their
// fields.
#include "io/particleFile.hpp"
#include "runTool.hpp"
#include "utilityCase.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>
#include <thread>

namespace fs = std::filesystem;
using sphTest::runTool;

TEST_CASE("vorticityField and freeSurfaceExtract, two of each, at once on one case: all finish, both fields stay",
          "[vorticityField][freeSurfaceExtract]")
{
    const sphTest::SmallCase disc{2, 0.005, "min (-0.3 -0.3); max (0.3 0.3);", "shape circle; centre (0 0); radius 0.2;",
                                  false, "(0 0)"};
    const fs::path c = sphTest::makeCase(disc, "concurrent");
    std::vector<std::string> times{"0"};
    for (int k = 1; k <= 24; ++k) {
        times.push_back(std::to_string(k));
        sphTest::copyTimeFolder(c, times.back());
    }
    // Two of each: two runs of one tool go in step, so they meet on every file they write (before
    // the lock and the per-process temporaries one of them failed at a rename within a few folders).
    const std::vector<std::string> tools{"vorticityField", "vorticityField", "freeSurfaceExtract", "freeSurfaceExtract"};
    std::vector<sphTest::ToolResult> results(tools.size());
    std::vector<std::thread> running;
    for (std::size_t k = 0; k < tools.size(); ++k)
        running.emplace_back([&, k] { results[k] = runTool(tools[k], "-case " + c.string()); });
    for (std::thread& t : running) t.join();
    for (std::size_t k = 0; k < tools.size(); ++k) {
        INFO(tools[k] << ": " << results[k].output);
        CHECK(results[k].exitCode == 0);
    }
    for (const std::string& t : times) {
        INFO("time folder " << t);
        const std::vector<std::string> datasets = sph::io::listDatasets(c / t / "particles.h5");
        CHECK(std::count(datasets.begin(), datasets.end(), "vorticity") == 1);
        CHECK(std::count(datasets.begin(), datasets.end(), "freeSurface") == 1);
        for (const auto& entry : fs::directory_iterator(c / t)) CHECK(entry.path().extension() != ".tmp");
    }
    fs::remove_all(c.parent_path());
}
