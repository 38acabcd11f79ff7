// delta-SPH density diffusion on the continuity equation (docs/theory.md "The equations as composed terms", Antuono 2010):
// D_i = delta h c0 sum_j psi_ij . grad_i W_ij V_j,
// psi_ij = 2 (rho_j - rho_i) r_ji / |r_ji|^2 - (<grad rho>^L_i + <grad rho>^L_j).
// Wall particles take part with the fluid particle's gradient (docs/theory.md). Among fluid
// particles psi_ij = psi_ji and grad_i W_ij = -grad_j W_ji: the pair flux is antisymmetric.
// (The adaptive delta-LES form below still acts between fluid particles only.)
#pragma once
#include "stage/energyRole.hpp"
#include "stage/needs.hpp"
#include "stage/stageFields.hpp"

namespace sph {

template <int D> class DeltaDensityDiffusion {
public:
    static constexpr Needs needs = Needs::densityGradient | Needs::inverseDistance;
    static constexpr EnergyRole energyRole = EnergyRole::numerical;
    static constexpr const char* energyName = "deltaDiffusion";
    struct Sum {
        double diffusion = 0.0;
    };

    // coefficient = delta h c0 [m^2/s].
    explicit DeltaDensityDiffusion(double coefficient) : coefficient_(coefficient) {}

    void pair(const StageFields<D>& f, std::size_t i, const PairGeometry<D>& g, Sum& s) const
    {
        const std::size_t j = g.j;
        // A wall particle carries the density of the hydrostatic continuation of the fluid
        // (Adami filling) and takes the fluid particle's own gradient, so that a linear density
        // field gives psi.gradW summing to ~0 over the full support next to a wall too.
        const double m = f.fluidMask[j];
        const Vec<D> gradJ = m * f.densityGradient[j] + (1.0 - m) * f.densityGradient[i];
        const Vec<D> psi = (-2.0 * (f.density[j] - f.density[i]) * g.invR2) * g.rij - (f.densityGradient[i] + gradJ);
        s.diffusion += psi.dot(g.gradW) * f.volume[j];
    }
    void finish(const StageFields<D>&, std::size_t i, const Sum& s, Rates<D>& out) const
    {
        out.drhodt[i] += coefficient_ * s.diffusion;
    }

private:
    double coefficient_;
};

} // namespace sph

namespace sph {

// delta-LES-SPH adaptive diffusion (docs/theory.md "LES closure"): D_i = sum_j delta_ij psi_ij . grad_i W_ij V_j,
// delta_ij the harmonic mean of delta_i = (C_delta l)^2 ||D_i|| (0 when both vanish); fluid pairs only.
template <int D> class AdaptiveDensityDiffusion {
public:
    static constexpr Needs needs = Needs::densityGradient | Needs::inverseDistance | Needs::adaptiveDiffusivity;
    static constexpr EnergyRole energyRole = EnergyRole::numerical;
    static constexpr const char* energyName = "adaptiveDiffusion";
    struct Sum {
        double diffusion = 0.0;
    };

    void pair(const StageFields<D>& f, std::size_t i, const PairGeometry<D>& g, Sum& s) const
    {
        const std::size_t j = g.j;
        const double di = f.diffusivity[i], dj = f.diffusivity[j];
        const double sum = di + dj;
        const double deltaIJ = sum > 0.0 ? 2.0 * di * dj / sum : 0.0;
        const Vec<D> psi = (-2.0 * (f.density[j] - f.density[i]) * g.invR2) * g.rij -
                           (f.densityGradient[i] + f.densityGradient[j]);
        s.diffusion += deltaIJ * f.fluidMask[j] * psi.dot(g.gradW) * f.volume[j];
    }
    void finish(const StageFields<D>&, std::size_t i, const Sum& s, Rates<D>& out) const
    {
        out.drhodt[i] += s.diffusion;
    }
};

} // namespace sph
