// The reference energy of the heave case, dE = rho0 L H W (A Omega)^2 / 2 (seed paper section D;
// case-format.md "energyBudget"), and where each input came from.
//   rho0      constant/physicalProperties
//   A, Omega  constant/motionProperties, type heave: amplitude and 2 pi frequency
//   L, H, W   system/energyBudgetDict `energyBudget { L ...; H ...; W ...; }` when given (each key
//             optional), otherwise the case description of the latest time folder (caseSetup
//             wrote them: L = domain extent along the first horizontal axis, H = fluid height =
//             highest top of the box regions above the floor (along -g), W = 1 m in 2D, the
//             extent along the remaining horizontal axis in 3D).
// The dictionary may also give `amplitude` and `frequency` (cases without heave motion).
#pragma once
#include "case/caseDirectory.hpp"

#include <string>

namespace sph::budget {

struct ReferenceEnergy {
    double rho0 = 0.0, L = 0.0, H = 0.0, W = 0.0, amplitude = 0.0, frequency = 0.0;
    std::string lengthsFrom;   // "system/energyBudgetDict" or "<time>/particles.h5"
    std::string motionFrom;    // "constant/motionProperties" or "system/energyBudgetDict"

    [[nodiscard]] double omega() const;
    [[nodiscard]] double dE() const;          // rho0 L H W (A Omega)^2 / 2
    [[nodiscard]] double period() const { return 1.0 / frequency; }
};

// Throws sph::Error naming what is missing (no heave motion and no amplitude/frequency in
// system/energyBudgetDict; a fluid region that is not a box; ...).
[[nodiscard]] ReferenceEnergy readReferenceEnergy(const CaseDirectory& caseDir);

} // namespace sph::budget
