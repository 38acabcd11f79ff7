// caseSetup's initial state: lattice counts, masses, wall thickness, initial fields.
#include "core/error.hpp"
#include "core/lattice.hpp"
#include "setup/initialState.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

namespace {

template <int D>
sph::ParticleSet<D> build(const std::string& setupText, const std::string& physicalText, double hdx,
                          sph::SetupSummary& summary)
{
    const auto setup = sph::readSetupSettings<D>(sph::parseDictionary(setupText, "system/caseSetupDict"));
    const auto fluid = sph::readFluidProperties<D>(sph::parseDictionary(physicalText, "constant/physicalProperties"));
    return sph::buildInitialState<D>(setup, fluid, hdx, summary);
}

const std::string water2D = "rho0 1000; nu 1e-6; g (0 -9.81); c0 20;";

} // namespace

TEST_CASE("box region: count per axis is extent/dx, mass is rho0 x volume", "[setup]")
{
    sph::SetupSummary s;
    auto p = build<2>("dimension 2; dx 0.01; domain { min (0 0); max (1 0.6); } walls { layers auto; }"
                      "regions { column { shape box; min (0 0); max (0.4 0.2); pressure 0; } }",
                      water2D, 2.0, s);
    CHECK(s.fluidParticles == 40 * 20);
    const double volume = 0.4 * 0.2;
    CHECK(s.fluidMass == Approx(1000.0 * volume).epsilon(1e-12));
    CHECK(s.fluidVolume == Approx(volume).epsilon(1e-12));
    CHECK(s.wallLayers == 4);
    // walls: (100 + 8) x (60 + 8) lattice minus the 100 x 60 interior
    CHECK(s.wallParticles == 108 * 68 - 100 * 60);
    CHECK(p.size() == s.fluidParticles + s.wallParticles);
    CHECK(p.count(sph::Kind::fluid) == s.fluidParticles);
    for (std::size_t i = 0; i < p.size(); ++i) CHECK(p.id[i] == static_cast<std::int64_t>(i));
}

TEST_CASE("wall layers are at least as thick as the kernel support 2h", "[setup]")
{
    for (double hdx : {1.0, 1.3, 1.4142, 2.0, 2.5}) {
        sph::SetupSummary s;
        auto p = build<2>("dimension 2; dx 0.1; domain { min (0 0); max (1 1); } walls { layers auto; }"
                          "regions { w { shape box; min (0 0); max (1 0.5); } }",
                          water2D, hdx, s);
        double lowest = 1e9;
        for (std::size_t i = 0; i < p.size(); ++i) lowest = std::min(lowest, p.position[i][1]);
        // the outermost wall particle centre lies dx/2 inside the wall's outer face
        const double thickness = -lowest + 0.5 * 0.1;
        CHECK(thickness >= 2.0 * hdx * 0.1 - 1e-12);
    }
}

TEST_CASE("hydrostatic pressure: p = rho0 |g| depth, density from the EOS", "[setup]")
{
    sph::SetupSummary s;
    const double H = 0.5, dx = 0.01;
    auto p = build<2>("dimension 2; dx 0.01; domain { min (0 0); max (1 1); } walls { layers auto; }"
                      "regions { w { shape box; min (0 0); max (1 0.5); pressure hydrostatic; } }",
                      water2D, 2.0, s);
    double pBottom = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != sph::Kind::fluid) continue;
        const double y = p.position[i][1];
        CHECK(p.pressure[i] == Approx(1000.0 * 9.81 * (H - y)).epsilon(1e-12));
        CHECK(p.density[i] == Approx(1000.0 + p.pressure[i] / 400.0).epsilon(1e-14));
        pBottom = std::max(pBottom, p.pressure[i]);
    }
    // every particle starts with the volume of its lattice cell: m = rho dx^2, so the fluid mass
    // is that of the compressed hydrostatic column, sum rho_i dx^2
    double mass = 0.0, expected = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != sph::Kind::fluid) continue;
        CHECK(p.mass[i] / p.density[i] == Approx(dx * dx).epsilon(1e-14));
        mass += p.mass[i];
        expected += (1000.0 + 1000.0 * 9.81 * (H - p.position[i][1]) / 400.0) * dx * dx;
    }
    CHECK(mass == Approx(expected).epsilon(1e-12));
    CHECK(s.fluidMass == Approx(mass).epsilon(1e-12));
    // the bottom particle centre is dx/2 above the floor; extrapolated to the floor p = rho0 g H
    CHECK(pBottom == Approx(1000.0 * 9.81 * (H - 0.5 * dx)).epsilon(1e-12));
    CHECK(pBottom + 1000.0 * 9.81 * 0.5 * dx == Approx(1000.0 * 9.81 * H).epsilon(1e-12));
}

