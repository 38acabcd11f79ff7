// Laminar viscous force, Monaghan-Cleary form (numerics.md section 4):
// du_i/dt = (rho0 / rho_i) K nu sum_j pi_ij grad_i W_ij V_j, pi_ij = u_ij . r_ij / (r^2 + eta^2),
// K = 2 (d + 2). Walls enter with their ghost velocity (no-slip or free-slip,
// boundary/wallVelocity.hpp). Left out of a model when nu = 0.
#pragma once
#include "models/energyRole.hpp"
#include "models/needs.hpp"
#include "models/stageFields.hpp"

namespace sph {

template <int D> class LaminarViscousForce {
public:
    static constexpr Needs needs = Needs::inverseDistance;
    static constexpr EnergyRole energyRole = EnergyRole::viscous;
    static constexpr const char* energyName = "viscous";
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

// Laminar + LES eddy viscosity (numerics.md sections 3b, 4): as above with nu -> nu + nu_T,ij,
// nu_T,ij = 2 nu_T,i nu_T,j / (nu_T,i + nu_T,j) (harmonic mean, 0 when both vanish; walls carry
// nu_T = 0, so the eddy viscosity fades at walls).
template <int D> class EddyViscousForce {
public:
    static constexpr Needs needs = Needs::inverseDistance | Needs::eddyViscosity;
    static constexpr EnergyRole energyRole = EnergyRole::viscous;
    static constexpr const char* energyName = "viscous";
    static constexpr double K = 2.0 * (D + 2);
    struct Sum {
        Vec<D> force = Vec<D>::Zero();
    };

    EddyViscousForce(double nu, double rho0) : nu_(nu), factor_(K * rho0) {}

    void pair(const StageFields<D>& f, std::size_t i, const PairGeometry<D>& g, Sum& s) const
    {
        const double ti = f.eddyViscosity[i], tj = f.eddyViscosity[g.j];
        const double sum = ti + tj;
        const double nuT = sum > 0.0 ? 2.0 * ti * tj / sum : 0.0;
        const double pi = (f.viscousVelocity[i] - f.viscousVelocity[g.j]).dot(g.rij) * g.invR2;
        s.force += ((nu_ + nuT) * pi * f.volume[g.j]) * g.gradW;
    }
    void finish(const StageFields<D>& f, std::size_t i, const Sum& s, Rates<D>& out) const
    {
        out.dudt[i] += (factor_ / f.density[i]) * s.force;
    }

private:
    double nu_;
    double factor_;
};

} // namespace sph
