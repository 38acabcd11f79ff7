// Migration and halo copies (particleExchange.hpp).
#include "parallel/particleExchange.hpp"

#include "core/error.hpp"

#include <cstring>

namespace sph {

namespace {

template <class T> void put(std::vector<char>& b, const T& v)
{
    const std::size_t at = b.size();
    b.resize(at + sizeof(T));
    std::memcpy(b.data() + at, &v, sizeof(T));
}

template <class T> T take(const std::vector<char>& b, std::size_t& at)
{
    if (at + sizeof(T) > b.size()) throw Error("particle exchange: a message ends inside a particle");
    T v;
    std::memcpy(&v, b.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
}

// A message starts with the names of the sender's named fields; the receiver adds those it lacks
// (zero for its other particles) and reads the values into the fields of those names.
template <int D> void putHeader(const ParticleSet<D>& set, std::vector<char>& b)
{
    auto names = [&](const auto& fields) {
        put(b, static_cast<std::uint32_t>(fields.size()));
        for (const auto& [name, f] : fields) {
            put(b, static_cast<std::uint32_t>(name.size()));
            b.insert(b.end(), name.begin(), name.end());
        }
    };
    names(set.scalarFields);
    names(set.vectorFields);
}

struct NamedSlots {
    std::vector<std::string> scalars, vectors;
};

template <int D> NamedSlots takeHeader(ParticleSet<D>& set, const std::vector<char>& b, std::size_t& at)
{
    NamedSlots slots;
    auto names = [&](std::vector<std::string>& out) {
        const auto count = take<std::uint32_t>(b, at);
        for (std::uint32_t k = 0; k < count; ++k) {
            const auto length = take<std::uint32_t>(b, at);
            if (at + length > b.size()) throw Error("particle exchange: a message ends inside a field name");
            out.emplace_back(b.data() + at, length);
            at += length;
        }
    };
    names(slots.scalars);
    names(slots.vectors);
    for (const std::string& name : slots.scalars)
        if (!set.scalarFields.count(name)) set.scalarFields[name].assign(set.size(), 0.0);
    for (const std::string& name : slots.vectors)
        if (!set.vectorFields.count(name)) set.vectorFields[name].assign(set.size(), Vec<D>::Zero());
    return slots;
}

// The bytes of one particle after the header's names: id, mass, kind, then the fields.
template <int D> std::size_t particleBytes(std::size_t scalars, std::size_t vectors)
{
    return sizeof(std::int64_t) + sizeof(double) + sizeof(std::uint8_t) + (2 * D + 2 + scalars + D * vectors) * sizeof(double);
}

} // namespace

template <int D> std::vector<char> packParticles(const ParticleSet<D>& set, const std::vector<std::size_t>& indices)
{
    std::vector<char> bytes;
    putHeader<D>(set, bytes);
    std::vector<const std::vector<double>*> scalars;
    std::vector<const std::vector<Vec<D>>*> vectors;
    for (const auto& [name, f] : set.scalarFields) scalars.push_back(&f);
    for (const auto& [name, f] : set.vectorFields) vectors.push_back(&f);
    const std::size_t each = particleBytes<D>(scalars.size(), vectors.size());
    const std::size_t at = bytes.size();
    bytes.resize(at + each * indices.size());
    char* out = bytes.data() + at;
    auto write = [&out](const auto& v) {
        std::memcpy(out, &v, sizeof v);
        out += sizeof v;
    };
    auto writeVec = [&](const Vec<D>& v) {
        for (int a = 0; a < D; ++a) write(v[a]);
    };
    for (std::size_t i : indices) {
        write(set.id[i]);
        write(set.mass[i]);
        write(static_cast<std::uint8_t>(set.kind[i]));
        writeVec(set.position[i]);
        writeVec(set.velocity[i]);
        write(set.density[i]);
        write(set.pressure[i]);
        for (const auto* f : scalars) write((*f)[i]);
        for (const auto* f : vectors) writeVec((*f)[i]);
    }
    return bytes;
}

template <int D> void unpackParticles(ParticleSet<D>& set, const std::vector<char>& bytes)
{
    if (bytes.empty()) return;
    std::size_t at = 0;
    const NamedSlots slots = takeHeader<D>(set, bytes, at);
    const std::size_t each = particleBytes<D>(slots.scalars.size(), slots.vectors.size());
    if ((bytes.size() - at) % each != 0) throw Error("particle exchange: a message ends inside a particle");
    const std::size_t count = (bytes.size() - at) / each;
    std::vector<std::vector<double>*> scalars;
    std::vector<std::vector<Vec<D>>*> vectors;
    for (const std::string& name : slots.scalars) scalars.push_back(&set.scalarFields[name]);
    for (const std::string& name : slots.vectors) vectors.push_back(&set.vectorFields[name]);
    const std::size_t first = set.size();
    set.resize(first + count);   // named fields the message lacks: zero for its particles
    const char* in = bytes.data() + at;
    auto read = [&in](auto& v) {
        std::memcpy(&v, in, sizeof v);
        in += sizeof v;
    };
    auto readVec = [&](Vec<D>& v) {
        for (int a = 0; a < D; ++a) read(v[a]);
    };
    for (std::size_t i = first; i < first + count; ++i) {
        read(set.id[i]);
        read(set.mass[i]);
        std::uint8_t kind = 0;
        read(kind);
        if (kind > static_cast<std::uint8_t>(Kind::wall))
            throw Error("particle exchange: particle id " + std::to_string(set.id[i]) + " arrived with an unknown kind");
        set.kind[i] = static_cast<Kind>(kind);
        readVec(set.position[i]);
        readVec(set.velocity[i]);
        read(set.density[i]);
        read(set.pressure[i]);
        for (auto* f : scalars) read((*f)[i]);
        for (auto* f : vectors) readVec((*f)[i]);
    }
}

template <int D> void keepParticles(ParticleSet<D>& set, const std::vector<std::uint8_t>& keep)
{
    if (keep.size() != set.size()) throw Error("keepParticles: a mask of " + std::to_string(keep.size()) + " for " + std::to_string(set.size()) + " particles");
    std::size_t out = 0;
    for (std::size_t i = 0; i < set.size(); ++i) {
        if (!keep[i]) continue;
        if (out != i) {
            set.position[out] = set.position[i];
            set.velocity[out] = set.velocity[i];
            set.density[out] = set.density[i];
            set.pressure[out] = set.pressure[i];
            set.mass[out] = set.mass[i];
            set.kind[out] = set.kind[i];
            set.id[out] = set.id[i];
            for (auto& [name, f] : set.scalarFields) f[out] = f[i];
            for (auto& [name, f] : set.vectorFields) f[out] = f[i];
        }
        ++out;
    }
    set.resize(out);   // shrinks every field, the named ones too
}

template <int D> std::size_t migrate(const Communicator& comm, const Decomposition<D>& decomposition, ParticleSet<D>& set)
{
    const int self = comm.rank();
    std::vector<std::vector<std::size_t>> leaving(std::size_t(comm.size()));
    std::vector<std::uint8_t> keep(set.size(), 1);
    std::size_t left = 0;
    for (std::size_t i = 0; i < set.size(); ++i) {
        const int owner = decomposition.owner(set.position[i]);
        if (owner == self) continue;
        leaving[std::size_t(owner)].push_back(i);
        keep[i] = 0;
        ++left;
    }
    if (!comm.parallel()) return 0;
    std::vector<std::vector<char>> outgoing(std::size_t(comm.size()));
    for (std::size_t r = 0; r < outgoing.size(); ++r)
        if (!leaving[r].empty()) outgoing[r] = packParticles<D>(set, leaving[r]);
    const auto incoming = comm.exchange(outgoing);
    keepParticles<D>(set, keep);
    for (const auto& bytes : incoming) unpackParticles<D>(set, bytes);
    return left;
}

void HaloPlan::reordered(const std::vector<std::size_t>& order)
{
    std::vector<std::size_t> inverse(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) inverse[order[k]] = k;
    for (auto* lists : {&sendIndex_, &receiveIndex_})
        for (auto& list : *lists)
            for (std::size_t& i : list) {
                if (i >= inverse.size()) throw Error("halo: a reordering of " + std::to_string(order.size()) + " particles misses index " + std::to_string(i));
                i = inverse[i];
            }
}

void HaloPlan::setIndices(std::vector<std::vector<std::size_t>> send, std::vector<std::vector<std::size_t>> receive)
{
    sendIndex_ = std::move(send);
    receiveIndex_ = std::move(receive);
}

std::size_t HaloPlan::copiesReceived() const
{
    std::size_t n = 0;
    for (const auto& r : receiveIds) n += r.size();
    return n;
}

template <int D>
HaloPlan appendHalo(const Communicator& comm, const Decomposition<D>& decomposition, ParticleSet<D>& set, double width)
{
    const auto ranks = std::size_t(comm.size());
    HaloPlan plan;
    plan.sendIds.assign(ranks, {});
    plan.receiveIds.assign(ranks, {});
    std::vector<std::vector<std::size_t>> copies(ranks);
    std::vector<int> near;
    for (std::size_t i = 0; i < set.size(); ++i) {
        decomposition.ranksNear(set.position[i], width, comm.rank(), near);
        for (int r : near) {
            copies[std::size_t(r)].push_back(i);
            plan.sendIds[std::size_t(r)].push_back(set.id[i]);
        }
    }
    std::vector<std::vector<char>> outgoing(ranks);
    for (std::size_t r = 0; r < ranks; ++r)
        if (!copies[r].empty()) outgoing[r] = packParticles<D>(set, copies[r]);
    const auto incoming = comm.exchange(outgoing);
    std::vector<std::vector<std::size_t>> received(ranks);
    for (std::size_t r = 0; r < ranks; ++r) {
        if (int(r) == comm.rank()) continue;
        const std::size_t first = set.size();
        unpackParticles<D>(set, incoming[r]);
        for (std::size_t i = first; i < set.size(); ++i) {
            plan.receiveIds[r].push_back(set.id[i]);
            received[r].push_back(i);
        }
    }
    plan.setIndices(std::move(copies), std::move(received));
    return plan;
}

template <int D> void updateHaloState(const Communicator& comm, const HaloPlan& plan, ParticleSet<D>& set)
{
    constexpr std::size_t values = 2 * D + 1, bytes = values * sizeof(double);
    const auto ranks = std::size_t(comm.size());
    std::vector<std::vector<char>> outgoing(ranks);
    std::vector<std::size_t> expected(ranks);
    for (std::size_t r = 0; r < ranks; ++r) {
        expected[r] = plan.receiveIndex()[r].size() * bytes;
        outgoing[r].resize(plan.sendIndex()[r].size() * bytes);
        char* out = outgoing[r].data();
        for (std::size_t i : plan.sendIndex()[r]) {
            double v[values];
            for (int a = 0; a < D; ++a) {
                v[a] = set.position[i][a];
                v[D + a] = set.velocity[i][a];
            }
            v[2 * D] = set.density[i];
            std::memcpy(out, v, bytes);
            out += bytes;
        }
    }
    const auto incoming = comm.exchangeKnown(outgoing, expected);
    for (std::size_t r = 0; r < ranks; ++r) {
        if (int(r) == comm.rank()) continue;
        const char* in = incoming[r].data();
        for (std::size_t i : plan.receiveIndex()[r]) {
            double v[values];
            std::memcpy(v, in, bytes);
            in += bytes;
            for (int a = 0; a < D; ++a) {
                set.position[i][a] = v[a];
                set.velocity[i][a] = v[D + a];
            }
            set.density[i] = v[2 * D];
        }
    }
}

void updateHaloValues(const Communicator& comm, const HaloPlan& plan, const std::vector<HaloValues>& arrays)
{
    std::size_t bytes = 0;   // of one particle's values, array after array
    for (const HaloValues& a : arrays) bytes += a.bytes;
    const auto ranks = std::size_t(comm.size());
    std::vector<std::vector<char>> outgoing(ranks);
    for (std::size_t r = 0; r < ranks; ++r) {
        outgoing[r].resize(plan.sendIndex()[r].size() * bytes);
        char* out = outgoing[r].data();
        for (const HaloValues& a : arrays) {
            const auto* data = static_cast<const char*>(a.values);
            for (std::size_t i : plan.sendIndex()[r]) {
                std::memcpy(out, data + i * a.bytes, a.bytes);
                out += a.bytes;
            }
        }
    }
    std::vector<std::size_t> expected(ranks);
    for (std::size_t r = 0; r < ranks; ++r) expected[r] = plan.receiveIndex()[r].size() * bytes;
    const auto incoming = comm.exchangeKnown(outgoing, expected);
    for (std::size_t r = 0; r < ranks; ++r) {
        if (int(r) == comm.rank()) continue;
        if (incoming[r].size() != plan.receiveIndex()[r].size() * bytes)
            throw Error("halo update: rank " + std::to_string(r) + " sent another number of values than planned");
        const char* in = incoming[r].data();
        for (const HaloValues& a : arrays) {
            auto* data = static_cast<char*>(a.values);
            for (std::size_t i : plan.receiveIndex()[r]) {
                std::memcpy(data + i * a.bytes, in, a.bytes);
                in += a.bytes;
            }
        }
    }
}

#define SPH_EXCHANGE(D)                                                                                                \
    template std::vector<char> packParticles<D>(const ParticleSet<D>&, const std::vector<std::size_t>&);              \
    template void unpackParticles<D>(ParticleSet<D>&, const std::vector<char>&);                                      \
    template std::size_t migrate<D>(const Communicator&, const Decomposition<D>&, ParticleSet<D>&);                   \
    template HaloPlan appendHalo<D>(const Communicator&, const Decomposition<D>&, ParticleSet<D>&, double);           \
    template void keepParticles<D>(ParticleSet<D>&, const std::vector<std::uint8_t>&);                              \
    template void updateHaloState<D>(const Communicator&, const HaloPlan&, ParticleSet<D>&);
SPH_EXCHANGE(2)
SPH_EXCHANGE(3)
#undef SPH_EXCHANGE

} // namespace sph
