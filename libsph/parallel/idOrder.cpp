// Global id order by sample sort (idOrder.hpp).
#include "parallel/idOrder.hpp"

#include "parallel/particleExchange.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <numeric>

namespace sph {

namespace {

constexpr std::int64_t noId = std::numeric_limits<std::int64_t>::max();

// The indices of `ids` by increasing id (ties by index).
std::vector<std::size_t> orderById(const std::vector<std::int64_t>& ids)
{
    std::vector<std::size_t> order(ids.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });
    return order;
}

// P - 1 ids that cut the id range into one interval per rank, from P regular samples of every
// rank's sorted ids (an empty rank gives noId, which only shifts the cuts upwards).
std::vector<std::int64_t> splitters(const Communicator& comm, const std::vector<std::int64_t>& ids,
                                    const std::vector<std::size_t>& order)
{
    const std::size_t p = std::size_t(comm.size());
    std::vector<std::int64_t> samples(p, noId);
    for (std::size_t k = 0; k < p && !order.empty(); ++k) samples[k] = ids[order[k * order.size() / p]];
    std::vector<std::int64_t> all = comm.allGather(samples);
    std::sort(all.begin(), all.end());
    std::vector<std::int64_t> cuts(p - 1);
    for (std::size_t r = 1; r < p; ++r) cuts[r - 1] = all[r * p];
    return cuts;
}

// The rank of an id's interval: ids below cuts[0] on rank 0, ..., at or above cuts[p - 2] on p - 1.
int destination(const std::vector<std::int64_t>& cuts, std::int64_t id)
{
    return static_cast<int>(std::upper_bound(cuts.begin(), cuts.end(), id) - cuts.begin());
}

} // namespace

template <int D> IdBlock sortIntoIdBlocks(const Communicator& comm, ParticleSet<D>& set)
{
    const std::vector<std::size_t> order = orderById(set.id);
    ParticleSet<D> block;
    for (const auto& [name, f] : set.scalarFields) block.scalarFields[name];
    for (const auto& [name, f] : set.vectorFields) block.vectorFields[name];
    if (!comm.parallel()) {
        unpackParticles<D>(block, packParticles<D>(set, order));
    } else {
        const std::vector<std::int64_t> cuts = splitters(comm, set.id, order);
        std::vector<std::vector<std::size_t>> to(std::size_t(comm.size()));
        for (std::size_t i : order) to[std::size_t(destination(cuts, set.id[i]))].push_back(i);
        std::vector<std::vector<char>> outgoing(to.size());
        for (std::size_t r = 0; r < to.size(); ++r) outgoing[r] = packParticles<D>(set, to[r]);
        ParticleSet<D> arrived;
        for (const auto& [name, f] : set.scalarFields) arrived.scalarFields[name];
        for (const auto& [name, f] : set.vectorFields) arrived.vectorFields[name];
        for (const auto& bytes : comm.exchange(outgoing)) unpackParticles<D>(arrived, bytes);
        unpackParticles<D>(block, packParticles<D>(arrived, orderById(arrived.id)));
    }
    set = std::move(block);
    const std::vector<std::int64_t> counts = comm.allGather(std::vector<std::int64_t>{std::int64_t(set.size())});
    IdBlock b;
    b.count = set.size();
    for (int r = 0; r < comm.size(); ++r) {
        if (r < comm.rank()) b.first += std::uint64_t(counts[std::size_t(r)]);
        b.total += std::uint64_t(counts[std::size_t(r)]);
    }
    return b;
}

std::int64_t sharedId(const Communicator& comm, const std::vector<std::int64_t>& ids)
{
    const std::vector<std::size_t> order = orderById(ids);
    std::vector<std::int64_t> mine;
    if (!comm.parallel()) {
        for (std::size_t i : order) mine.push_back(ids[i]);
    } else {
        const std::vector<std::int64_t> cuts = splitters(comm, ids, order);
        std::vector<std::vector<char>> outgoing(std::size_t(comm.size()));
        for (std::size_t i : order) {
            std::vector<char>& b = outgoing[std::size_t(destination(cuts, ids[i]))];
            b.resize(b.size() + sizeof(std::int64_t));
            std::memcpy(b.data() + b.size() - sizeof(std::int64_t), &ids[i], sizeof(std::int64_t));
        }
        for (const auto& bytes : comm.exchange(outgoing))
            for (std::size_t at = 0; at + sizeof(std::int64_t) <= bytes.size(); at += sizeof(std::int64_t)) {
                std::int64_t id;
                std::memcpy(&id, bytes.data() + at, sizeof id);
                mine.push_back(id);
            }
        std::sort(mine.begin(), mine.end());
    }
    std::int64_t first = noId;   // equal ids meet on one rank: their interval's
    for (std::size_t k = 1; k < mine.size(); ++k)
        if (mine[k] == mine[k - 1]) {
            first = mine[k];
            break;
        }
    std::int64_t shared = noId;
    for (std::int64_t v : comm.allGather(std::vector<std::int64_t>{first})) shared = std::min(shared, v);
    return shared == noId ? -1 : shared;
}

template IdBlock sortIntoIdBlocks<2>(const Communicator&, ParticleSet<2>&);
template IdBlock sortIntoIdBlocks<3>(const Communicator&, ParticleSet<3>&);

} // namespace sph
