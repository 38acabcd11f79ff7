// The spring-mounted tank coupled to the particles: a tank carrying still water, released from
// a displacement, oscillates at sqrt(k / (Mt + Mf)) (the water moves with the tank as a rigid
// body), stably although the fluid is four times heavier than the tank, and keeps its amplitude.
#include "physics/springMountedTank.hpp"
#include "solverCase.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

TEST_CASE("spring-mounted tank with water oscillates at sqrt(k / (Mt + Mf)), stably, with its amplitude kept",
          "[motion][sdof][physics]")
{
    // 0.4 m x 0.2 m of water (80 kg per metre), H/dx = 10; tank 20 kg; period 0.25 s.
    const double fluidMass = 1000.0 * 0.4 * 0.2, tankMass = 20.0, period = 0.25, z0 = 1e-3;
    const double omega = 2.0 * std::numbers::pi / period;
    const double k = (tankMass + fluidMass) * omega * omega;
    auto tank = std::make_shared<sph::SpringMountedTank>(sph::SpringMountedTank::Parameters{tankMass, k, 0.0},
                                                         z0, 0.0);
    auto solver = sphTest::solverFromText<2>(
        "dimension 2; dx 0.02; domain { min (0 0); max (0.4 0.3); } walls { layers auto; }"
        "regions { water { shape box; min (0 0); max (0.4 0.2); pressure hydrostatic; } }",
        "rho0 1000; nu 1e-6; g (0 -9.81); c0 20;", "model deltaSPH; hdx 2;", 1.0, 0.0, [](auto&) {}, tank);
    double mass = 0.0;
    for (std::size_t i = 0; i < solver.particles().size(); ++i)
        if (solver.particles().kind[i] == sph::Kind::fluid) mass += solver.particles().mass[i];
    REQUIRE(mass == Approx(fluidMass).epsilon(0.02));   // hydrostatic start: rho dx^2 per particle

    std::vector<double> upCrossings;
    double previousZ = solver.tank().displacement, previousT = 0.0, zMin = 0.0, zMax = 0.0;
    double firstPeriodPeak = 0.0, secondPeriodPeak = 0.0;
    while (solver.time() < 2.0 * period) {
        solver.advance(2.0 * period);
        const double z = solver.tank().displacement, t = solver.time();
        if (previousZ < 0.0 && z >= 0.0) upCrossings.push_back(previousT + (t - previousT) * (-previousZ) / (z - previousZ));
        zMin = std::min(zMin, z);
        zMax = std::max(zMax, z);
        double& peak = t <= period ? firstPeriodPeak : secondPeriodPeak;
        peak = std::max(peak, std::abs(z));
        previousZ = z;
        previousT = t;
    }
    // Released at +z0 with zero velocity: z crosses 0 upwards at 3T/4 and 7T/4.
    REQUIRE(upCrossings.size() == 2);
    const double measured = upCrossings[1] - upCrossings[0];
    INFO("period " << measured << " s (rigid added mass: " << period << " s), z in [" << zMin << ", " << zMax
                   << "], peak |z| in the first and second period " << firstPeriodPeak << ", " << secondPeriodPeak);
    CHECK(measured == Approx(period).epsilon(0.02));
    CHECK(upCrossings[0] == Approx(0.75 * period).epsilon(0.03));
    // At release the spring acts on the tank alone (the water's weight is still carried at rest),
    // which excites the tank-water acoustic mode (about 35 Hz here) on top of the slow one: the
    // peaks exceed z0 by a few per cent. Stability: no growth from the first period to the second.
    CHECK(-zMin > 0.95 * z0);
    CHECK(std::max(zMax, -zMin) < 1.05 * z0);
    CHECK(secondPeriodPeak <= 1.01 * firstPeriodPeak);
}
