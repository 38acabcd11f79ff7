// The diffusive parts of the Riemann-SPH fluxes (docs/riemannSPH.md). The linearised (acoustic) Riemann problem along the pair i (left) -> j (right),
// e = r_ji / |r_ji|, U = u.e, equal impedance Z = rho0 c0, has the star states
//   U* = (U_L + U_R)/2 + (p_L - p_R) / (2Z),   p* = (p_L + p_R)/2 + Z beta (U_L - U_R) / 2,
// and with constant masses
//   drho_i/dt = 2 rho_i sum_j (u_i - u*_ij) . grad_i W_ij V_j,  du_i/dt = -(2/rho_i) sum_j p*_ij grad_i W_ij V_j,
// u*_ij = U* e + the mean tangential velocity. With the centred parts taken at the particle
// values (CentredContinuity, ConservativePressureGradient / HybridPressureGradient), the rest is
//   Theta^rho_i = (rho_i / Z) sum_j (p_R - p_L) (e . grad_i W_ij) V_j           (e . grad_i W_ij = |W'| >= 0)
//   Theta^u_i   = (Z / rho_i) sum_j beta_ij (U_R - U_L) grad_i W_ij V_j
// with the jumps p_R - p_L, U_R - U_L of the MUSCL states (slopeLimiter.hpp). Among fluid
// particles both pair fluxes are antisymmetric, and each jump has the sign of the particle
// difference, so the powers sum_i (m_i p_i / rho_i^2) Theta^rho_i and sum_i m_i u_i . Theta^u_i are
// non-positive pair by pair (the energy budget can evaluate them with these terms alone).
#pragma once
#include "stage/energyRole.hpp"
#include "stage/needs.hpp"
#include "stage/stageFields.hpp"
#include "terms/slopeLimiter.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

// Pressure (density) diffusion Theta^rho. Wall particles take part with their Adami pressure
// and, having no gradient of their own, with the fluid particle's (as DeltaDensityDiffusion).
// MUSCL on p = c0^2 (rho - rho0): grad p = c0^2 <grad rho>^L.
template <int D, class Limiter> class RiemannDensityDiffusion {
public:
    static constexpr Needs needs = Limiter::reconstructs ? Needs::densityGradient : Needs::none;
    static constexpr EnergyRole energyRole = EnergyRole::numerical;
    static constexpr const char* energyName = "riemannDensity";
    struct Sum {
        double diffusion = 0.0;
    };

    RiemannDensityDiffusion(double rho0, double c0) : invZ_(1.0 / (rho0 * c0)), c02_(c0 * c0) {}

    void pair(const StageFields<D>& f, std::size_t i, const PairGeometry<D>& g, Sum& s) const
    {
        const std::size_t j = g.j;
        const double d = f.pressure[j] - f.pressure[i];
        double jump = d;
        if constexpr (Limiter::reconstructs) {
            const double m = f.fluidMask[j];
            const Vec<D> gradJ = m * f.densityGradient[j] + (1.0 - m) * f.densityGradient[i];
            // grad p . r_ji = -c0^2 <grad rho> . r_ij
            jump = limitedJump<Limiter>(d, -c02_ * f.densityGradient[i].dot(g.rij), -c02_ * gradJ.dot(g.rij));
        }
        s.diffusion += jump * g.gradW.norm() * f.volume[j];
    }
    void finish(const StageFields<D>& f, std::size_t i, const Sum& s, Rates<D>& out) const
    {
        out.drhodt[i] += f.density[i] * invZ_ * s.diffusion;
    }

private:
    double invZ_;
    double c02_;
};

// The low-dissipation switch on the velocity jump of p* (docs/riemannSPH.md):
// beta_ij = min(1, floor + eta max(sign (U_L - U_R), 0) / c0), U_L - U_R > 0 when the pair approaches.
//   off:         floor 1            -> beta = 1 (the classical acoustic solver)
//   compression: floor 0, sign +1   -> Zhang-Hu-Adams as read by jax_sph and SPHinXsys' InterfaceState
//   expansion:   floor 0, sign -1   -> SPHinXsys' DissipativePJump (the default, docs/theory.md)
// Branch-free in the pair: the reading is three constants chosen once.
struct DissipationSwitch {
    double floor = 1.0;
    double sign = 1.0;
    double etaOverC0 = 0.0;

    [[nodiscard]] double beta(double approach) const
    {
        return std::min(1.0, floor + etaOverC0 * std::max(sign * approach, 0.0));
    }
};

// Velocity (momentum) diffusion Theta^u, among fluid particles only: a wall particle carries no
// velocity a normal Riemann problem could use (its velocity is the wall's, its viscous velocity
// the no-slip ghost), and with either the e (x) e weight of the pair would act on the tangential
// velocity as a drag of viscosity ~ c0 h (docs/theory.md). MUSCL on u.e with the renormalised
// velocity gradient: grad(u.e) . r_ji = e . (grad u) r_ji.
template <int D, class Limiter> class RiemannVelocityDiffusion {
public:
    static constexpr Needs needs = Limiter::reconstructs ? Needs::velocityGradient : Needs::none;
    static constexpr EnergyRole energyRole = EnergyRole::numerical;
    static constexpr const char* energyName = "riemannVelocity";
    struct Sum {
        Vec<D> diffusion = Vec<D>::Zero();
    };

    RiemannVelocityDiffusion(double rho0, double c0, DissipationSwitch dissipationSwitch)
        : z_(rho0 * c0), switch_(dissipationSwitch)
    {
    }

    void pair(const StageFields<D>& f, std::size_t i, const PairGeometry<D>& g, Sum& s) const
    {
        const std::size_t j = g.j;
        const Vec<D> e = g.rij / -g.r;   // from i to j
        const double d = (f.velocity[j] - f.velocity[i]).dot(e);   // U_R - U_L of the particles
        double jump = d;
        if constexpr (Limiter::reconstructs) {
            const Vec<D> rji = -g.rij;
            jump = limitedJump<Limiter>(d, e.dot(f.velocityGradient[i] * rji), e.dot(f.velocityGradient[j] * rji));
        }
        const double beta = switch_.beta(-d);
        s.diffusion += (f.fluidMask[j] * beta * jump * f.volume[j]) * g.gradW;
    }
    void finish(const StageFields<D>& f, std::size_t i, const Sum& s, Rates<D>& out) const
    {
        out.dudt[i] += (z_ / f.density[i]) * s.diffusion;
    }

private:
    double z_;
    DissipationSwitch switch_;
};

} // namespace sph
