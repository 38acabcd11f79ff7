// The decomposition and the particle exchange on the ranks of the job (1, 2, 4: CTest runs this
// binary under mpiexec; each case holds on any rank count): every particle has one owner, the
// bisection balances the weights, migration loses nothing, the halo holds exactly the other ranks'
// particles within its width (periodic images included), and a halo update carries the owners'
// values (the plan following a reordering of the set).
#include "parallel/communicator.hpp"
#include "parallel/decomposition.hpp"
#include "neighbour/reorder.hpp"
#include "parallel/particleExchange.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

using namespace sph;

namespace {

Communicator ranks() { return MpiSession::active() ? Communicator::world() : Communicator::serial(); }

// A jittered nx x ny lattice in [0, 2] x [0, 1]; rank r holds the particles k with k % size == r
// (scattered, as after a read), a wall row at y < 0 (outside the domain) included.
ParticleSet<2> scattered(const Communicator& comm, int nx, int ny)
{
    ParticleSet<2> set;
    set.scalarFields["eddyViscosity"];
    set.vectorFields["normal"];
    std::int64_t k = 0;
    for (int j = -1; j < ny; ++j)
        for (int i = 0; i < nx; ++i, ++k) {
            if (k % comm.size() != comm.rank()) continue;
            const double jitter = 0.3 * std::sin(1.7 * double(k));
            const Vec<2> r((i + 0.5 + jitter) * 2.0 / nx, (j + 0.5) * 1.0 / ny);
            const std::size_t at = set.add(r, Vec<2>(double(k), 0.0), 1000.0 + double(k), 0.0, 1.0,
                                           j < 0 ? Kind::wall : Kind::fluid);
            set.id[at] = k;
            set.scalarFields["eddyViscosity"][at] = 0.5 * double(k);
            set.vectorFields["normal"][at] = Vec<2>(1.0, double(k));
        }
    return set;
}

const Box<2> domain{Vec<2>(0.0, 0.0), Vec<2>(2.0, 1.0)};

std::vector<double> ones(std::size_t n) { return std::vector<double>(n, 1.0); }

// Every particle of the job: (id, x, y), gathered on every rank.
std::vector<std::array<double, 3>> everyParticle(const Communicator& comm, const ParticleSet<2>& set, std::size_t own)
{
    const std::int64_t total = comm.sum(std::int64_t(own));
    std::vector<double> mine(3 * std::size_t(total), 0.0);
    // each rank fills the slots of its own ids; the sum over ranks assembles the whole list
    for (std::size_t i = 0; i < own; ++i) {
        const auto k = std::size_t(set.id[i]);
        mine[3 * k] = double(set.id[i]);
        mine[3 * k + 1] = set.position[i][0];
        mine[3 * k + 2] = set.position[i][1];
    }
    const std::vector<double> all = comm.sum(mine);
    std::vector<std::array<double, 3>> out(static_cast<std::size_t>(total));
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = {all[3 * k], all[3 * k + 1], all[3 * k + 2]};
    return out;
}

} // namespace

