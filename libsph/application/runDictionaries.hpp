// The run dictionaries sphFoam reads (system/controlDict, system/sphSchemes,
// constant/physicalProperties, constant/motionProperties), with the command line's -set
// overrides applied. The case itself comes from the start time folder (core/caseDescription.hpp).
#pragma once
#include "case/caseDirectory.hpp"
#include "case/commandLine.hpp"
#include "dictionary/dictionary.hpp"

namespace sph {

struct RunDictionaries {
    Dictionary control, schemes, physical, motion;
};

[[nodiscard]] RunDictionaries readRunDictionaries(const CommandLine& cl, const CaseDirectory& caseDir);

} // namespace sph
