// One particles.h5 from every rank of the job (1, 2, 4 ranks): written collectively, each rank its
// block of the id order, the file holds every particle once in id order with all its fields, as a
// serial reader sees it; each rank's rows read back are its block; a block that does not fit its
// rows fails on every rank and leaves no file and no temporary.
#include "core/error.hpp"
#include "io/particleFile.hpp"
#include "parallel/communicator.hpp"
#include "parallel/idOrder.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

using namespace sph;
namespace fs = std::filesystem;

namespace {

Communicator ranks() { return MpiSession::active() ? Communicator::world() : Communicator::serial(); }

// A folder every rank of the job sees (rank 0 makes it), removed by rank 0 at the end.
struct SharedFolder {
    explicit SharedFolder(const Communicator& comm) : comm_(comm)
    {
        std::string name;
        if (comm.rank() == 0) {
            char pattern[] = "/tmp/sphCollectiveXXXXXX";
            name = ::mkdtemp(pattern);
        }
        const std::vector<char> bytes = comm.broadcast(std::vector<char>(name.begin(), name.end()), 0);
        path = std::string(bytes.begin(), bytes.end());
    }
    ~SharedFolder()
    {
        (void)comm_.sum(0.0);   // every rank is done with the folder
        std::error_code ignored;
        if (comm_.rank() == 0) fs::remove_all(path, ignored);
    }
    Communicator comm_;
    fs::path path;
};

// 2000 particles of scrambled, gapped ids (3 k + 1 in the order k * 1237 mod 2000), dealt round robin.
ParticleSet<2> dealt(const Communicator& comm)
{
    ParticleSet<2> set;
    set.scalarFields["eddyViscosity"];
    set.vectorFields["normal"];
    for (std::int64_t k = 0; k < 2000; ++k) {
        if (k % comm.size() != comm.rank()) continue;
        const std::int64_t id = 3 * ((k * 1237) % 2000) + 1;
        const double x = double(id);
        const std::size_t at = set.add(Vec<2>(0.001 * x, 0.5), Vec<2>(x, -x), 1000.0 + 0.001 * x, 2.0 * x, 0.01,
                                       id % 5 == 0 ? Kind::wall : Kind::fluid);
        set.id[at] = id;
        set.scalarFields["eddyViscosity"][at] = 1e-6 * x;
        set.vectorFields["normal"][at] = Vec<2>(0.0, x);
    }
    return set;
}

StateInfo state()
{
    StateInfo info;
    info.time = 0.125;
    info.step = 42;
    info.dimension = 2;
    info.dx = 0.01;
    info.model = "deltaSPH";
    return info;
}

} // namespace

TEST_CASE("one file from every rank holds every particle once, in id order", "[parallel]")
{
    const Communicator comm = ranks();
    const SharedFolder folder(comm);
    const fs::path file = folder.path / "particles.h5";
    ParticleSet<2> block = dealt(comm);
    const IdBlock rows = sortIntoIdBlocks<2>(comm, block);
    io::writeParticleFileCollective<2>(comm, file, block, rows, state());

    StateInfo info;
    const ParticleSet<2> all = io::readParticleFile<2>(file, info);
    CHECK(info.time == 0.125);
    CHECK(info.step == 42);
    CHECK(info.model == "deltaSPH");
    REQUIRE(all.size() == 2000);
    for (std::size_t row = 0; row < all.size(); ++row) {
        const double x = double(3 * std::int64_t(row) + 1);
        CHECK(all.id[row] == 3 * std::int64_t(row) + 1);
        CHECK(all.position[row] == Vec<2>(0.001 * x, 0.5));
        CHECK(all.velocity[row] == Vec<2>(x, -x));
        CHECK(all.density[row] == 1000.0 + 0.001 * x);
        CHECK(all.pressure[row] == 2.0 * x);
        CHECK(all.kind[row] == (all.id[row] % 5 == 0 ? Kind::wall : Kind::fluid));
        CHECK(all.scalarFields.at("eddyViscosity")[row] == 1e-6 * x);
        CHECK(all.vectorFields.at("normal")[row] == Vec<2>(0.0, x));
    }
    // This rank's rows of the file are its block.
    const ParticleSet<2> mine = io::readParticleFileRows<2>(file, info, rows.first, rows.count);
    CHECK(mine.id == block.id);
    CHECK(mine.position == block.position);
    CHECK(mine.vectorFields.at("normal") == block.vectorFields.at("normal"));
    CHECK_THROWS_WITH(io::readParticleFileRows<2>(file, info, 1990, 20),
                      Catch::Contains("rows 1990 to 2010 asked of a file of 2000 particles"));
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(folder.path)) ++entries;
    CHECK(entries == 1);   // no temporary left
}

TEST_CASE("a block that does not fit its rows fails on every rank and writes nothing", "[parallel]")
{
    const Communicator comm = ranks();
    const SharedFolder folder(comm);
    const fs::path file = folder.path / "particles.h5";
    ParticleSet<2> block = dealt(comm);
    IdBlock rows = sortIntoIdBlocks<2>(comm, block);
    if (comm.rank() == comm.size() - 1) rows.count += 1;   // one rank's mistake
    const std::string last = std::to_string(comm.size() - 1);
    CHECK_THROWS_WITH(io::writeParticleFileCollective<2>(comm, file, block, rows, state()),
                      Catch::Contains("particles.h5: a block of ") && Catch::Contains(" rows") &&
                          Catch::Contains(comm.parallel() ? "rank " + last + ": " : std::string()));
    CHECK_FALSE(fs::exists(file));
    CHECK(fs::is_empty(folder.path));
}
