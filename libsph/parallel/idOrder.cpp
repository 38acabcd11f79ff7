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

// The positions k of `members` by increasing ids[members[k]] (ties by position).
std::vector<std::size_t> orderById(const std::vector<std::int64_t>& ids, const std::vector<std::size_t>& members)
{
    std::vector<std::size_t> order(members.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return ids[members[a]] < ids[members[b]]; });
    for (std::size_t& k : order) k = members[k];
    return order;
}

std::vector<std::size_t> orderById(const std::vector<std::int64_t>& ids)
{
    std::vector<std::size_t> all(ids.size());
    std::iota(all.begin(), all.end(), std::size_t{0});
    return orderById(ids, all);
}

// The particles `indices` of `set`, in that order, field by field.
template <int D> ParticleSet<D> selected(const ParticleSet<D>& set, const std::vector<std::size_t>& indices)
{
    auto pick = [&](const auto& from, auto& to) {
        to.resize(indices.size());
        for (std::size_t k = 0; k < indices.size(); ++k) to[k] = from[indices[k]];
    };
    ParticleSet<D> out;
    pick(set.position, out.position);
    pick(set.velocity, out.velocity);
    pick(set.density, out.density);
    pick(set.pressure, out.pressure);
    pick(set.mass, out.mass);
    pick(set.kind, out.kind);
    pick(set.id, out.id);
    for (const auto& [name, f] : set.scalarFields) pick(f, out.scalarFields[name]);
    for (const auto& [name, f] : set.vectorFields) pick(f, out.vectorFields[name]);
    return out;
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

template <int D>
ParticleSet<D> idOrderBlock(const Communicator& comm, const ParticleSet<D>& set, const std::vector<std::size_t>& members,
                            IdBlock& rows)
{
    const std::vector<std::size_t> order = orderById(set.id, members);
    ParticleSet<D> block;
    if (!comm.parallel()) {
        block = selected<D>(set, order);
    } else {
        // Sent to the rank of each id's interval, this rank's own share kept in place.
        const std::vector<std::int64_t> cuts = splitters(comm, set.id, order);
        std::vector<std::vector<std::size_t>> to(std::size_t(comm.size()));
        for (std::size_t i : order) to[std::size_t(destination(cuts, set.id[i]))].push_back(i);
        std::vector<std::vector<char>> outgoing(to.size());
        for (std::size_t r = 0; r < to.size(); ++r)
            if (int(r) != comm.rank()) outgoing[r] = packParticles<D>(set, to[r]);
        ParticleSet<D> arrived = selected<D>(set, to[std::size_t(comm.rank())]);
        for (const auto& bytes : comm.exchange(outgoing)) unpackParticles<D>(arrived, bytes);
        block = selected<D>(arrived, orderById(arrived.id));
    }
    const std::vector<std::int64_t> counts = comm.allGather(std::vector<std::int64_t>{std::int64_t(block.size())});
    rows = IdBlock{0, block.size(), 0};
    for (int r = 0; r < comm.size(); ++r) {
        if (r < comm.rank()) rows.first += std::uint64_t(counts[std::size_t(r)]);
        rows.total += std::uint64_t(counts[std::size_t(r)]);
    }
    return block;
}

template <int D> IdBlock sortIntoIdBlocks(const Communicator& comm, ParticleSet<D>& set)
{
    std::vector<std::size_t> all(set.size());
    std::iota(all.begin(), all.end(), std::size_t{0});
    IdBlock rows;
    set = idOrderBlock<D>(comm, set, all, rows);
    return rows;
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

template ParticleSet<2> idOrderBlock<2>(const Communicator&, const ParticleSet<2>&, const std::vector<std::size_t>&,
                                        IdBlock&);
template ParticleSet<3> idOrderBlock<3>(const Communicator&, const ParticleSet<3>&, const std::vector<std::size_t>&,
                                        IdBlock&);
template IdBlock sortIntoIdBlocks<2>(const Communicator&, ParticleSet<2>&);
template IdBlock sortIntoIdBlocks<3>(const Communicator&, ParticleSet<3>&);

} // namespace sph
