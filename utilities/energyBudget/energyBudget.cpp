// energyBudget: the energy budget of a sloshing case (seed paper section D, Eq. 4-5) from the
// energy function object's log: postProcessing/energyBudget/<t0>/energyBudget.dat, a summary
// and energyBudget.png; -compare overlays Qomega/dE and Qtotal/dE of several cases.
#include "budget.hpp"
#include "energyLog.hpp"
#include "referenceEnergy.hpp"

#include "case/applicationMain.hpp"
#include "case/caseDirectory.hpp"
#include "case/commandLine.hpp"
#include "core/error.hpp"

#include <iostream>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

struct CaseBudget {
    fs::path root;
    fs::path datFile;
};

CaseBudget budgetOf(const fs::path& root, const std::string& name, bool drawPlot)
{
    const sph::CaseDirectory caseDir(root);
    const sph::budget::EnergyLog log = sph::budget::readEnergyLog(caseDir.root(), name);
    const sph::budget::ReferenceEnergy ref = sph::budget::readReferenceEnergy(caseDir);
    const sph::budget::Budget b = sph::budget::computeBudget(log, ref.dE());
    const fs::path dat = sph::budget::writeBudget(caseDir.root(), b, ref);
    sph::budget::printSummary(std::cout, caseDir.root().string(), b, ref);
    std::cout << "Wrote " << dat.string() << '\n';
    if (drawPlot) sph::budget::plot(std::cout, {"--period", std::to_string(ref.period()), dat.string()}, dat.parent_path() / "energyBudget.png");
    return {caseDir.root(), dat};
}

} // namespace

int main(int argc, char** argv)
{
    return sph::guardedMain("energyBudget", [&] {
        sph::CommandLine cl("energyBudget",
                            "Energy budget of a case from its energy function object (seed paper Eq. 4-5):\n"
                            "[EK+EP](t) - [EK+EP](t0) - WNF = QV + QN, QV = Qomega + EFS, normalised by\n"
                            "dE = rho L H W (A Omega)^2 / 2. Writes postProcessing/energyBudget/<t0>/energyBudget.dat\n"
                            "and energyBudget.png, and prints the dissipated fractions (per heave period too).\n"
                            "With -compare caseA caseB ...: each case's budget, and Qomega/dE and Qtotal/dE of all\n"
                            "of them in <case>/energyBudgetCompare.png.",
                            {.timeSelection = false, .noVTK = false});
        cl.options().add_options()
            ("name", po::value<std::string>()->default_value("energy"), "the energy function object's name")
            ("compare", po::value<std::vector<std::string>>()->multitoken(), "cases to compare")
            ("noPlot", "no PNG");
        cl.positional().add("compare", -1);
        if (!cl.parse(argc, argv)) return 0;
        const std::string name = cl.values()["name"].as<std::string>();
        const bool drawPlot = !cl.values().count("noPlot");
        if (!cl.values().count("compare")) {
            budgetOf(cl.caseDir(), name, drawPlot);
            return 0;
        }
        const std::vector<std::string> cases = cl.values()["compare"].as<std::vector<std::string>>();
        std::vector<std::string> arguments{"--compare"};
        for (const std::string& c : cases) {
            const CaseBudget b = budgetOf(c, name, false);
            arguments.push_back(b.datFile.string());
            arguments.push_back(fs::path(c).filename().string());
        }
        if (drawPlot) sph::budget::plot(std::cout, arguments, fs::path(cl.caseDir()) / "energyBudgetCompare.png");
        return 0;
    });
}
