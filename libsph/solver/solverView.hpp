// What function objects and analysis see of the solver after a step: the particles (in the
// current local order), the neighbour structure valid for them, the kernel and the physics.
#pragma once
#include "core/particleSet.hpp"
#include "kernel/wendlandC2.hpp"
#include "neighbour/cellList.hpp"
#include "physics/fluidProperties.hpp"

#include <cstdint>

namespace sph {

template <int D> class ModelBase;
template <int D> class RankDistribution;

template <int D> struct SolverView {
    double time = 0.0;
    std::int64_t step = 0;
    double dt = 0.0;                         // the step just taken (0 before the first)
    const ParticleSet<D>* particles = nullptr;
    const CellList<D>* cells = nullptr;      // neighbours of particles->position (support >= 2h)
    const WendlandC2<D>* kernel = nullptr;
    const FluidProperties<D>* fluid = nullptr;
    Vec<D> frameAcceleration = Vec<D>::Zero();   // a_tank(t); body force is g - a_tank
    double h = 0.0;
    double dx = 0.0;
    const ModelBase<D>* model = nullptr;     // the model's terms (the energy budget lists its parts)
    // Energy the wall guard removed since the run started [J]: the kinetic energy of the removed
    // wall-normal velocities minus the potential energy (-m g.r) the mirrored positions added.
    double guardEnergy = 0.0;
    // A parallel run's ranks (null in a serial run): `particles` are this rank's own particles and
    // halo copies (ranks->owns(i)); sums over particles take the own ones and add over the ranks.
    const RankDistribution<D>* ranks = nullptr;
};

} // namespace sph
