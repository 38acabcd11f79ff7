// The quasi-Lagrangian (ALE) terms of particles moving with u + du (seed Eq. 1; docs/theory.md "The ALE mass flux"):
// continuity  -rho_i sum_j (du_j - du_i).grad_i W_ij V_j + sum_j (rho_j du_j + rho_i du_i).grad_i W_ij V_j
//             (added to the centred term, which carries u: together -rho_i <div(u + du)> + <div(rho du)>),
// momentum    (rho0/rho_i) [ sum_j (u_j (du_j.grad W) + u_i (du_i.grad W)) V_j  - u_i sum_j (du_j - du_i).grad W V_j ]
//             (<div(rho u x du)> - u <div(rho du)>, weakly-compressible rho ~ rho0 as in the public delta-LES code).
#pragma once
#include "stage/energyRole.hpp"
#include "stage/needs.hpp"
#include "stage/stageFields.hpp"

namespace sph {

template <int D> class AleContinuity {
public:
    static constexpr Needs needs = Needs::shifting;
    static constexpr EnergyRole energyRole = EnergyRole::numerical;
    static constexpr const char* energyName = "aleContinuity";
    struct Sum {
        double shiftDivergence = 0.0;   // sum (du_j - du_i).gradW V_j
        double massFlux = 0.0;          // sum (rho_j du_j + rho_i du_i).gradW V_j
    };

    void pair(const StageFields<D>& f, std::size_t i, const PairGeometry<D>& g, Sum& s) const
    {
        const std::size_t j = g.j;
        const Vec<D>& di = f.shiftingVelocity[i];
        const Vec<D>& dj = f.shiftingVelocity[j];
        s.shiftDivergence += (dj - di).dot(g.gradW) * f.volume[j];
        s.massFlux += (f.density[j] * dj + f.density[i] * di).dot(g.gradW) * f.volume[j];
    }
    void finish(const StageFields<D>& f, std::size_t i, const Sum& s, Rates<D>& out) const
    {
        out.drhodt[i] += -f.density[i] * s.shiftDivergence + s.massFlux;
    }
};

template <int D> class AleMomentum {
public:
    static constexpr Needs needs = Needs::shifting;
    static constexpr EnergyRole energyRole = EnergyRole::numerical;
    static constexpr const char* energyName = "aleMomentum";
    struct Sum {
        Vec<D> flux = Vec<D>::Zero();   // sum (u_j (du_j.gradW) + u_i (du_i.gradW)) V_j
        double shiftDivergence = 0.0;   // sum (du_j - du_i).gradW V_j
    };

    explicit AleMomentum(double rho0) : rho0_(rho0) {}

    void pair(const StageFields<D>& f, std::size_t i, const PairGeometry<D>& g, Sum& s) const
    {
        const std::size_t j = g.j;
        const Vec<D>& di = f.shiftingVelocity[i];
        const Vec<D>& dj = f.shiftingVelocity[j];
        s.flux += (f.velocity[j] * dj.dot(g.gradW) + f.velocity[i] * di.dot(g.gradW)) * f.volume[j];
        s.shiftDivergence += (dj - di).dot(g.gradW) * f.volume[j];
    }
    void finish(const StageFields<D>& f, std::size_t i, const Sum& s, Rates<D>& out) const
    {
        out.dudt[i] += (rho0_ / f.density[i]) * (s.flux - f.velocity[i] * s.shiftDivergence);
    }

private:
    double rho0_;
};

} // namespace sph
