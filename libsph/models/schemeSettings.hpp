// system/sphSchemes: which model of the registry runs, and h/dx. The model-specific
// sub-dictionaries (deltaSPH, shifting, riemann, ...) are read by the chosen model's entry of the
// registry (models/modelRegistry.hpp), `les` by every model.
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

// The keys of system/sphSchemes: the core keys and the sub-dictionaries of the models of the
// registry (models/modelRegistry.hpp), whose names are the valid words of `model`.
[[nodiscard]] const std::vector<std::string>& schemeSettingsKeys();

[[nodiscard]] SchemeSettings readSchemeSettings(const Dictionary& dict);

} // namespace sph
