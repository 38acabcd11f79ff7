// The particles of a parallel run on one rank (docs/parallel.md): this rank's own particles (by the
// decomposition of the domain) and halo copies of the other ranks' particles within the skinned
// kernel support of its box. The copies take their owners' position, velocity and density after
// every RK stage, and every pass whose results a neighbour reads (wall filling, gradients,
// free-surface flags, shift) refreshes those results on the copies (HaloRefresh): an own
// particle then sees the neighbours, values and order of a serial run, and its rates are the
// serial run's bit for bit (within a cell the particles go by id on every rank; the cells are the
// case's).
#pragma once
#include "core/particleSet.hpp"
#include "neighbour/cellList.hpp"
#include "parallel/communicator.hpp"
#include "parallel/decomposition.hpp"
#include "parallel/idOrder.hpp"
#include "parallel/particleExchange.hpp"
#include "stage/haloRefresh.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace sph {

template <int D> class RankDistribution : public HaloRefresh {
public:
    // The decomposition is made again when max / mean of the ranks' fluid particles exceeds it.
    static constexpr double rebalanceThreshold = 1.2;

    RankDistribution(const Communicator& comm, const Box<D>& domain, const std::array<bool, D>& periodic,
                     double haloWidth);

    // From this rank's share of the state (every particle on one rank: the rows a rank read of the
    // start file): the decomposition made, the particles sent to their owners, the halo copies
    // added. Collective.
    void distribute(ParticleSet<D>& set);
    // At a step's start: the copies dropped, the decomposition rebalanced when needed, particles
    // that left this rank's box migrated, the copies added again. Returns a line for the log when
    // it rebalanced (empty otherwise). Collective.
    std::string redistribute(ParticleSet<D>& set, double time);
    // After the set was reordered by `order` (new k takes old order[k]).
    void reordered(const std::vector<std::size_t>& order);
    // The copies take their owners' position, velocity and density (after an RK stage). Collective.
    void refreshCopies(ParticleSet<D>& set) const;
    // The copies take their owners' values of the arrays, in one round (HaloRefresh). Collective.
    void refresh(std::initializer_list<HaloArray> arrays) const override;

    [[nodiscard]] bool owns(std::size_t i) const { return own_[i] != 0; }
    [[nodiscard]] const std::vector<std::uint8_t>& own() const { return own_; }
    [[nodiscard]] const Communicator& comm() const { return comm_; }
    [[nodiscard]] const Decomposition<D>& decomposition() const { return decomposition_; }
    [[nodiscard]] std::size_t copies() const { return plan_.copiesReceived(); }
    // Every rank's own particles on rank `root`, by id (empty elsewhere). Collective.
    [[nodiscard]] ParticleSet<D> gather(const ParticleSet<D>& set, int root) const;
    // This rank's block of the global id order of the own particles (the rows it writes of a
    // particles.h5, parallel/idOrder.hpp). Collective.
    [[nodiscard]] ParticleSet<D> idOrderBlock(const ParticleSet<D>& set, IdBlock& rows) const;

private:
    void addCopies(ParticleSet<D>& set);
    Communicator comm_;
    Box<D> domain_;
    std::array<bool, D> periodic_;
    double haloWidth_;
    Decomposition<D> decomposition_;
    HaloPlan plan_;
    std::vector<std::uint8_t> own_;
};

} // namespace sph
