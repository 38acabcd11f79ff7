// The fields one right-hand-side evaluation reads (StageFields) and writes (Rates), as plain
// arrays indexed by the local (cell-sorted) particle index. Wall particles carry the values
// their wall filling gave them.
#pragma once
#include "core/particleSet.hpp"
#include "core/vec.hpp"

#include <cstdint>
#include <vector>

namespace sph {

template <int D> struct StageFields {
    std::size_t size = 0;
    const Vec<D>* position = nullptr;
    const Vec<D>* velocity = nullptr;         // fluid: u; wall: the wall velocity (0 in the tank frame)
    const Vec<D>* viscousVelocity = nullptr;  // fluid: u; wall: the ghost velocity (boundary/wallVelocity.hpp)
    const double* density = nullptr;
    const double* pressure = nullptr;
    const double* volume = nullptr;           // m / rho
    const double* fluidMask = nullptr;        // 1 fluid, 0 wall: pair terms among fluid only, branch-free
    const Kind* kind = nullptr;
    const Mat<D>* renormalisation = nullptr;  // L_i, when a term needs it
    const Vec<D>* densityGradient = nullptr;  // <grad rho>^L_i, when a term needs it
    const Mat<D>* velocityGradient = nullptr; // (grad u)_i[a][b] = d u_a / d x_b, when a term needs it
    const double* eddyViscosity = nullptr;    // nu_T,i [m^2/s] (walls 0), when a term needs it
    const std::uint8_t* renormalisedPressure = nullptr;  // 1: inner particle with Gamma >= 0.95 (hybrid gradient)
    const Vec<D>* shiftingVelocity = nullptr; // du_i (walls 0), when a term needs it
    const double* diffusivity = nullptr;      // delta_i [m^2/s] of the adaptive diffusion (walls 0)
};

// The stage arrays of a particle set: positions, velocity, density, pressure and kind from `set`,
// the given volumes and fluid mask; the viscous velocity is `viscousVelocity` (default: the
// velocity itself). The optional fields (gradients, flags, shifting, ...) are left unset.
template <int D>
[[nodiscard]] StageFields<D> particleStageFields(const ParticleSet<D>& set, const std::vector<double>& volume,
                                                 const std::vector<double>& fluidMask,
                                                 const Vec<D>* viscousVelocity = nullptr)
{
    StageFields<D> f;
    f.size = set.size();
    f.position = set.position.data();
    f.velocity = set.velocity.data();
    f.viscousVelocity = viscousVelocity ? viscousVelocity : set.velocity.data();
    f.density = set.density.data();
    f.pressure = set.pressure.data();
    f.volume = volume.data();
    f.fluidMask = fluidMask.data();
    f.kind = set.kind.data();
    return f;
}

template <int D> struct Rates {
    std::vector<Vec<D>> dudt;
    std::vector<double> drhodt;

    void resize(std::size_t n)
    {
        dudt.assign(n, Vec<D>::Zero());
        drhodt.assign(n, 0.0);
    }
};

// One neighbour pair as the terms see it: r_ij = r_i - r_j, grad_i W_ij (points from i to j).
template <int D> struct PairGeometry {
    std::size_t j;
    Vec<D> rij;
    double r2;
    double r;          // |r_ij| = sqrt(r2)
    Vec<D> gradW;
    double w;          // W_ij, only filled when a term needs it (Needs::kernelValue)
    double invR2;      // 1 / (r^2 + eta^2), eta^2 = 0.01 h^2 keeping coincident particles finite
                       // (Needs::inverseDistance)
};

// eta^2 / h^2 of PairGeometry::invR2.
inline constexpr double pairEta2OverH2 = 0.01;

} // namespace sph
