// The two fuzzed paths: a dictionary file's text, and -set overrides on the tutorial's dictionaries.
#include "fuzzInputs.hpp"

#include "exerciseDictionary.hpp"

#include "case/overrides.hpp"
#include "dictionary/dictionary.hpp"

#include <string>
#include <vector>

namespace sphFuzz {

namespace {

std::vector<std::string> lines(std::string_view bytes)
{
    std::vector<std::string> out;
    while (!bytes.empty()) {
        const std::size_t end = bytes.find('\n');
        out.emplace_back(bytes.substr(0, end));
        if (end == std::string_view::npos) break;
        bytes.remove_prefix(end + 1);
    }
    return out;
}

const sph::Dictionary& tutorialDictionary(const std::string& name)
{
    static const sph::Dictionary controlDict =
        sph::readDictionary(SPH_SOURCE_DIR "/tutorials/damBreak2D/system/controlDict", "system/controlDict");
    static const sph::Dictionary sphSchemes =
        sph::readDictionary(SPH_SOURCE_DIR "/tutorials/damBreak2D/system/sphSchemes", "system/sphSchemes");
    return name == "controlDict" ? controlDict : sphSchemes;
}

} // namespace

void dictionaryInput(std::string_view bytes)
{
    sph::Dictionary dict;
    try {
        dict = sph::parseDictionary(std::string(bytes), "system/fuzzDict");
    } catch (const sph::Error&) {
        return; // a located input error: the right answer to bad text
    }
    exerciseDictionary(dict);
}

void overridesInput(std::string_view bytes)
{
    sph::Dictionary controlDict = tutorialDictionary("controlDict");
    sph::Dictionary sphSchemes = tutorialDictionary("sphSchemes");
    const std::vector<sph::OverrideTarget> targets{
        {"controlDict", &controlDict, {"endTime", "writeInterval", "startFrom", "cfl", "functions"}},
        {"sphSchemes", &sphSchemes, {"model", "hdx", "deltaSPH", "riemannSPH", "cfl"}}};
    try {
        sph::applyOverrides(lines(bytes), targets);
    } catch (const sph::Error&) {
        return;
    }
    exerciseDictionary(controlDict);
    exerciseDictionary(sphSchemes);
}

} // namespace sphFuzz
