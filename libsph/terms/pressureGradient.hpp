// Pressure gradients of the momentum equation (seed paper Eq. 2):
// conservative <grad p>^C_i = sum_j (p_i + p_j) grad_i W_ij V_j, du_i/dt -= <grad p>_i / rho_i.
// renormalised <grad p>^L_i and the hybrid <grad p>*_i below.
#pragma once
#include "stage/energyRole.hpp"
#include "stage/needs.hpp"
#include "stage/stageFields.hpp"

#include <tuple>

namespace sph {

template <int D> class ConservativePressureGradient {
public:
    static constexpr Needs needs = Needs::none;
    static constexpr EnergyRole energyRole = EnergyRole::exchange;
    static constexpr const char* energyName = "pressureGradient";
    struct Sum {
        Vec<D> gradient = Vec<D>::Zero();
    };

    void pair(const StageFields<D>& f, std::size_t i, const PairGeometry<D>& g, Sum& s) const
    {
        s.gradient += ((f.pressure[i] + f.pressure[g.j]) * f.volume[g.j]) * g.gradW;
    }
    void finish(const StageFields<D>& f, std::size_t i, const Sum& s, Rates<D>& out) const
    {
        out.dudt[i] -= s.gradient / f.density[i];
    }
};

} // namespace sph

