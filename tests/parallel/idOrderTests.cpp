// The global id order and errors of one rank, on the ranks of the job (1, 2, 4): after the sample
// sort every rank holds a block of the id order with every field of its particles, the blocks
// follow each other, no particle is lost; an id on two ranks is found; an error of one rank is
// raised on every rank.
#include "parallel/communicator.hpp"
#include "parallel/idOrder.hpp"
#include "parallel/rankErrors.hpp"

#include "core/error.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace sph;

namespace {

Communicator ranks() { return MpiSession::active() ? Communicator::world() : Communicator::serial(); }

// 1000 particles whose ids are scrambled and have gaps (5 k + 3 in the order k * 389 mod 1000),
// dealt to the ranks round robin; every field a function of the id.
ParticleSet<3> dealt(const Communicator& comm)
{
    ParticleSet<3> set;
    set.scalarFields["eddyViscosity"];
    set.vectorFields["normal"];
    for (std::int64_t k = 0; k < 1000; ++k) {
        if (k % comm.size() != comm.rank()) continue;
        const std::int64_t id = 5 * ((k * 389) % 1000) + 3;
        const double x = double(id);
        const std::size_t at = set.add(Vec<3>(x, -x, 0.5 * x), Vec<3>(1.0, x, 2.0), 1000.0 + x, x, 1.0 + x,
                                       id % 7 == 0 ? Kind::wall : Kind::fluid);
        set.id[at] = id;
        set.scalarFields["eddyViscosity"][at] = 0.25 * x;
        set.vectorFields["normal"][at] = Vec<3>(0.0, 1.0, x);
    }
    return set;
}

} // namespace

TEST_CASE("every rank holds a block of the id order with its particles' fields", "[parallel]")
{
    const Communicator comm = ranks();
    ParticleSet<3> set = dealt(comm);
    const IdBlock rows = sortIntoIdBlocks<3>(comm, set);
    CHECK(rows.total == 1000);
    CHECK(rows.count == set.size());
    CHECK(comm.sum(std::int64_t(set.size())) == 1000);
    CHECK(std::is_sorted(set.id.begin(), set.id.end()));
    for (std::size_t i = 0; i < set.size(); ++i) {
        const double x = double(set.id[i]);
        CHECK(set.position[i] == Vec<3>(x, -x, 0.5 * x));
        CHECK(set.velocity[i] == Vec<3>(1.0, x, 2.0));
        CHECK(set.density[i] == 1000.0 + x);
        CHECK(set.pressure[i] == x);
        CHECK(set.mass[i] == 1.0 + x);
        CHECK(set.kind[i] == (set.id[i] % 7 == 0 ? Kind::wall : Kind::fluid));
        CHECK(set.scalarFields.at("eddyViscosity")[i] == 0.25 * x);
        CHECK(set.vectorFields.at("normal")[i] == Vec<3>(0.0, 1.0, x));
    }
    // The blocks follow each other: row first + i of the order holds the (first + i)-th smallest id.
    for (std::size_t i = 0; i < set.size(); ++i) CHECK(set.id[i] == 5 * std::int64_t(rows.first + i) + 3);
    const std::vector<std::int64_t> firsts = comm.allGather(std::vector<std::int64_t>{std::int64_t(rows.first)});
    CHECK(firsts.front() == 0);
    CHECK(std::is_sorted(firsts.begin(), firsts.end()));
}

TEST_CASE("an id that two particles share is found on whichever ranks they are", "[parallel]")
{
    const Communicator comm = ranks();
    ParticleSet<3> set = dealt(comm);
    CHECK(sharedId(comm, set.id) == -1);
    // The largest id (4998) again on the last rank, and 8 again on rank 0: the smaller is reported.
    std::vector<std::int64_t> ids = set.id;
    if (comm.rank() == comm.size() - 1) ids.push_back(4998);
    if (comm.rank() == 0) ids.push_back(8);
    CHECK(sharedId(comm, ids) == 8);
    ids = set.id;
    if (comm.rank() == comm.size() - 1) ids.push_back(4998);
    CHECK(sharedId(comm, ids) == 4998);
}

TEST_CASE("an error of one rank is raised on every rank", "[parallel]")
{
    const Communicator comm = ranks();
    const int last = comm.size() - 1;
    std::string seen;
    try {
        onEveryRank(comm, [&] {
            if (comm.rank() == last) throw Error("particle 17 left the domain");
        });
    } catch (const Error& e) {
        seen = e.what();
    }
    CHECK(seen == (comm.parallel() ? "rank " + std::to_string(last) + ": particle 17 left the domain"
                                   : "particle 17 left the domain"));
    seen.clear();
    try {
        onFirstRank(comm, [&] { throw Error("cannot create folder"); });
    } catch (const Error& e) {
        seen = e.what();
    }
    CHECK(seen == "cannot create folder");
    CHECK_NOTHROW(onEveryRank(comm, [] {}));
}