TEST_CASE("expression fields are evaluated exactly", "[setup]")
{
    sph::SetupSummary s;
    auto p = build<2>("dimension 2; dx 0.05; domain { min (-1.5 -1.5); max (1.5 1.5); }"
                      "regions { drop { shape circle; centre (0 0); radius 1; velocity (\"-100*x\" \"100*y\");"
                      " pressure \"0.5*1e4*(1 - x*x - y*y)\"; } }",
                      "rho0 1; nu 0; g (0 0); c0 1400;", 2.0, s);
    CHECK(s.wallParticles == 0);
    REQUIRE(s.fluidParticles > 0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double x = p.position[i][0], y = p.position[i][1];
        CHECK(x * x + y * y <= 1.0 + 1e-12);
        CHECK(p.velocity[i][0] == -100 * x);
        CHECK(p.velocity[i][1] == 100 * y);
        CHECK(p.pressure[i] == Approx(0.5 * 1e4 * (1 - x * x - y * y)).epsilon(1e-14));
    }
    // the lattice is symmetric about the centre: the count is a multiple of 4
    CHECK(s.fluidParticles % 4 == 0);
}

TEST_CASE("3D box: counts per axis and walls", "[setup]")
{
    sph::SetupSummary s;
    auto p = build<3>("dimension 3; dx 0.1; domain { min (0 0 0); max (1 0.5 0.8); } walls { layers 2; }"
                      "regions { w { shape box; min (0 0 0); max (0.4 0.5 0.3); pressure 0; velocity (1 0 0); } }",
                      "rho0 1000; g (0 0 -9.81); c0 20;", 2.0, s);
    CHECK(s.fluidParticles == 4 * 5 * 3);
    CHECK(s.wallParticles == 14 * 9 * 12 - 10 * 5 * 8);
    CHECK(s.fluidMass == Approx(1000.0 * 0.4 * 0.5 * 0.3).epsilon(1e-12));
    CHECK(p.velocity[0][0] == 1.0);
}

TEST_CASE("periodic axes get no walls", "[setup]")
{
    sph::SetupSummary s;
    build<2>("dimension 2; dx 0.1; domain { min (0 0); max (1 1); } periodic (x); walls { layers 3; }"
             "regions { w { shape box; min (0 0); max (1 1); } }",
             water2D, 1.5, s);
    CHECK(s.fluidParticles == 100);
    CHECK(s.wallParticles == 10 * 3 * 2);
    build<2>("dimension 2; dx 0.1; domain { min (0 0); max (1 1); } periodic (x y);"
             "regions { w { shape box; min (0 0); max (1 1); } }",
             water2D, 2.0, s);
    CHECK(s.wallParticles == 0);
}

TEST_CASE("overlapping regions: the first one owns a node", "[setup]")
{
    sph::SetupSummary s;
    auto p = build<2>("dimension 2; dx 0.1; domain { min (0 0); max (1 1); }"
                      "regions { a { shape box; min (0 0); max (0.5 0.5); pressure 1; }"
                      " b { shape box; min (0 0); max (1 0.5); pressure 2; } }",
                      water2D, 2.0, s);
    CHECK(s.fluidParticles == 50);
    CHECK(s.regionCounts[0].second == 25);
    CHECK(s.regionCounts[1].second == 25);
}

