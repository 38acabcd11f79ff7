// caseSetup: reads system/caseSetupDict and constant/*, writes the initial state 0/
// (particles.h5, particles.vtp) and <case>.pvd, and prints a summary.
#include "case/applicationMain.hpp"
#include "case/caseDirectory.hpp"
#include "case/commandLine.hpp"
#include "case/overrides.hpp"
#include "case/timeFolders.hpp"
#include "core/error.hpp"
#include "io/particleFile.hpp"
#include "io/timeFolderWriter.hpp"
#include "models/schemeSettings.hpp"
#include "physics/fluidProperties.hpp"
#include "physics/motionSettings.hpp"
#include "setup/caseDescriptionOfSetup.hpp"
#include "setup/initialState.hpp"

#include <filesystem>
#include <iostream>

namespace {

struct Dictionaries {
    sph::Dictionary setup, physical, schemes, motion;
};

// The time folders other than 0/: the results of earlier runs.
std::vector<sph::TimeFolder> resultFolders(const sph::CaseDirectory& caseDir)
{
    std::vector<sph::TimeFolder> folders = sph::listTimeFolders(caseDir.root());
    std::erase_if(folders, [](const sph::TimeFolder& f) { return f.name == "0"; });
    return folders;
}

// A case with results is refused unless -overwrite: then (after the new state is built, so a
// bad dictionary loses nothing) the old results go, as OpenFOAM's foamCleanCase would remove
// them: every time folder but 0/, postProcessing/ (the logs of those times) and, without VTK
// output to rewrite it, the .pvd. Logs (log.*) and other files stay.
void refuseResults(const sph::CaseDirectory& caseDir, bool overwrite)
{
    const std::vector<sph::TimeFolder> results = resultFolders(caseDir);
    if (results.empty() || overwrite) return;
    std::string names;
    for (std::size_t k = 0; k < results.size() && k < 3; ++k) names += (k ? " " : "") + results[k].name;
    if (results.size() > 3) names += " ... " + results.back().name;
    throw sph::Error("case '" + caseDir.root().string() + "' has results (time folders " + names +
                     "); run caseSetup -overwrite to remove them and postProcessing/ before writing 0/, "
                     "or clean the case first (Allclean)");
}

void removeResults(const sph::CaseDirectory& caseDir, bool noVTK)
{
    const std::vector<sph::TimeFolder> results = resultFolders(caseDir);
    for (const sph::TimeFolder& f : results) std::filesystem::remove_all(f.path);
    const bool postProcessing = std::filesystem::remove_all(caseDir.root() / "postProcessing") > 0;
    if (noVTK) std::filesystem::remove(caseDir.pvdFile());
    if (!results.empty() || postProcessing)
        std::cout << "Removed " << results.size() << " time folder" << (results.size() == 1 ? "" : "s")
                  << (postProcessing ? " and postProcessing/" : "") << " (-overwrite)\n";
}

template <int D> int setUp(const sph::CommandLine& cl, const Dictionaries& dicts)
{
    const sph::CaseDirectory caseDir(cl.caseDir());
    const bool overwrite = cl.values().count("overwrite") > 0;
    refuseResults(caseDir, overwrite);
    const auto setup = sph::readSetupSettings<D>(dicts.setup);
    const auto fluid = sph::readFluidProperties<D>(dicts.physical);
    const auto schemes = sph::readSchemeSettings(dicts.schemes);
    (void)sph::readMotionSettings(dicts.motion);   // validated here so a typo surfaces before any run

    // Refused before anything is allocated when it would not fit.
    const double maxParticles = cl.values().count("maxParticles") ? cl.values()["maxParticles"].as<double>() : 0.0;
    sph::refuseOversizedSetup(sph::estimateSetup<D>(setup, schemes.hdx), setup.file, maxParticles,
                              sph::availableMemoryBytes());

    sph::SetupSummary summary;
    const sph::ParticleSet<D> particles = sph::buildInitialState<D>(setup, fluid, schemes.hdx, summary);
    sph::StateInfo info;
    info.time = 0.0;
    info.step = 0;
    info.dimension = D;
    info.dx = setup.dx;
    info.model = schemes.model;
    info.description = sph::describeCase<D>(setup, schemes.hdx, fluid.g);
    if (overwrite) removeResults(caseDir, cl.noVTK());
    sph::io::writeTimeFolder<D>(caseDir, particles, info, !cl.noVTK());
    sph::printSummary(std::cout, summary, D);
    std::cout << "Wrote " << (caseDir.root() / "0").string() << "/particles.h5"
              << (cl.noVTK() ? "" : ", particles.vtp and " + caseDir.pvdFile().filename().string()) << '\n';
    return 0;
}

// -upgrade: the case description of system/caseSetupDict added to every time folder that has
// none (folders written before time folders described their case); the particles are kept.
template <int D> int upgrade(const sph::CommandLine& cl, const Dictionaries& dicts)
{
    const sph::CaseDirectory caseDir(cl.caseDir());
    const auto setup = sph::readSetupSettings<D>(dicts.setup);
    const auto fluid = sph::readFluidProperties<D>(dicts.physical);
    const auto schemes = sph::readSchemeSettings(dicts.schemes);
    const sph::CaseDescription description = sph::describeCase<D>(setup, schemes.hdx, fluid.g);
    int upgraded = 0;
    for (const sph::TimeFolder& t : sph::listTimeFolders(caseDir.root())) {
        const auto file = t.path / "particles.h5";
        if (!std::filesystem::exists(file)) continue;
        if (sph::io::readParticleFileHeader(file).description) continue;
        sph::io::writeCaseDescription(file, description);
        std::cout << "Added the case description to " << t.name << "/particles.h5\n";
        ++upgraded;
    }
    std::cout << upgraded << " time folder" << (upgraded == 1 ? "" : "s") << " upgraded\n";
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    return sph::guardedMain("caseSetup", [&] {
        sph::CommandLine cl("caseSetup",
                            "Fills the tank of system/caseSetupDict with particles on a lattice of spacing dx, adds\n"
                            "the wall layers, sets the initial fields and writes the time folder 0/.",
                            {.timeSelection = false, .noVTK = true});
        cl.options().add_options()("upgrade", "add the case description to existing time folders that lack it "
                                              "(written by an older sphFoam) instead of writing 0/")(
            "overwrite", "on a case with results: remove every time folder but 0/ and postProcessing/, then "
                         "write 0/ (without it caseSetup refuses such a case)")(
            "maxParticles", boost::program_options::value<double>(),
            "refuse a set-up estimated at more than N particles (default: refuse only one that would not fit "
            "in the memory available)");
        if (!cl.parse(argc, argv)) return 0;
        const sph::CaseDirectory caseDir(cl.caseDir());
        Dictionaries dicts{caseDir.read("system/caseSetupDict"), caseDir.read("constant/physicalProperties"),
                           caseDir.readOptional("system/sphSchemes"), caseDir.readOptional("constant/motionProperties")};
        sph::applyOverrides(cl.overrides(), {{"caseSetupDict", &dicts.setup, sph::setupSettingsKeys()},
                                             {"physicalProperties", &dicts.physical, sph::fluidPropertiesKeys()},
                                             {"sphSchemes", &dicts.schemes, sph::schemeSettingsKeys()},
                                             {"motionProperties", &dicts.motion, sph::motionSettingsKeys()}});
        const int dimension = sph::readSetupDimension(dicts.setup);
        if (cl.values().count("upgrade")) return dimension == 2 ? upgrade<2>(cl, dicts) : upgrade<3>(cl, dicts);
        return dimension == 2 ? setUp<2>(cl, dicts) : setUp<3>(cl, dicts);
    });
}
