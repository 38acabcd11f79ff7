// StageObserver<D>: something that wants to see every RK4 stage of the solver (the energy
// budget integrates its powers with the stage weights, docs/theory.md "Discrete energy balance"). The solver calls
// it only when one is registered; with none, a step pays one empty-vector test per stage.
#pragma once
#include "core/particleSet.hpp"
#include "kernel/wendlandC2.hpp"
#include "models/model.hpp"
#include "neighbour/cellList.hpp"
#include "physics/fluidProperties.hpp"

namespace sph {

template <int D> class RankDistribution;

// One RK4 stage: the state the stage's rates were evaluated at, and its quadrature weight.
template <int D> struct StageState {
    int stage = 0;                // 0..3; stage 0 starts a step (a retried step starts again at 0)
    double time = 0.0;            // t0 + c_s dt
    double weight = 0.0;          // b_s dt: the integral over the step of a power P is sum_s weight P_s
    const ParticleSet<D>* particles = nullptr;   // the stage state (walls filled)
    const StageFields<D>* fields = nullptr;      // as the model's rates saw them (pre-passes done)
    const CellList<D>* cells = nullptr;
    const WendlandC2<D>* kernel = nullptr;
    const ModelBase<D>* model = nullptr;
    const FluidProperties<D>* fluid = nullptr;
    Vec<D> frameAcceleration = Vec<D>::Zero();   // a_tank(time)
    // Each energy part's rates at this stage (ModelBase::partRates), from the model's own pair
    // loop; null unless an observer asked for them (StageObserver::wantsPartRates).
    const std::vector<Rates<D>>* partRates = nullptr;
    // A parallel run's ranks (null in a serial run): sums take the own particles and add over the ranks.
    const RankDistribution<D>* ranks = nullptr;
};

template <int D> class StageObserver {
public:
    virtual ~StageObserver() = default;
    virtual void stage(const StageState<D>& state) = 0;
    // True: the solver's pair loop also gives each energy part's rates (StageState::partRates).
    [[nodiscard]] virtual bool wantsPartRates() const { return false; }
};

} // namespace sph