TEST_CASE("the estimate from the dictionaries bounds the set-up, and absurd sizes are refused before allocating",
          "[setup][size]")
{
    const std::string tank = "dimension 2; dx 0.01; domain { min (0 0); max (1 0.6); } walls { layers auto; }"
                             "regions { column { shape box; min (0 0); max (0.4 0.2); pressure 0; } }";
    const auto setup = sph::readSetupSettings<2>(sph::parseDictionary(tank, "system/caseSetupDict"));
    const sph::SetupEstimate e = sph::estimateSetup<2>(setup, 2.0);
    CHECK(e.wallParticles == 108 * 68 - 100 * 60);   // exact
    CHECK(e.fluidParticles >= 40 * 20);              // the box's nodes, counted inclusively
    CHECK(e.fluidParticles <= 41 * 21);
    CHECK(e.bytes == Approx(sph::solverBytesPerParticle(2) * (e.fluidParticles + e.wallParticles)));
    CHECK_NOTHROW(sph::refuseOversizedSetup(e, "system/caseSetupDict", 0.0, 1e12));
    REQUIRE_THROWS_WITH(sph::refuseOversizedSetup(e, "system/caseSetupDict", 100.0, 1e12),
                        Catch::Contains("more than -maxParticles 100;"));
    REQUIRE_THROWS_WITH(sph::refuseOversizedSetup(e, "system/caseSetupDict", 0.0, 1000.0),
                        Catch::Contains("of memory available (MemAvailable in /proc/meminfo, or ulimit -v when lower)"));
    CHECK(sph::availableMemoryBytes() > 0.0);

    // sphFoam's estimate stays below the measured memory of a run (docs/robustness.md), so it
    // refuses only what cannot fit: 2D 774 / 541 B at h/dx 2 / 1.41, 3D 1 543 / 1 455 B at 2 / 1.5.
    CHECK(sph::runBytesPerParticle(2, 2.0) == Approx(756.4).epsilon(1e-3));
    CHECK(sph::runBytesPerParticle(2, 2.0) < 774.0);
    CHECK(sph::runBytesPerParticle(2, std::sqrt(2.0)) < 541.0);
    CHECK(sph::runBytesPerParticle(3, 2.0) < 1543.0);
    CHECK(sph::runBytesPerParticle(3, 1.5) < 1455.0);
    CHECK(sph::runBytesPerParticle(3, 2.0) > sph::runBytesPerParticle(3, 1.5));

    // A tiny dx is a finite, huge estimate (no integer conversion), and the lattice itself refuses it.
    auto tiny = setup;
    tiny.dx = 1e-100;
    CHECK(std::isfinite(sph::estimateSetup<2>(tiny, 2.0).bytes));
    CHECK(sph::estimateSetup<2>(tiny, 2.0).fluidParticles > 1e190);
    REQUIRE_THROWS_WITH(sph::axisLattice(0.0, 1.0, 1e-100, 4), Catch::Contains("interior nodes along an axis"));
    REQUIRE_THROWS_WITH(sph::axisLattice(0.0, 1.0, 0.1, 2000000000), Catch::Contains("wall layers"));
    CHECK(sph::axisLattice(0.0, 1.0, 0.1, 2).coordinates.size() == 14);
}

TEST_CASE("a perturbation moves each fluid particle by at most amplitude x dx, the same for a seed", "[setup]")
{
    const std::string base = "dimension 2; dx 0.01; domain { min (0 0); max (0.2 0.1); } walls { layers auto; }"
                             "regions { water { shape box; min (0 0); max (0.2 0.05); pressure hydrostatic; } }";
    sph::SetupSummary summary;
    const auto lattice = build<2>(base, water2D, 2.0, summary);
    const auto one = build<2>(base + "perturbation { amplitude 1e-3; seed 1; }", water2D, 2.0, summary);
    const auto again = build<2>(base + "perturbation { amplitude 1e-3; seed 1; }", water2D, 2.0, summary);
    const auto two = build<2>(base + "perturbation { amplitude 1e-3; seed 2; }", water2D, 2.0, summary);
    const auto none = build<2>(base + "perturbation { amplitude 0; }", water2D, 2.0, summary);
    REQUIRE(one.size() == lattice.size());
    double largest = 0.0, sum = 0.0;
    std::size_t moved = 0, differ = 0;
    for (std::size_t i = 0; i < lattice.size(); ++i) {
        const sph::Vec<2> d = one.position[i] - lattice.position[i];
        if (lattice.kind[i] == sph::Kind::wall) {
            CHECK(d.isZero(0.0));   // walls stay on their lattice
            continue;
        }
        largest = std::max(largest, d.cwiseAbs().maxCoeff());
        sum += d[0] + d[1];
        moved += !d.isZero(0.0);
        differ += one.position[i] != two.position[i];
        CHECK(one.velocity[i] == lattice.velocity[i]);
        CHECK(one.density[i] == lattice.density[i]);
    }
    CHECK(largest <= 1e-3 * 0.01);
    CHECK(largest > 0.9e-3 * 0.01);   // the draws fill the interval
    CHECK(moved == summary.fluidParticles);
    CHECK(differ == summary.fluidParticles);
    // Centred draws: the sum of 2 n uniform draws in [-a, a] within four of its standard deviations.
    CHECK(std::abs(sum) < 4.0 * 1e-5 * std::sqrt(2.0 * double(summary.fluidParticles) / 3.0));
    CHECK(one.position == again.position);
    CHECK(none.position == lattice.position);
    CHECK_THROWS_WITH(build<2>(base + "perturbation { amplitude 0.5; }", water2D, 2.0, summary),
                      Catch::Contains("system/caseSetupDict") && Catch::Contains("'amplitude' must be between 0 and 0.1"));
    CHECK_THROWS_WITH(build<2>(base + "perturbation { amplitude 1e-3; seed 1.5; }", water2D, 2.0, summary),
                      Catch::Contains("'seed' must be a whole number"));
}
