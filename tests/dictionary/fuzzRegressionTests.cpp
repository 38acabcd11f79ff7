// Replays, through the same code as the fuzz targets (tests/fuzz/fuzzInputs.hpp), the inputs
// with which the fuzzer found bugs: tests/dictionary/fuzzRegressions/, each named after the
// target that found it (dictionary-*, overrides-*). Each must now end cleanly, in a parsed
// dictionary or an sph::Error. In the sanitized build (etc/sanitizeTests) they also run under
// ASan and UBSan, where the undefined behaviour some of them once caused would stop the test.
#include "fuzzInputs.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string contents(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<std::filesystem::path> filesIn(const std::filesystem::path& dir)
{
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

bool startsWith(const std::string& s, const std::string& prefix)
{
    return s.rfind(prefix, 0) == 0;
}

} // namespace

TEST_CASE("inputs that made the fuzz targets fail now end cleanly", "[dictionary][fuzz]")
{
    const std::vector<std::filesystem::path> files = filesIn(SPH_SOURCE_DIR "/tests/dictionary/fuzzRegressions");
    REQUIRE(!files.empty());
    for (const std::filesystem::path& file : files) {
        const std::string name = file.filename().string();
        INFO("input " << name);
        REQUIRE((startsWith(name, "dictionary-") || startsWith(name, "overrides-")));
        const std::string bytes = contents(file);
        if (startsWith(name, "overrides-"))
            CHECK_NOTHROW(sphFuzz::overridesInput(bytes));
        else
            CHECK_NOTHROW(sphFuzz::dictionaryInput(bytes));
    }
}

TEST_CASE("the tutorial dictionaries, the fuzzer's seeds, pass its checks", "[dictionary][fuzz]")
{
    int checked = 0;
    for (const auto& tutorial : std::filesystem::directory_iterator(SPH_SOURCE_DIR "/tutorials")) {
        for (const char* folder : {"system", "constant"}) {
            if (!std::filesystem::is_directory(tutorial.path() / folder)) continue;
            for (const std::filesystem::path& file : filesIn(tutorial.path() / folder)) {
                INFO("dictionary " << file.string());
                CHECK_NOTHROW(sphFuzz::dictionaryInput(contents(file)));
                ++checked;
            }
        }
    }
    CHECK(checked >= 10);
}
