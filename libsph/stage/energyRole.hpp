// How a term's rates enter the discrete energy balance (docs/theory.md "Discrete energy balance", docs/theory.md
// "Discrete energy balance"). The energy budget evaluates a model's terms as "energy parts",
// each with a role; a part's power is sum_i m_i [u_i . (du_i/dt)_part + (p_i / rho_i^2) (drho_i/dt)_part]
// over fluid particles.
//   exchange:  centred continuity and conservative pressure gradient. Among fluid particles their
//              powers cancel exactly (elastic <-> kinetic exchange); what is left is the work of
//              the wall particles' pressure, which the budget reports as its own part of Q_N.
//   viscous:   the laminar / eddy viscous force: P_V.
//   numerical: diffusive and quasi-Lagrangian terms (delta and adaptive diffusion, Riemann
//              Theta^rho and Theta^u, ALE terms, the non-conservative part of the hybrid
//              pressure gradient): P_N.
// A term declares `static constexpr EnergyRole energyRole` and `static constexpr const char*
// energyName`; a term that does not is counted as numerical under the name "unnamed" (so that
// an unclassified term shows in Q_N, never silently in no column).
#pragma once
#include <string>
#include <tuple>

namespace sph {

enum class EnergyRole { exchange, viscous, numerical };

struct EnergyPart {
    std::string name;
    EnergyRole role;
};

template <class Term> constexpr EnergyRole energyRoleOf()
{
    if constexpr (requires { Term::energyRole; }) return Term::energyRole;
    else return EnergyRole::numerical;
}

template <class Term> constexpr const char* energyNameOf()
{
    if constexpr (requires { Term::energyName; }) return Term::energyName;
    else return "unnamed";
}

// The energy parts of one term: the term itself, unless it declares `energyParts()` returning a
// tuple of terms whose rates add up to its own (HybridPressureGradient: conservative gradient +
// its non-conservative correction).
template <class Term> auto energyPartsOf(const Term& term)
{
    if constexpr (requires { term.energyParts(); }) return term.energyParts();
    else return std::tuple<Term>(term);
}

} // namespace sph
