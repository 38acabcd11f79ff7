// The wall guard: a fluid particle thrown at the floor faster than the wall pressure can stop it
// is put back into the tank with its velocity into the wall removed, and counted; with the guard
// off the same particle leaves the tank and the run stops.
#include "solverCase.hpp"

#include <catch2/catch.hpp>

namespace {

auto thrownAtFloor(const std::string& schemes)
{
    // One particle of a small still block, 0.5 dx above the floor, at 200 m/s downwards (c0 10):
    // with dt = 0.1 h / (c0 + |u|) it travels 0.2 dx per step, past the first wall layer (dx/2
    // below the floor) in 6 steps.
    return sphTest::solverFromText<2>(
        "dimension 2; dx 0.1; domain { min (0 0); max (1 1); } walls { layers auto; }"
        "regions { water { shape box; min (0 0); max (1 0.5); pressure hydrostatic; } }",
        "rho0 1000; nu 0; g (0 -9.81); c0 10;", schemes, 0.1, 0.0, [](sph::ParticleSet<2>& p) {
            for (std::size_t i = 0; i < p.size(); ++i)
                if (p.kind[i] == sph::Kind::fluid && p.id[i] == 0) p.velocity[i] = sph::Vec<2>(3.0, -200.0);
        });
}

} // namespace

TEST_CASE("wall guard: a particle driven through the floor is put back with its normal velocity removed",
          "[solver][walls]")
{
    auto solver = thrownAtFloor("model deltaSPH;");
    // Step until the guard acts (the step that carries the particle through the face).
    for (int k = 0; k < 20 && solver.guardCorrections() == 0; ++k) solver.advance(1.0);
    const auto& p = solver.particles();
    bool found = false;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.id[i] != 0) continue;
        found = true;
        INFO("position (" << p.position[i][0] << ", " << p.position[i][1] << "), velocity (" << p.velocity[i][0] << ", "
                          << p.velocity[i][1] << ")");
        CHECK(p.position[i][1] >= -0.05);   // not beyond the first wall layer (dx/2 below the floor)
        CHECK(p.position[i][1] < 0.5);
        CHECK(p.velocity[i][1] == 0.0);   // the part into the floor removed, at the correcting step
        CHECK(p.velocity[i][0] != 0.0);   // the tangential part kept
    }
    REQUIRE(found);
    CHECK(solver.guardCorrections() >= 1);
    CHECK(solver.guardEnergy() > 0.0);
}

TEST_CASE("wall guard off: the same particle leaves the tank and the run stops", "[solver][walls]")
{
    auto solver = thrownAtFloor("model deltaSPH; wallGuard off;");
    bool stopped = false;
    try {
        for (int k = 0; k < 100; ++k) solver.advance(1.0);
    } catch (const sph::SolverFailure& e) {
        stopped = std::string(e.what()).find("particle id 0 left the domain") != std::string::npos;
        INFO(e.what());
    }
    CHECK(stopped);
    CHECK(solver.guardCorrections() == 0);
}
