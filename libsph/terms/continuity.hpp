// Centred continuity term: d(rho_i)/dt = -rho_i sum_j (u_j - u_i) . grad_i W_ij V_j
// (docs/theory.md "The equations as composed terms", first term). Walls enter with their wall velocity.
#pragma once
#include "stage/energyRole.hpp"
#include "stage/needs.hpp"
#include "stage/stageFields.hpp"

namespace sph {

template <int D> class CentredContinuity {
public:
    static constexpr Needs needs = Needs::none;
    static constexpr EnergyRole energyRole = EnergyRole::exchange;
    static constexpr const char* energyName = "centredContinuity";
    struct Sum {
        double divergence = 0.0;
    };

    void pair(const StageFields<D>& f, std::size_t i, const PairGeometry<D>& g, Sum& s) const
    {
        s.divergence += (f.velocity[g.j] - f.velocity[i]).dot(g.gradW) * f.volume[g.j];
    }
    void finish(const StageFields<D>& f, std::size_t i, const Sum& s, Rates<D>& out) const
    {
        out.drhodt[i] -= f.density[i] * s.divergence;
    }
};

} // namespace sph
