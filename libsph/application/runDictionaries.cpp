// Reading sphFoam's run dictionaries (runDictionaries.hpp).
#include "application/runDictionaries.hpp"

#include "case/overrides.hpp"
#include "models/schemeSettings.hpp"
#include "physics/fluidProperties.hpp"
#include "physics/motionSettings.hpp"
#include "solver/controlSettings.hpp"

namespace sph {

RunDictionaries readRunDictionaries(const CommandLine& cl, const CaseDirectory& caseDir)
{
    RunDictionaries d{caseDir.read("system/controlDict"), caseDir.read("system/sphSchemes"),
                      caseDir.read("constant/physicalProperties"), caseDir.readOptional("constant/motionProperties")};
    applyOverrides(cl.overrides(), {{"controlDict", &d.control, controlSettingsKeys()},
                                    {"sphSchemes", &d.schemes, schemeSettingsKeys()},
                                    {"physicalProperties", &d.physical, fluidPropertiesKeys()},
                                    {"motionProperties", &d.motion, motionSettingsKeys()}});
    return d;
}

} // namespace sph
