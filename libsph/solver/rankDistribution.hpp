// The particles of a parallel run on one rank (docs/parallel.md): this rank's own particles (by the
// decomposition of the domain) and halo copies of the other ranks' particles within
// haloDepth x the skinned support of its box, refreshed from their owners after every RK stage.
//
// Every pass of a stage runs over own particles and copies alike. A pass gives a right value for
// a particle whose neighbours are all present with right values; a copy within one support of the
// halo's outer edge misses neighbours, and its wrong values reach one support further in with
// each pass that reads neighbours' values. The halo is as deep as the longest such chain of the
// model's stage (haloDepth), so every own particle sees the neighbours, values and order of a
// serial run: its rates are those of the serial run bit for bit (within a cell the particles go
// by id on every rank; the cells are the case's).
#pragma once
#include "core/particleSet.hpp"
#include "neighbour/cellList.hpp"
#include "parallel/communicator.hpp"
#include "parallel/decomposition.hpp"
#include "parallel/particleExchange.hpp"
#include "stage/needs.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace sph {

template <int D> class RankDistribution {
public:
    // Supports of halo for a model that needs `needs` (see above). A particle's value is right at
    // distance >= k supports from the halo's edge after a chain of k passes:
    //   2  the wall filling (walls from the fluid), then the pair loop (reads the walls);
    //   3  with a renormalisation pass between them (L, the density and velocity gradients, the
    //      eddy viscosity and diffusivity, free-surface pass 1), whose results of a neighbour the
    //      pair loop reads, or the band (free-surface pass 2: the neighbours' surface flags) that
    //      the particle's own hybrid gradient reads;
    //   4  with the shift, whose value of a neighbour (from its band) the pair loop reads.
    static int haloDepth(Needs needs);
    // The decomposition is made again when max / mean of the ranks' fluid particles exceeds it.
    static constexpr double rebalanceThreshold = 1.2;

    RankDistribution(const Communicator& comm, const Box<D>& domain, const std::array<bool, D>& periodic,
                     double haloWidth, int depth);
    [[nodiscard]] int depth() const { return depth_; }

    // From the whole state (every rank holds every particle): keeps this rank's own particles and
    // adds the halo copies. Collective.
    void distribute(ParticleSet<D>& set);
    // At a step's start: the copies dropped, the decomposition rebalanced when needed, particles
    // that left this rank's box migrated, the copies added again. Returns a line for the log when
    // it rebalanced (empty otherwise). Collective.
    std::string redistribute(ParticleSet<D>& set, double time);
    // After the set was reordered by `order` (new k takes old order[k]).
    void reordered(const ParticleSet<D>& set, const std::vector<std::size_t>& order);
    // The copies take their owners' position, velocity and density (after an RK stage). Collective.
    void refreshCopies(ParticleSet<D>& set) const;

    [[nodiscard]] bool owns(std::size_t i) const { return own_[i] != 0; }
    [[nodiscard]] const std::vector<std::uint8_t>& own() const { return own_; }
    [[nodiscard]] const Communicator& comm() const { return comm_; }
    [[nodiscard]] const Decomposition<D>& decomposition() const { return decomposition_; }
    [[nodiscard]] std::size_t copies() const { return plan_.copiesReceived(); }
    // Every rank's own particles on rank `root`, by id (empty elsewhere). Collective.
    [[nodiscard]] ParticleSet<D> gather(const ParticleSet<D>& set, int root) const;

private:
    void addCopies(ParticleSet<D>& set);
    Communicator comm_;
    Box<D> domain_;
    std::array<bool, D> periodic_;
    double haloWidth_;
    int depth_;
    Decomposition<D> decomposition_;
    HaloPlan plan_;
    std::vector<std::uint8_t> own_;
};

} // namespace sph
