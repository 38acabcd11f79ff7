// The wall velocity rule (sphSchemes `wallVelocity noSlip | freeSlip`, or one per face): the ghost
// velocity of a wall particle, and a channel flow along a wall that a free-slip wall leaves alone
// while a no-slip wall brakes it at the rate of Stokes' first problem.
#include "solverCase.hpp"

#include "models/schemeSettings.hpp"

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

TEST_CASE("wall velocity per face: each face its own rule, no-slip wins in a corner", "[walls][unit]")
{
    // A 3D tank, no-slip but for free-slip front and back walls (zMin, zMax).
    const sph::SchemeSettings schemes = sph::readSchemeSettings(sph::parseDictionary(
        "model deltaSPH;\nwallVelocity\n{\n    default noSlip;\n    zMin freeSlip;\n    zMax freeSlip;\n}\n",
        "system/sphSchemes"));
    const sph::WallVelocityRule<3> rule(schemes.wallVelocity, Vec<3>::Zero(), Vec<3>::Ones());
    const Vec<3> u(1.0, 2.0, 3.0);
    CHECK(rule.ghost(Vec<3>(0.5, 0.5, -0.1), u) == Vec<3>(1.0, 2.0, -3.0));   // behind zMin: mirror
    CHECK(rule.ghost(Vec<3>(0.5, 0.5, 1.1), u) == Vec<3>(1.0, 2.0, -3.0));    // behind zMax: mirror
    CHECK(rule.ghost(Vec<3>(0.5, -0.1, 0.5), u) == Vec<3>(-1.0, -2.0, -3.0)); // the floor: no slip
    CHECK(rule.ghost(Vec<3>(0.5, -0.1, 1.1), u) == Vec<3>(-1.0, -2.0, -3.0)); // floor and back: no slip
    CHECK(rule.ghost(Vec<3>(0.5, 0.5, 0.5), u) == Vec<3>(-1.0, -2.0, -3.0));  // behind no face: default
    CHECK(schemes.wallVelocity.describe(3) == "walls noSlip on xMin xMax yMin yMax, freeSlip on zMin zMax");

    // The one-word form is the same rule on every face, and its log words are unchanged.
    const sph::SchemeSettings word =
        sph::readSchemeSettings(sph::parseDictionary("wallVelocity freeSlip;", "system/sphSchemes"));
    CHECK(word.wallVelocity.describe(2) == "freeSlip walls");
    const sph::WallVelocityRule<2> mirror(word.wallVelocity, Vec<2>::Zero(), Vec<2>::Ones());
    CHECK(mirror.ghost(Vec<2>(-0.1, 1.1), Vec<2>(0.3, -0.7)) == Vec<2>(-0.3, 0.7));

    // A z face in a 2D case and an unknown face are refused, naming the file and line.
    CHECK_THROWS_WITH(sph::WallVelocityRule<2>(schemes.wallVelocity, Vec<2>::Zero(), Vec<2>::Ones()),
                      "system/sphSchemes line 5: wallVelocity face 'zMin' in a 2D case; its faces are xMin xMax yMin yMax");
    CHECK_THROWS_WITH(sph::readSchemeSettings(sph::parseDictionary("wallVelocity { top freeSlip; }", "system/sphSchemes")),
                      Catch::StartsWith("unknown key 'wallVelocity.top' in system/sphSchemes line 1"));
    CHECK_THROWS_WITH(sph::readSchemeSettings(sph::parseDictionary("wallVelocity { yMax slip; }", "system/sphSchemes")),
                      Catch::StartsWith("unknown wallVelocity setting 'slip' in system/sphSchemes line 1"));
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
        "rho0 1000; nu 0.01; g (0 0); c0 10;", "model deltaSPH; wallVelocity " + wallVelocity, 1.0, 0.0,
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
    CHECK(std::abs(channelVelocityAfter("freeSlip;", 0.05) - 1.0) < 1e-6);
    // No slip: each wall takes rho U 2 sqrt(nu t / pi) of momentum per unit length, so the mean
    // velocity falls by 4 sqrt(nu t / pi) / H = 0.226 at t = 1 s (the layers, about 2 sqrt(nu t) =
    // 0.2 m thick, do not meet). Measured at dx = 0.025 (four spacings across sqrt(nu t)): 0.2224,
    // 1.5 % below.
    const double lost = 1.0 - channelVelocityAfter("noSlip;", 0.025);
    const double stokes = 4.0 * std::sqrt(0.01 * 1.0 / std::numbers::pi);
    INFO("momentum lost " << lost << ", Stokes " << stokes);
    CHECK(std::abs(lost / stokes - 1.0) < 0.05);

    // A no-slip floor under a free-slip ceiling (the rule per face): only the floor brakes, so
    // the loss is half of Stokes' for two walls.
    const double floorOnly = 1.0 - channelVelocityAfter("{ yMin noSlip; yMax freeSlip; }", 0.025);
    INFO("momentum lost with a free-slip ceiling " << floorOnly << ", Stokes for one wall " << stokes / 2.0);
    CHECK(std::abs(floorOnly / (stokes / 2.0) - 1.0) < 0.05);
}
