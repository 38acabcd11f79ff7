// The particles of all ranks in global id order (docs/parallel.md, "Output"): the rows of a
// particles.h5 written by every rank, and the check that no id is held twice. A sample sort: each
// rank's ids sorted, P regular samples of every rank gathered, P - 1 splitters chosen from them,
// each particle sent to the rank of its id's interval, the arrivals sorted by id.
#pragma once
#include "core/particleSet.hpp"
#include "parallel/communicator.hpp"

#include <cstdint>
#include <vector>

namespace sph {

// This rank's rows of the id order: [first, first + count) of `total`.
struct IdBlock {
    std::uint64_t first = 0;
    std::uint64_t count = 0;
    std::uint64_t total = 0;
};

// Moves the particles between the ranks so that every rank holds a block of the global id order,
// sorted by id, rank r's ids below rank r + 1's. Collective; one rank: the set sorted by id.
template <int D> IdBlock sortIntoIdBlocks(const Communicator& comm, ParticleSet<D>& set);

// The same for the particles `members` of every rank's `set` (the others, a rank's halo copies,
// left out), as a new set; `set` is unchanged. Collective.
template <int D>
[[nodiscard]] ParticleSet<D> idOrderBlock(const Communicator& comm, const ParticleSet<D>& set,
                                          const std::vector<std::size_t>& members, IdBlock& rows);

// The smallest id that two particles share over all ranks' `ids`, or -1 (an id is never
// negative in a checked set); the same on every rank. Collective.
[[nodiscard]] std::int64_t sharedId(const Communicator& comm, const std::vector<std::int64_t>& ids);

} // namespace sph
