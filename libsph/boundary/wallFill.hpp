// Wall (dummy) particles filled every stage from the nearby fluid (Adami, Hu, Adams 2012;
// docs/theory.md "Walls"), in the tank frame where walls are at rest:
// p_w = max(0, [sum_f p_f W_wf + g_eff . sum_f rho_f r_wf W_wf] / sum_f W_wf), rho_w = rho0 + p_w / c0^2,
// the ghost velocity of the viscous term from u~ = sum_f u_f W_wf / sum_f W_wf by the wall
// velocity rule (no-slip -u~, or free-slip, boundary/wallVelocity.hpp); the wall velocity used by
// continuity and pressure stays 0.
#pragma once
#include "boundary/wallVelocity.hpp"
#include "core/particleSet.hpp"
#include "kernel/wendlandC2.hpp"
#include "neighbour/cellList.hpp"
#include "physics/fluidProperties.hpp"

#include <vector>

namespace sph {

// The wall particles with fluid within the cell list's radius 2h at the last rebuild (the only
// ones that can see fluid during the step); the others are set to p = 0, rho = rho0, u = 0.
template <int D>
[[nodiscard]] std::vector<std::size_t> wallsNearFluid(ParticleSet<D>& set, std::vector<Vec<D>>& viscousVelocity,
                                                      const CellList<D>& cells, const FluidProperties<D>& fluid);

// Fills the listed wall particles from the fluid within the kernel support.
template <int D>
void fillWalls(ParticleSet<D>& set, std::vector<Vec<D>>& viscousVelocity, const std::vector<std::size_t>& walls,
               const CellList<D>& cells, const WendlandC2<D>& kernel, const FluidProperties<D>& fluid,
               const Vec<D>& gEff, const WallVelocityRule<D>& wallVelocity);

// The ghost velocities alone (post-processing, from a written state: pressure and density as
// stored): for each wall particle with fluid within the kernel support, the rule applied to the
// Shepard average of the fluid velocity; the others get 0. Fluid particles get their velocity.
template <int D>
[[nodiscard]] std::vector<Vec<D>> wallGhostVelocities(const ParticleSet<D>& set, const CellList<D>& cells,
                                                      const WendlandC2<D>& kernel, const WallVelocityRule<D>& wallVelocity);

} // namespace sph
