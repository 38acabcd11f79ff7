// Builds the initial particle set of caseSetup: fluid regions on the lattice, wall layers
// around the non-periodic faces, initial velocity and pressure, density from the EOS.
#pragma once
#include "core/particleSet.hpp"
#include "physics/fluidProperties.hpp"
#include "setup/setupSettings.hpp"

#include <iosfwd>
#include <string>

namespace sph {

struct SetupSummary {
    std::size_t fluidParticles = 0, wallParticles = 0;
    int wallLayers = 0;
    double dx = 0.0, h = 0.0, particleMass = 0.0;
    double fluidVolume = 0.0, fluidMass = 0.0;   // N dx^d and the sum of the masses
    double memoryBytes = 0.0;                    // estimate for the solver's state
    std::vector<std::pair<std::string, std::size_t>> regionCounts;
};

// Wall layers for the kernel support 2h = 2 hdx dx (the `auto` setting).
[[nodiscard]] int autoWallLayers(double hdx);

// The wall layers of a set-up: 0 without walls, the `layers` setting, or autoWallLayers(hdx).
// caseSetup builds them and the solver bounds its domain with them, so both call this.
template <int D> [[nodiscard]] int wallLayers(const SetupSettings<D>& setup, double hdx)
{
    if (!setup.walls) return 0;
    return setup.wallLayersSetting > 0 ? setup.wallLayersSetting : autoWallLayers(hdx);
}

// The solver's bytes per particle (the state, a saved copy, four RK4 rates of (r, u, rho) and
// per-particle work fields): the memory estimate of SetupSummary.
[[nodiscard]] double solverBytesPerParticle(int dimension);

// A run's bytes per particle with h = hdx dx, a lower estimate: solverBytesPerParticle plus the
// neighbour lists, 9 bytes per neighbour within the support 2h in 2D (pi (2 hdx)^2 of them), 0.5 in
// 3D (4/3 pi (2 hdx)^3); docs/robustness.md has the measured memory it stays below.
[[nodiscard]] double runBytesPerParticle(int dimension, double hdx);

// The particles a set-up would make, from the dictionaries alone (nothing is allocated): the wall
// nodes of the lattice exactly, the fluid ones as the lattice nodes of the regions' bounding
// boxes (at most the interior). Doubles, so that an absurd request stays a number.
struct SetupEstimate {
    double fluidParticles = 0.0, wallParticles = 0.0;
    double bytes = 0.0;   // solverBytesPerParticle x particles
};
template <int D> [[nodiscard]] SetupEstimate estimateSetup(const SetupSettings<D>& setup, double hdx);

// Throws sph::Error (one line naming the file, the estimate and the limit) when the estimate has
// more than `maxParticles` particles (0: no such limit) or needs more than `availableBytes`.
void refuseOversizedSetup(const SetupEstimate& estimate, const std::string& file, double maxParticles,
                          double availableBytes);

// The memory this process may still take [bytes]: MemAvailable of /proc/meminfo, or the room left
// under the address-space limit (ulimit -v) when that is lower; infinity where neither is known.
[[nodiscard]] double availableMemoryBytes();

template <int D>
[[nodiscard]] ParticleSet<D> buildInitialState(const SetupSettings<D>& setup, const FluidProperties<D>& fluid,
                                               double hdx, SetupSummary& summary);

void printSummary(std::ostream& os, const SetupSummary& s, int dimension);

} // namespace sph