TEST_CASE("every rank gets its share of the particles and every point one owner", "[parallel]")
{
    const Communicator comm = ranks();
    ParticleSet<2> set = scattered(comm, 40, 30);
    const auto d = Decomposition<2>::bisect(comm, domain, {false, false}, set.position, ones(set.size()));
    REQUIRE(d.ranks() == comm.size());
    // The boxes tile the domain.
    double area = 0.0;
    for (int r = 0; r < d.ranks(); ++r) area += (d.box(r).hi - d.box(r).lo).prod();
    CHECK(area == Approx(2.0).epsilon(1e-12));
    // Each point lies in its owner's box (points inside the domain).
    for (double x = 0.01; x < 2.0; x += 0.0731)
        for (double y = 0.01; y < 1.0; y += 0.0513) {
            const int o = d.owner(Vec<2>(x, y));
            CHECK(d.distance(Vec<2>(x, y), o) == 0.0);
        }
    // The same boxes on every rank.
    std::vector<double> mine;
    for (int r = 0; r < d.ranks(); ++r)
        for (int a = 0; a < 2; ++a) {
            mine.push_back(d.box(r).lo[a]);
            mine.push_back(d.box(r).hi[a]);
        }
    const std::vector<double> all = comm.allGather(mine);
    for (std::size_t k = 0; k < all.size(); ++k) CHECK(all[k] == mine[k % mine.size()]);
    // Balanced to within one lattice column (31 particles) of the mean 1240 / ranks.
    migrate<2>(comm, d, set);
    const double share = 1240.0 / comm.size();
    CHECK(std::abs(double(set.size()) - share) <= 31.0);
    CHECK(imbalance(comm, double(set.size())) < 1.0 + 31.0 / share * comm.size());
}

TEST_CASE("migration puts every particle on its owner and loses none", "[parallel]")
{
    const Communicator comm = ranks();
    ParticleSet<2> set = scattered(comm, 40, 30);
    const auto d = Decomposition<2>::bisect(comm, domain, {false, false}, set.position, ones(set.size()));
    migrate<2>(comm, d, set);
    for (std::size_t i = 0; i < set.size(); ++i) {
        CHECK(d.owner(set.position[i]) == comm.rank());
        // The fields travel with the particle.
        CHECK(set.velocity[i][0] == double(set.id[i]));
        CHECK(set.density[i] == 1000.0 + double(set.id[i]));
        CHECK(set.scalarFields["eddyViscosity"][i] == 0.5 * double(set.id[i]));
        CHECK(set.vectorFields["normal"][i][1] == double(set.id[i]));
        CHECK((set.kind[i] == Kind::wall) == (set.position[i][1] < 0.0));
    }
    CHECK(comm.sum(std::int64_t(set.size())) == 1240);
    std::vector<double> seen(1240, 0.0);
    for (std::int64_t id : set.id) seen[std::size_t(id)] += 1.0;
    for (double s : comm.sum(seen)) CHECK(s == 1.0);
    // A second migration moves nothing.
    CHECK(comm.sum(std::int64_t(migrate<2>(comm, d, set))) == 0);
}

TEST_CASE("the halo holds exactly the other ranks' particles within its width", "[parallel]")
{
    const Communicator comm = ranks();
    for (const bool periodic : {false, true}) {
        ParticleSet<2> set = scattered(comm, 40, 30);
        const std::array<bool, 2> axes{periodic, false};
        const auto d = Decomposition<2>::bisect(comm, domain, axes, set.position, ones(set.size()));
        migrate<2>(comm, d, set);
        const std::size_t own = set.size();
        const double width = 0.13;
        const HaloPlan plan = appendHalo<2>(comm, d, set, width);
        CHECK(set.size() == own + plan.copiesReceived());
        std::set<std::int64_t> halo(set.id.begin() + std::ptrdiff_t(own), set.id.end());
        CHECK(halo.size() == plan.copiesReceived());   // no particle twice
        for (const auto& p : everyParticle(comm, set, own)) {
            const Vec<2> x(p[1], p[2]);
            const bool mine = d.owner(x) == comm.rank();
            const bool near = !mine && d.distance(x, comm.rank()) < width;
            CHECK(halo.count(std::int64_t(p[0])) == (near ? 1u : 0u));
        }
        // Only across the periodic boundary can a halo copy be far from the box in plain distance.
        if (!periodic)
            for (std::size_t i = own; i < set.size(); ++i) {
                const Box<2>& b = d.box(comm.rank());
                const double gx = std::max({b.lo[0] - set.position[i][0], 0.0, set.position[i][0] - b.hi[0]});
                CHECK(gx < width);
            }
    }
}

