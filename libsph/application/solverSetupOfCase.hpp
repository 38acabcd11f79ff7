// The solver's set-up from the case (the start folder's description and state) and the run
// dictionaries: spacing and smoothing length, the domain box and periodic axes, the wall guard
// and the wall velocity rule on the tank's faces, the tank motion.
#pragma once
#include "case/caseDirectory.hpp"
#include "core/caseDescription.hpp"
#include "core/particleSet.hpp"
#include "models/schemeSettings.hpp"
#include "physics/fluidProperties.hpp"
#include "physics/motionSettings.hpp"
#include "solver/controlSettings.hpp"
#include "solver/fluidSolver.hpp"

namespace sph {

template <int D>
[[nodiscard]] SolverSetup<D> solverSetupOfCase(const CaseDescription& description, const StateInfo& start,
                                               const FluidProperties<D>& fluid, const SchemeSettings& schemes,
                                               const ControlSettings& control, const MotionSettings& motion,
                                               const CaseDirectory& caseDir);

} // namespace sph
