// dE and its inputs from the case dictionaries (referenceEnergy.hpp).
#include "referenceEnergy.hpp"

#include "case/timeFolders.hpp"
#include "core/error.hpp"
#include "io/particleFile.hpp"
#include "physics/motionSettings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace sph::budget {

double ReferenceEnergy::omega() const { return 2.0 * std::numbers::pi * frequency; }

double ReferenceEnergy::dE() const
{
    const double aw = amplitude * omega();
    return 0.5 * rho0 * L * H * W * aw * aw;
}

namespace {

// L, H, W of the tank from the case description of the latest time folder (caseSetup computed
// them from its set-up: core/caseDescription.hpp).
void lengthsFromCase(const CaseDirectory& caseDir, ReferenceEnergy& r)
{
    const std::vector<TimeFolder> folders = listTimeFolders(caseDir.root());
    if (folders.empty())
        throw Error("no time folder in case '" + caseDir.root().string() + "', so the tank's L, H, W of dE are unknown; "
                    "run caseSetup, or give `energyBudget { L ...; H ...; W ...; }` in system/energyBudgetDict");
    const std::string name = folders.back().name + "/particles.h5";
    const io::ParticleFileHeader header = io::readParticleFileHeader(folders.back().path / "particles.h5");
    const CaseDescription& c = requireCaseDescription(header.description, name);
    r.L = c.tankLength;
    r.W = c.tankWidth;
    r.H = c.fluidHeight;
    if (!std::isfinite(r.H))
        throw Error(name + " gives no fluid height H for dE (the set-up's fluid regions are not all boxes); give it as "
                           "`energyBudget { H ...; }` in system/energyBudgetDict");
    r.lengthsFrom = name;
}

} // namespace

ReferenceEnergy readReferenceEnergy(const CaseDirectory& caseDir)
{
    ReferenceEnergy r;
    const Dictionary physical = caseDir.read("constant/physicalProperties");
    r.rho0 = physical.getOrDefault<double>("rho0", 1000.0);
    const Dictionary budgetFile = caseDir.readOptional("system/energyBudgetDict");
    Dictionary empty;
    const bool hasBudget = budgetFile.found("energyBudget");
    if (!budgetFile.entries().empty()) budgetFile.checkKnownKeys({"energyBudget"});
    const Dictionary& b = hasBudget ? budgetFile.subDict("energyBudget") : empty;
    if (hasBudget) b.checkKnownKeys({"L", "H", "W", "amplitude", "frequency"});

    const bool needCase = !(b.found("L") && b.found("H") && b.found("W"));
    if (needCase) lengthsFromCase(caseDir, r);
    else r.lengthsFrom = "system/energyBudgetDict";
    if (b.found("L")) r.L = b.get<double>("L");
    if (b.found("H")) r.H = b.get<double>("H");
    if (b.found("W")) r.W = b.get<double>("W");
    if (hasBudget && (b.found("L") || b.found("H") || b.found("W")) && needCase)
        r.lengthsFrom = "system/energyBudgetDict and " + r.lengthsFrom;

    const MotionSettings motion = readMotionSettings(caseDir.readOptional("constant/motionProperties"));
    if (motion.type == "heave") {
        r.amplitude = motion.amplitude;
        r.frequency = motion.frequency;
        r.motionFrom = "constant/motionProperties";
    }
    if (b.found("amplitude") || b.found("frequency")) {
        r.amplitude = b.getOrDefault<double>("amplitude", r.amplitude);
        r.frequency = b.getOrDefault<double>("frequency", r.frequency);
        r.motionFrom = "system/energyBudgetDict";
    }
    if (!(r.amplitude > 0.0) || !(r.frequency > 0.0))
        throw Error("the reference energy dE = rho L H W (A Omega)^2 / 2 needs the heave amplitude A and frequency f: "
                    "constant/motionProperties has motion type '" + motion.type +
                    "'; give `energyBudget { amplitude ...; frequency ...; }` in system/energyBudgetDict");
    if (!(r.L > 0.0) || !(r.H > 0.0) || !(r.W > 0.0))
        throw Error("the reference energy needs L, H, W > 0 (got L " + std::to_string(r.L) + ", H " + std::to_string(r.H) +
                    ", W " + std::to_string(r.W) + " from " + r.lengthsFrom + ")");
    return r;
}

} // namespace sph::budget
