// What a term of the equations needs computed before the pair loop (the per-particle
// pre-passes); a model needs the union of its terms' needs.
#pragma once
#include <cstdint>

namespace sph {

enum class Needs : std::uint32_t {
    none = 0,
    renormalisation = 1u << 0,   // L_i (docs/theory.md "The equations as composed terms")
    densityGradient = 1u << 1,   // <grad rho>^L_i (implies renormalisation)
    kernelValue = 1u << 2,       // W_ij in the pair loop
    inverseDistance = 1u << 3,   // 1 / (r_ij^2 + eta^2) in the pair loop
    velocityGradient = 1u << 4,  // renormalised grad u_i (implies renormalisation)
    eddyViscosity = 1u << 5,     // nu_T,i of the LES closure (implies velocityGradient)
    hybridFlags = 1u << 6,       // which particles use the renormalised pressure gradient (free-surface detection)
    shifting = 1u << 7,          // the shifting velocity du_i (free-surface detection, kernel values)
    adaptiveDiffusivity = 1u << 8,   // delta_i of the delta-LES-SPH diffusion (implies velocityGradient)
};

constexpr Needs operator|(Needs a, Needs b) { return Needs(std::uint32_t(a) | std::uint32_t(b)); }
constexpr bool has(Needs set, Needs flag) { return (std::uint32_t(set) & std::uint32_t(flag)) != 0; }

} // namespace sph
