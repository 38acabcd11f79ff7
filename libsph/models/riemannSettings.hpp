// The Riemann-SPH settings of system/sphSchemes (docs/theory.md "Riemann-SPH", docs/theory.md):
// riemann { limiter vanLeer; lowDissipation expansion; eta 3; }, read for riemannSPH and rhodSPH only.
#pragma once
#include "dictionary/dictionary.hpp"
#include "terms/riemannFluxes.hpp"

#include <string>
#include <vector>

namespace sph {

enum class RiemannLimiter { none, minmod, vanLeer, vanAlbada };

// The readings of the low-dissipation switch on the velocity jump of p* (riemannFluxes.hpp,
// DissipationSwitch): off (beta = 1), compression (dissipation only when a pair approaches, the
// Zhang-Hu-Adams reading of jax_sph and SPHinXsys' InterfaceState), expansion (only when it
// separates, SPHinXsys' DissipativePJump). Default and `on`: expansion, chosen by test
// (docs/theory.md, "Riemann-SPH": off over-damps a standing wave, compression let a particle
// through the floor in the dam break at H/dx = 25).
enum class LowDissipation { off, compression, expansion };

struct RiemannSettings {
    RiemannLimiter limiter = RiemannLimiter::vanLeer;
    LowDissipation lowDissipation = LowDissipation::expansion;
    double eta = 3.0;

    // The switch constants for the speed of sound c0.
    [[nodiscard]] DissipationSwitch dissipationSwitch(double c0) const;
};

// Reads and checks the `riemann` sub-dictionary of `schemes` (all keys optional, unknown keys
// and words rejected with the file, line and valid choices).
[[nodiscard]] RiemannSettings readRiemannSettings(const Dictionary& schemes);

} // namespace sph
