// system/sphSchemes: which of the five models runs, and h/dx. The model-specific
// sub-dictionaries (deltaSPH, les, shifting, riemann) are read by the solver, only for the
// chosen model.
#pragma once
#include "boundary/wallVelocity.hpp"
#include "dictionary/dictionary.hpp"

#include <string>
#include <vector>

namespace sph {

struct SchemeSettings {
    std::string model = "deltaSPH";
    double hdx = 2.0;   // h / dx (docs/theory.md "The equations as composed terms")
    // wallGuard on|off: a fluid particle found beyond the first wall-particle layer (dx/2 beyond a
    // face of the tank) at the end of a step is put back (mirrored) with its velocity into the
    // wall removed (docs/theory.md).
    bool wallGuard = true;
    // wallVelocity noSlip|freeSlip, or { default noSlip; zMin freeSlip; ... } per face: the ghost
    // velocity of the wall particles in the viscous term and the velocity gradient
    // (boundary/wallVelocity.hpp).
    WallVelocitySetting wallVelocity;
    // freeSurfaceUpdate step|stage: the free-surface detection (flags, normals, the hybrid
    // gradient's inner particles) once per time step, at its first RK stage, or at every stage
    // (docs/theory.md, "Free-surface flags and the order in time").
    bool freeSurfaceEveryStage = false;
};

// The model names of architecture.md, Table I, in that order.
[[nodiscard]] const std::vector<std::string>& modelNames();
[[nodiscard]] const std::vector<std::string>& schemeSettingsKeys();

[[nodiscard]] SchemeSettings readSchemeSettings(const Dictionary& dict);

} // namespace sph
