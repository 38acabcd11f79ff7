// Laminar viscous force, Monaghan-Cleary form (docs/theory.md "The equations as composed terms"):
// du_i/dt = (rho0 / rho_i) K nu sum_j pi_ij grad_i W_ij V_j, pi_ij = u_ij . r_ij / (r^2 + eta^2),
// K = 2 (d + 2). Walls enter with their ghost velocity (no-slip or free-slip,
// boundary/wallVelocity.hpp). Left out of a model when nu = 0.
#pragma once
#include "stage/energyRole.hpp"
#include "stage/needs.hpp"
#include "stage/stageFields.hpp"

#include <cstddef>
#include <tuple>

namespace sph {

template <int D> class LaminarViscousForce {
public:
    static constexpr Needs needs = Needs::inverseDistance;
    static constexpr EnergyRole energyRole = EnergyRole::viscous;
    static constexpr const char* energyName = "laminar";
    static constexpr double K = 2.0 * (D + 2);
    struct Sum {
        Vec<D> force = Vec<D>::Zero();
    };

    LaminarViscousForce(double nu, double rho0) : factor_(K * nu * rho0) {}

    void pair(const StageFields<D>& f, std::size_t i, const PairGeometry<D>& g, Sum& s) const
    {
        const double pi = (f.viscousVelocity[i] - f.viscousVelocity[g.j]).dot(g.rij) * g.invR2;
        s.force += (pi * f.volume[g.j]) * g.gradW;
    }
    void finish(const StageFields<D>& f, std::size_t i, const Sum& s, Rates<D>& out) const
    {
        out.dudt[i] += (factor_ / f.density[i]) * s.force;
    }

private:
    double factor_;
};

} // namespace sph

namespace sph {

// The pair eddy viscosity nu_T,ij = 2 nu_T,i nu_T,j / (nu_T,i + nu_T,j) (harmonic mean, 0 when both
// vanish; walls carry nu_T = 0, so the eddy viscosity fades at walls).
template <int D> double pairEddyViscosity(const StageFields<D>& f, std::size_t i, std::size_t j)
{
    const double ti = f.eddyViscosity[i], tj = f.eddyViscosity[j];
    const double sum = ti + tj;
    return sum > 0.0 ? 2.0 * ti * tj / sum : 0.0;
}

template <int D> class SubGridViscousForce;

// Laminar + LES eddy viscosity (docs/theory.md "LES closure", "The equations as composed terms"): the laminar force with
// nu -> nu + nu_T,ij, one pair evaluation for both. The energy budget evaluates it as its two
// parts, laminar and eddy, whose rates add up to its own.
template <int D> class EddyViscousForce {
public:
    static constexpr Needs needs = Needs::inverseDistance | Needs::eddyViscosity;
    static constexpr EnergyRole energyRole = EnergyRole::viscous;
    static constexpr const char* energyName = "viscous";
    static constexpr double K = 2.0 * (D + 2);
    struct Sum {
        Vec<D> force = Vec<D>::Zero();
    };

    EddyViscousForce(double nu, double rho0) : nu_(nu), rho0_(rho0), factor_(K * rho0) {}

    void pair(const StageFields<D>& f, std::size_t i, const PairGeometry<D>& g, Sum& s) const
    {
        const double pi = (f.viscousVelocity[i] - f.viscousVelocity[g.j]).dot(g.rij) * g.invR2;
        s.force += ((nu_ + pairEddyViscosity(f, i, g.j)) * pi * f.volume[g.j]) * g.gradW;
    }
    void finish(const StageFields<D>& f, std::size_t i, const Sum& s, Rates<D>& out) const
    {
        out.dudt[i] += (factor_ / f.density[i]) * s.force;
    }

    // The eddy part is the remainder (the pair loop sums the laminar part only): the term's
    // rates less the laminar part's, which is SubGridViscousForce's sum to round-off.
    static constexpr bool lastPartIsRemainder = true;
    [[nodiscard]] std::tuple<LaminarViscousForce<D>, SubGridViscousForce<D>> energyParts() const
    {
        return {LaminarViscousForce<D>(nu_, rho0_), SubGridViscousForce<D>(rho0_)};
    }

private:
    double nu_;
    double rho0_;
    double factor_;
};

// The sub-grid part alone: the force above with nu = 0 (nu -> nu_T,ij; 0 + nu_T,ij is exact). Not a
// term of any model's pair loop: the energy budget's share of EddyViscousForce that the eddy
// viscosity does (P_V,eddy).
template <int D> class SubGridViscousForce : public EddyViscousForce<D> {
public:
    static constexpr const char* energyName = "eddy";

    explicit SubGridViscousForce(double rho0) : EddyViscousForce<D>(0.0, rho0) {}
};

} // namespace sph
