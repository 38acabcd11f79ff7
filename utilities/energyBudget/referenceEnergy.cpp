// dE and its inputs from the case dictionaries (referenceEnergy.hpp).
#include "referenceEnergy.hpp"

#include "core/error.hpp"
#include "physics/motionSettings.hpp"
#include "setup/setupSettings.hpp"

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

// L, H, W of the tank from the case set-up (see the header).
template <int D> void lengthsFromSetup(const Dictionary& setupDict, const Vec<D>& g, ReferenceEnergy& r)
{
    const SetupSettings<D> s = readSetupSettings<D>(setupDict);
    int up = D - 1;   // the axis along -g
    if (g.norm() > 0.0) g.cwiseAbs().maxCoeff(&up);
    const int length = up == 0 ? 1 : 0;
    r.L = s.domainMax[length] - s.domainMin[length];
    r.W = 1.0;
    if constexpr (D == 3) {
        const int width = 3 - up - length;
        r.W = s.domainMax[width] - s.domainMin[width];
    }
    const bool upwards = g.norm() > 0.0 ? g[up] < 0.0 : true;
    double top = -std::numeric_limits<double>::infinity();
    for (const RegionSpec<D>& region : s.regions) {
        if (region.shape != RegionSpec<D>::Shape::box)
            throw Error(s.file + " line " + std::to_string(region.line) + ": region '" + region.name +
                        "' is not a box, so the fluid height H of dE cannot be taken from it; give it as "
                        "`energyBudget { H ...; }` in system/energyBudgetDict");
        top = std::max(top, upwards ? region.max[up] : -region.min[up]);
    }
    if (s.regions.empty()) throw Error(s.file + ": no fluid regions, so the fluid height H of dE is unknown");
    r.H = upwards ? top - s.domainMin[up] : s.domainMax[up] + top;
}

Vec<3> gravity3(const Dictionary& physical, int dimension)
{
    Vec<3> g = Vec<3>::Zero();
    if (!physical.found("g")) return g;
    const std::vector<double> v = physical.get<std::vector<double>>("g");
    for (int a = 0; a < std::min<int>(dimension, static_cast<int>(v.size())); ++a) g[a] = v[static_cast<std::size_t>(a)];
    return g;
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

    const bool needSetup = !(b.found("L") && b.found("H") && b.found("W"));
    if (needSetup) {
        const Dictionary setup = caseDir.read("system/caseSetupDict");
        const int dimension = readSetupDimension(setup);
        const Vec<3> g = gravity3(physical, dimension);
        if (dimension == 2) lengthsFromSetup<2>(setup, Vec<2>(g[0], g[1]), r);
        else lengthsFromSetup<3>(setup, g, r);
        r.lengthsFrom = "system/caseSetupDict";
    } else {
        r.lengthsFrom = "system/energyBudgetDict";
    }
    if (b.found("L")) r.L = b.get<double>("L");
    if (b.found("H")) r.H = b.get<double>("H");
    if (b.found("W")) r.W = b.get<double>("W");
    if (hasBudget && (b.found("L") || b.found("H") || b.found("W")) && needSetup)
        r.lengthsFrom = "system/energyBudgetDict and system/caseSetupDict";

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
