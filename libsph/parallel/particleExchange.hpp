// Particles between ranks (docs/parallel.md): migration to the owner of their position, and halo
// copies, the particles of other ranks within a width of this rank's box, appended after this
// rank's own and refreshed from their owners without moving anything else.
#pragma once
#include "core/particleSet.hpp"
#include "parallel/communicator.hpp"
#include "parallel/decomposition.hpp"

#include <cstdint>
#include <vector>

namespace sph {

// The bytes of the particles `indices` of `set`: the names of its named fields, then every field
// of each particle.
template <int D> std::vector<char> packParticles(const ParticleSet<D>& set, const std::vector<std::size_t>& indices);
// Appends the particles packed in `bytes` to `set` (a named field the set lacks is added, zero for
// the particles it had).
template <int D> void unpackParticles(ParticleSet<D>& set, const std::vector<char>& bytes);

// Sends the particles whose owner (decomposition.owner of their position) is another rank to that
// rank and appends the ones sent here: afterwards `set` holds exactly this rank's particles, its
// own in their order, then the arrivals by rank. Returns how many left this rank. Collective.
template <int D> std::size_t migrate(const Communicator& comm, const Decomposition<D>& decomposition, ParticleSet<D>& set);

// Which own particles went to which rank as halo copies, and where the copies from each rank are:
// by id, and by local index (which follow the set's reordering, reordered()).
class HaloPlan {
public:
    std::vector<std::vector<std::int64_t>> sendIds;      // [rank]: ids of own particles copied there
    std::vector<std::vector<std::int64_t>> receiveIds;   // [rank]: ids of the copies from there
    // After the set was reordered by `order` (new k takes old order[k]).
    void reordered(const std::vector<std::size_t>& order);
    // The plan's indices as appendHalo made them (own particles kept in place, copies appended).
    void setIndices(std::vector<std::vector<std::size_t>> send, std::vector<std::vector<std::size_t>> receive);
    [[nodiscard]] const std::vector<std::vector<std::size_t>>& sendIndex() const { return sendIndex_; }
    [[nodiscard]] const std::vector<std::vector<std::size_t>>& receiveIndex() const { return receiveIndex_; }
    [[nodiscard]] std::size_t copiesReceived() const;

private:
    std::vector<std::vector<std::size_t>> sendIndex_, receiveIndex_;
};

// Appends to every rank's `set` (of its own particles only) copies of the other ranks' particles
// closer than `width` to its box (nearest periodic image). Collective. The plan's indices are those
// of the set as it is on return (own particles first, then the copies by rank).
template <int D>
HaloPlan appendHalo(const Communicator& comm, const Decomposition<D>& decomposition, ParticleSet<D>& set, double width);

// Position, velocity and density alone (what an RK stage changes): the sizes known from the plan,
// one round of messages to the ranks concerned.
template <int D> void updateHaloState(const Communicator& comm, const HaloPlan& plan, ParticleSet<D>& set);

// The same for arrays of one element per local particle (values, bytes per element; trivially
// copyable), all of them in one round.
struct HaloValues {
    void* values = nullptr;
    std::size_t bytes = 0;
};
void updateHaloValues(const Communicator& comm, const HaloPlan& plan, const std::vector<HaloValues>& arrays);

// Removes the halo copies: keeps the particles whose index `keep` marks (own particles), in order.
template <int D> void keepParticles(ParticleSet<D>& set, const std::vector<std::uint8_t>& keep);

} // namespace sph
