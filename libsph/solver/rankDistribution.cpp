// The own particles and halo copies of one rank (rankDistribution.hpp).
#include "solver/rankDistribution.hpp"

#include "neighbour/reorder.hpp"

#include <algorithm>
#include <cstdio>

namespace sph {

namespace {

template <int D> std::vector<double> fluidWeights(const ParticleSet<D>& set, std::size_t count)
{
    std::vector<double> w(count);
    for (std::size_t i = 0; i < count; ++i) w[i] = set.kind[i] == Kind::fluid ? 1.0 : 0.0;
    return w;
}

} // namespace

template <int D>
RankDistribution<D>::RankDistribution(const Communicator& comm, const Box<D>& domain, const std::array<bool, D>& periodic,
                                      double haloWidth)
    : comm_(comm), domain_(domain), periodic_(periodic), haloWidth_(haloWidth), decomposition_(domain, periodic)
{
}

template <int D> void RankDistribution<D>::distribute(ParticleSet<D>& set)
{
    decomposition_ = Decomposition<D>::bisect(comm_, domain_, periodic_, set.position, fluidWeights<D>(set, set.size()));
    migrate<D>(comm_, decomposition_, set);
    addCopies(set);
}

template <int D> std::string RankDistribution<D>::redistribute(ParticleSet<D>& set, double time)
{
    keepParticles<D>(set, own_);
    std::string line;
    const double before = imbalance(comm_, double(set.count(Kind::fluid)));
    if (before > rebalanceThreshold) {
        decomposition_ = Decomposition<D>::bisect(comm_, domain_, periodic_, set.position, fluidWeights<D>(set, set.size()));
        migrate<D>(comm_, decomposition_, set);
        const double after = imbalance(comm_, double(set.count(Kind::fluid)));
        char text[160];
        std::snprintf(text, sizeof text, "rebalanced the %d ranks at time %g s: fluid particles max/mean %.3f -> %.3f",
                      comm_.size(), time, before, after);
        line = text;
    } else {
        migrate<D>(comm_, decomposition_, set);
    }
    addCopies(set);
    return line;
}

template <int D> void RankDistribution<D>::addCopies(ParticleSet<D>& set)
{
    const std::size_t own = set.size();
    plan_ = appendHalo<D>(comm_, decomposition_, set, haloWidth_);
    own_.assign(set.size(), 0);
    std::fill(own_.begin(), own_.begin() + std::ptrdiff_t(own), std::uint8_t(1));
}

template <int D> void RankDistribution<D>::reordered(const std::vector<std::size_t>& order)
{
    permute(own_, order);
    plan_.reordered(order);
}

template <int D> void RankDistribution<D>::refreshCopies(ParticleSet<D>& set) const
{
    updateHaloState<D>(comm_, plan_, set);
}

template <int D> void RankDistribution<D>::refresh(std::initializer_list<HaloArray> arrays) const
{
    std::vector<HaloValues> values;
    for (const HaloArray& a : arrays) values.push_back({a.values, a.bytes});
    updateHaloValues(comm_, plan_, values);
}

template <int D> ParticleSet<D> RankDistribution<D>::gather(const ParticleSet<D>& set, int root) const
{
    std::vector<std::size_t> mine;
    for (std::size_t i = 0; i < set.size(); ++i)
        if (own_[i]) mine.push_back(i);
    const auto parts = comm_.gather(packParticles<D>(set, mine), root);
    ParticleSet<D> all;
    for (const auto& [name, f] : set.scalarFields) all.scalarFields[name];
    for (const auto& [name, f] : set.vectorFields) all.vectorFields[name];
    for (const auto& bytes : parts) unpackParticles<D>(all, bytes);
    std::vector<std::size_t> byId(all.size());
    for (std::size_t i = 0; i < byId.size(); ++i) byId[i] = i;
    std::sort(byId.begin(), byId.end(), [&](std::size_t a, std::size_t b) { return all.id[a] < all.id[b]; });
    reorder(all, byId);
    return all;
}

template <int D> ParticleSet<D> RankDistribution<D>::idOrderBlock(const ParticleSet<D>& set, IdBlock& rows) const
{
    std::vector<std::size_t> mine;
    for (std::size_t i = 0; i < set.size(); ++i)
        if (own_[i]) mine.push_back(i);
    return sph::idOrderBlock<D>(comm_, set, mine, rows);
}

template class RankDistribution<2>;
template class RankDistribution<3>;

} // namespace sph