namespace sph {

// Renormalised <grad p>^L_i = L_i sum_j (p_j - p_i) grad_i W_ij V_j (seed Eq. 2): exact for a
// linear pressure, not momentum-conserving.
template <int D> class RenormalisedPressureGradient {
public:
    static constexpr Needs needs = Needs::renormalisation;
    static constexpr EnergyRole energyRole = EnergyRole::numerical;
    static constexpr const char* energyName = "renormalisedPressureGradient";
    struct Sum {
        Vec<D> difference = Vec<D>::Zero();
    };

    void pair(const StageFields<D>& f, std::size_t i, const PairGeometry<D>& g, Sum& s) const
    {
        s.difference += ((f.pressure[g.j] - f.pressure[i]) * f.volume[g.j]) * g.gradW;
    }
    void finish(const StageFields<D>& f, std::size_t i, const Sum& s, Rates<D>& out) const
    {
        out.dudt[i] -= (f.renormalisation[i] * s.difference) / f.density[i];
    }
};

// The pair of the hybrid gradient and of its correction: both sums of every pair, the choice
// between them one per particle, in their finish. `restoring` selects the energy-consistent
// form (HybridPressureGradient).
template <int D> class HybridPressurePair {
public:
    static constexpr Needs needs = Needs::renormalisation | Needs::hybridFlags;
    struct Sum {
        Vec<D> sum = Vec<D>::Zero();          // sum_j (p_i + p_j) grad W V_j
        Vec<D> difference = Vec<D>::Zero();   // sum_j (p_j - p_i) grad W V_j
    };

    explicit HybridPressurePair(bool restoring) : restoring_(restoring) {}

    void pair(const StageFields<D>& f, std::size_t i, const PairGeometry<D>& g, Sum& s) const
    {
        const Vec<D> w = f.volume[g.j] * g.gradW;
        s.sum += (f.pressure[i] + f.pressure[g.j]) * w;
        s.difference += (f.pressure[g.j] - f.pressure[i]) * w;
    }

protected:
    bool restoring_;
};

// The non-conservative part of the hybrid gradient, <grad p>*_i - <grad p>^C_i: for inner particles
// (L_i sum_j (p_j - p_i) gradW V_j - sum_j (p_i + p_j) gradW V_j) / rho_i, 0 elsewhere (with
// `restoring`, HybridPressureGradient's energy-consistent form: (L_i - I) sum_j (p_j - p_i) gradW V_j
// / rho_i). Not a term of any model: the energy part of HybridPressureGradient that breaks the
// exact exchange.
template <int D> class HybridPressureCorrection : public HybridPressurePair<D> {
public:
    using typename HybridPressurePair<D>::Sum;
    static constexpr EnergyRole energyRole = EnergyRole::numerical;
    static constexpr const char* energyName = "hybridPressureCorrection";

    explicit HybridPressureCorrection(bool restoring = false) : HybridPressurePair<D>(restoring) {}

    void finish(const StageFields<D>& f, std::size_t i, const Sum& s, Rates<D>& out) const
    {
        if (!f.renormalisedPressure[i]) return;
        const Vec<D> renormalised = f.renormalisation[i] * s.difference;
        out.dudt[i] -= (this->restoring_ ? Vec<D>(renormalised - s.difference) : Vec<D>(renormalised - s.sum)) /
                       f.density[i];
    }
};

// The conservative part of the hybrid gradient, -<grad p>^C_i / rho_i for every particle, from the
// hybrid pair's own sum: sum_j (p_i + p_j) (V_j grad W) (the order of the products differs from
// ConservativePressureGradient's: the two agree to round-off). Not a term of any model: the energy
// part of HybridPressureGradient whose power the centred continuity cancels.
template <int D> class HybridConservativePart : public HybridPressurePair<D> {
public:
    using typename HybridPressurePair<D>::Sum;
    static constexpr EnergyRole energyRole = EnergyRole::exchange;
    static constexpr const char* energyName = "pressureGradient";

    explicit HybridConservativePart(bool restoring = false) : HybridPressurePair<D>(restoring) {}

    void finish(const StageFields<D>& f, std::size_t i, const Sum& s, Rates<D>& out) const
    {
        out.dudt[i] -= s.sum / f.density[i];
    }
};

// Hybrid <grad p>*_i (seed Eq. 3): renormalised for inner particles with Gamma_i >= 0.95,
// conservative otherwise. Both sums are gathered (HybridPressurePair; one vector add more per
// pair); the choice is one per particle, in finish.
//
// With `restoring` (setting `deltaStarSPH { pressureGradient hybridEnergyConsistent; }`, the
// default; docs/theory.md "delta*-SPH in a still tank") an inner particle takes
//     L_i sum_j (p_j - p_i) grad W V_j  +  2 p_i sum_j grad W V_j,
// i.e. the conservative form with only its difference part renormalised. The centred continuity
// is the negative adjoint of the conservative form (the pressure pair does no work), not of the
// difference form: with the seed's inner form alone the pair injects 2 sum_i V_i p_i u_i . S_i,
// S_i = sum_j grad W V_j (non-zero where the particles are disordered, multiplied by the full
// hydrostatic p_i). The added term removes that source and leaves (L_i - I) <grad p> only.
template <int D> class HybridPressureGradient : public HybridPressurePair<D> {
public:
    using typename HybridPressurePair<D>::Sum;

    explicit HybridPressureGradient(bool restoring = false) : HybridPressurePair<D>(restoring) {}

    void finish(const StageFields<D>& f, std::size_t i, const Sum& s, Rates<D>& out) const
    {
        Vec<D> gradient = s.sum;
        if (f.renormalisedPressure[i]) {
            gradient = f.renormalisation[i] * s.difference;
            if (this->restoring_) gradient += s.sum - s.difference;   // 2 p_i sum_j grad W V_j
        }
        out.dudt[i] -= gradient / f.density[i];
    }
    // Energy parts (stage/energyRole.hpp): the conservative gradient, whose power the centred
    // continuity cancels, and the correction of the inner particles. Both are finished from this
    // term's own sums (partsShareSums: the pair loop sums nothing more for them).
    static constexpr bool partsShareSums = true;
    [[nodiscard]] std::tuple<HybridConservativePart<D>, HybridPressureCorrection<D>> energyParts() const
    {
        return {HybridConservativePart<D>(this->restoring_), HybridPressureCorrection<D>(this->restoring_)};
    }
};

} // namespace sph
