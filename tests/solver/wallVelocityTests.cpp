// The wall velocity rule (sphSchemes `wallVelocity noSlip | freeSlip`): the ghost velocity of a
// wall particle, and a channel flow along a wall that a free-slip wall leaves alone while a
// no-slip wall brakes it at the rate of Stokes' first problem.
#include "solverCase.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using sph::Kind;
using sph::Vec;

TEST_CASE("wall velocity rule: no-slip reverses the Shepard velocity, free-slip only its wall-normal parts",
          "[walls][unit]")
{
    const Vec<2> lo(0.0, 0.0), hi(1.0, 2.0);
    const Vec<2> u(0.3, -0.7);
    const sph::WallVelocityRule<2> noSlip{sph::WallVelocity::noSlip, lo, hi};
    const sph::WallVelocityRule<2> freeSlip{sph::WallVelocity::freeSlip, lo, hi};
    const Vec<2> belowFloor(0.4, -0.025), besideRight(1.075, 1.0), corner(-0.025, 2.025);
    for (const Vec<2>& r : {belowFloor, besideRight, corner}) CHECK(noSlip.ghost(r, u) == Vec<2>(-0.3, 0.7));
    CHECK(freeSlip.ghost(belowFloor, u) == Vec<2>(0.3, 0.7));    // tangential x kept, normal y reversed
    CHECK(freeSlip.ghost(besideRight, u) == Vec<2>(-0.3, -0.7)); // normal x reversed, tangential y kept
    CHECK(freeSlip.ghost(corner, u) == Vec<2>(-0.3, 0.7));       // behind two faces: both reversed

    const sph::WallVelocityRule<3> freeSlip3{sph::WallVelocity::freeSlip, Vec<3>::Zero(), Vec<3>::Ones()};
    CHECK(freeSlip3.ghost(Vec<3>(0.5, 0.5, 1.1), Vec<3>(1.0, 2.0, 3.0)) == Vec<3>(1.0, 2.0, -3.0));
}

namespace {

// A channel periodic in x between a floor and a ceiling 1 m apart, full of fluid moving at
// U = 0.1 m/s along x, g = 0, nu = 0.01 m^2/s; mean velocity after t = 1 s.
double channelVelocityAfter(const std::string& wallVelocity, double dx)
{
    const double U = 0.1;
    auto solver = sphTest::solverFromText<2>(
        "dimension 2; dx " + std::to_string(dx) +
            "; domain { min (0 0); max (0.5 1); } periodic (x); walls { layers auto; }"
            "regions { all { shape box; min (0 0); max (0.5 1); } }",
        "rho0 1000; nu 0.01; g (0 0); c0 10;", "model deltaSPH; wallVelocity " + wallVelocity + ";", 1.0, 0.0,
        [U](sph::ParticleSet<2>& p) {
            for (std::size_t i = 0; i < p.size(); ++i)
                if (p.kind[i] == Kind::fluid) p.velocity[i] = Vec<2>(U, 0.0);
        });
    while (solver.time() < 1.0 - 1e-12) solver.advance(1.0);
    double m = 0.0, mu = 0.0;
    const auto& p = solver.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != Kind::fluid) continue;
        m += p.mass[i];
        mu += p.mass[i] * p.velocity[i][0];
    }
    return mu / m / U;
}

} // namespace

TEST_CASE("free-slip walls leave a uniform channel flow alone, no-slip walls brake it as in Stokes' first problem",
          "[solver][walls][physics]")
{
    // Free slip: every wall ghost shows the fluid's own velocity, so no pair has a shear; what is
    // left is the round-off of the pressure (3e-8 of U measured, against 0.22 for no-slip).
    CHECK(std::abs(channelVelocityAfter("freeSlip", 0.05) - 1.0) < 1e-6);
    // No slip: each wall takes rho U 2 sqrt(nu t / pi) of momentum per unit length, so the mean
    // velocity falls by 4 sqrt(nu t / pi) / H = 0.226 at t = 1 s (the layers, about 2 sqrt(nu t) =
    // 0.2 m thick, do not meet). Measured at dx = 0.025 (four spacings across sqrt(nu t)): 0.2224,
    // 1.5 % below.
    const double lost = 1.0 - channelVelocityAfter("noSlip", 0.025);
    const double stokes = 4.0 * std::sqrt(0.01 * 1.0 / std::numbers::pi);
    INFO("momentum lost " << lost << ", Stokes " << stokes);
    CHECK(std::abs(lost / stokes - 1.0) < 0.05);
}