TEST_CASE("a halo update carries the owners' current values", "[parallel]")
{
    const Communicator comm = ranks();
    ParticleSet<2> set = scattered(comm, 40, 30);
    const auto d = Decomposition<2>::bisect(comm, domain, {true, false}, set.position, ones(set.size()));
    migrate<2>(comm, d, set);
    const std::size_t own = set.size();
    HaloPlan plan = appendHalo<2>(comm, d, set, 0.2);
    // Reorder the set (as the cell sort does) and let the plan follow.
    std::vector<std::size_t> order(set.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = order.size() - 1 - k;
    reorder(set, order);
    plan.reordered(order);
    std::vector<std::uint8_t> isCopy(set.size(), 0);
    for (std::size_t r = 0; r < plan.receiveIndex().size(); ++r)
        for (std::size_t k = 0; k < plan.receiveIndex()[r].size(); ++k) {
            const std::size_t i = plan.receiveIndex()[r][k];
            isCopy[i] = 1;
            CHECK(set.id[i] == plan.receiveIds[r][k]);
        }
    for (std::size_t r = 0; r < plan.sendIndex().size(); ++r)
        for (std::size_t k = 0; k < plan.sendIndex()[r].size(); ++k) CHECK(set.id[plan.sendIndex()[r][k]] == plan.sendIds[r][k]);
    CHECK(std::size_t(std::count(isCopy.begin(), isCopy.end(), 1)) == set.size() - own);
    // The owners change their particles; the copies are stale until the update.
    std::vector<double> value(set.size(), -1.0);
    std::vector<Vec<2>> gradient(set.size(), Vec<2>::Zero());   // another element size, the same round
    for (std::size_t i = 0; i < set.size(); ++i) {
        if (isCopy[i]) continue;
        set.density[i] = 2000.0 + double(set.id[i]);
        set.position[i][1] += 1e-3 * double(set.id[i] % 7);
        set.velocity[i][1] = -double(set.id[i]);
        set.pressure[i] = 5.0;
        value[i] = 0.25 * double(set.id[i]);
        gradient[i] = Vec<2>(double(set.id[i]), 3.0);
    }
    updateHaloState<2>(comm, plan, set);
    const std::uint64_t rounds = Communicator::communicationRounds();
    updateHaloValues(comm, plan, {{value.data(), sizeof(double)}, {gradient.data(), sizeof(Vec<2>)}});
    CHECK(Communicator::communicationRounds() - rounds == (MpiSession::active() ? 1u : 0u));   // one round for both
    for (std::size_t i = 0; i < set.size(); ++i) {
        CHECK(set.density[i] == 2000.0 + double(set.id[i]));
        CHECK(set.velocity[i][1] == -double(set.id[i]));
        CHECK(value[i] == 0.25 * double(set.id[i]));
        CHECK(gradient[i] == Vec<2>(double(set.id[i]), 3.0));
        if (isCopy[i]) CHECK(set.pressure[i] == 0.0);   // not carried by the state update
    }
}

TEST_CASE("reductions are the same number on every rank", "[parallel]")
{
    const Communicator comm = ranks();
    const double mine = 0.1 * (comm.rank() + 1) + 1e-17 * comm.rank();
    const double s = comm.sum(mine);
    const std::vector<double> seen = comm.allGather(std::vector<double>{s});
    for (double v : seen) CHECK(v == s);
    CHECK(comm.max(double(comm.rank())) == double(comm.size() - 1));
    CHECK(comm.min(double(comm.rank())) == 0.0);
    CHECK(comm.any(comm.rank() == comm.size() - 1));
    CHECK_FALSE(comm.any(false));
    // exchange: rank r sends r to every rank
    std::vector<std::vector<char>> out(std::size_t(comm.size()), std::vector<char>{char(comm.rank())});
    const auto in = comm.exchange(out);
    for (int r = 0; r < comm.size(); ++r) CHECK(in[std::size_t(r)] == std::vector<char>{char(r)});
}
