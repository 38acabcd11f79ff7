// The powers of the discrete energy balance at one RK stage (docs/theory.md "Discrete energy balance",
// docs/theory.md "Discrete energy balance"), from the stage's own fields:
//   part k of the model (stage/energyRole.hpp):
//       P_k = sum_i m_i [u_i . (du_i/dt)_k + (p_i / rho_i^2) (drho_i/dt)_k]      (fluid i)
//   P_NF    = -sum_i m_i a_tank(t) . u_i
//   P_shift = -sum_i m_i g . du_i        (particles move with u + du: the potential energy's share of du)
//   P_omega = -sum_i rho0 (nu + nu_T,i) |curl u_i|^2 V_i    (renormalised curl; nu_T when les is on)
//   P_omega,wall = the part of P_omega from the fluid particles with a wall particle inside their
//             support (their curl sees the walls' ghost velocities; docs/results/heaveSloshing.md)
//   P_omega,eddy = -sum_i rho0 nu_T,i |curl u_i|^2 V_i, the eddy viscosity's part of P_omega
// With these, d(EK + EP + EC)/dt = P_NF + sum_k P_k + P_shift holds exactly for the semi-discrete
// equations; P_V = sum of the viscous parts, P_wall = sum of the exchange parts (the work of the
// wall particles' pressure: the exchange parts cancel among fluid particles), and
// P_N = sum of the numerical parts + P_wall + P_shift.
#pragma once
#include "solver/stageObserver.hpp"
#include "stage/energyRole.hpp"

#include <cstdint>
#include <vector>

namespace sph {

struct StagePowers {
    double nonInertial = 0.0;
    double viscous = 0.0;
    double enstrophy = 0.0;
    double enstrophyWall = 0.0;   // the part of enstrophy from fluid particles next to a wall
    double enstrophyEddy = 0.0;   // the part of enstrophy the eddy viscosity nu_T does
    double wall = 0.0;
    double shift = 0.0;
    std::vector<double> parts;   // P_k, one per energy part of the model (all roles)

    // P_N: numerical parts + wall + shift.
    [[nodiscard]] double numerical(const std::vector<EnergyPart>& list) const;
};

template <int D> class EnergyPowers {
public:
    // Evaluates the model's energy parts (one extra neighbour pass), the vorticity and the sums.
    [[nodiscard]] StagePowers compute(const StageState<D>& s);

private:
    std::vector<Rates<D>> rates_;
    std::vector<EnergyPart> parts_;
    std::vector<Mat<D>> L_, gradient_;
    std::vector<unsigned char> nearWall_;
};

// sum_i m_i [u_i . dudt_i + (p_i / rho_i^2) drhodt_i] over fluid particles.
template <int D>
[[nodiscard]] double partPower(const StageFields<D>& f, const std::vector<double>& mass, const Rates<D>& rates,
                               const std::uint8_t* own = nullptr);

} // namespace sph
