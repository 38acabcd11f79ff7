// Unit tests of the Riemann-SPH pieces (docs/riemannSPH.md, terms/riemannFluxes.hpp,
// terms/slopeLimiter.hpp): star states against the exact linear acoustic solution, the split of the
// pair fluxes into centred + diffusive parts, the limiters on their defining cases, the MUSCL
// reconstruction (no diffusion of a linear field), the conservation and the sign of the powers.
#include "../deltaStar/deltaStarScene.hpp"

#include "models/riemannSettings.hpp"
#include "terms/continuity.hpp"
#include "terms/pressureGradient.hpp"
#include "terms/riemannFluxes.hpp"
#include "terms/slopeLimiter.hpp"

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

using dsTest::Block;
using sph::Kind;
using sph::Mat;
using sph::Vec;

namespace {

// The star state of the linearised Riemann problem with left/right impedances ZL, ZR (from the
// two characteristic relations p* + ZL U* = pL + ZL UL, p* - ZR U* = pR - ZR UR); the terms of
// terms/riemannFluxes.hpp use it with ZL = ZR = rho0 c0 and, for p*, the velocity jump scaled by beta.
struct AcousticStarState {
    double u = 0.0;
    double p = 0.0;
};
[[nodiscard]] inline AcousticStarState acousticStarState(double uL, double uR, double pL, double pR, double zL, double zR)
{
    const double zSum = zL + zR;
    return {(zL * uL + zR * uR - (pR - pL)) / zSum, (zR * pL + zL * pR - zL * zR * (uR - uL)) / zSum};
}

constexpr double rho0 = 1000.0, c0 = 20.0;

// The exact solution at x = 0, t > 0 of the linear acoustic Riemann problem
// q_t + A q_x = 0, q = (p, U), A = [[0, rho c^2], [1/rho, 0]], q = qL for x < 0 and qR for x > 0:
// each characteristic field is carried from the side its wave comes from (lambda > 0: from the left).
Eigen::Vector2d exactInterfaceState(const Eigen::Vector2d& qL, const Eigen::Vector2d& qR, double rho, double c)
{
    Eigen::Matrix2d A;
    A << 0.0, rho * c * c, 1.0 / rho, 0.0;
    const Eigen::EigenSolver<Eigen::Matrix2d> eig(A);
    const Eigen::Matrix2d R = eig.eigenvectors().real();
    const Eigen::Vector2d lambda = eig.eigenvalues().real();
    const Eigen::Vector2d aL = R.inverse() * qL, aR = R.inverse() * qR;
    Eigen::Vector2d a;
    for (int k = 0; k < 2; ++k) a[k] = lambda[k] > 0.0 ? aL[k] : aR[k];
    return R * a;
}

// Random densities rho0 (1 +- 1 %), p = c0^2 (rho - rho0), velocities |u| <= 0.5 m/s.
void randomise(Block& b, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    for (std::size_t i = 0; i < b.set.size(); ++i) {
        b.set.density[i] = rho0 * (1.0 + 0.01 * uniform(rng));
        b.set.pressure[i] = c0 * c0 * (b.set.density[i] - rho0);
        b.set.velocity[i] = Vec<2>(0.5 * uniform(rng), 0.5 * uniform(rng));
    }
    b.refresh();
}

const sph::DissipationSwitch switchOff{1.0, 1.0, 0.0};

} // namespace

TEST_CASE("acoustic star state equals the exact linear acoustic solution at the interface", "[riemann][starState]")
{
    struct Pair {
        double pL, pR, uL, uR;
    };
    // compression, expansion, a pure pressure jump, a pure velocity jump, both
    for (const Pair s : {Pair{1.0e3, 2.5e3, 0.3, -0.2}, Pair{-400.0, 900.0, -0.5, 0.7}, Pair{5.0e3, 0.0, 0.0, 0.0},
                         Pair{0.0, 0.0, 1.0, -1.0}, Pair{-2.0e3, 3.0e3, 0.1, 0.4}}) {
        const double Z = rho0 * c0;
        const AcousticStarState star = acousticStarState(s.uL, s.uR, s.pL, s.pR, Z, Z);
        const Eigen::Vector2d exact =
            exactInterfaceState(Eigen::Vector2d(s.pL, s.uL), Eigen::Vector2d(s.pR, s.uR), rho0, c0);
        INFO("pL " << s.pL << " pR " << s.pR << " uL " << s.uL << " uR " << s.uR << ": star (" << star.p << ", "
                   << star.u << "), exact (" << exact[0] << ", " << exact[1] << ")");
        CHECK(star.p == Approx(exact[0]).margin(1e-9 * Z));
        CHECK(star.u == Approx(exact[1]).margin(1e-12));
        // Equal impedance: the closed forms of docs/riemannSPH.md.
        CHECK(star.u == Approx(0.5 * (s.uL + s.uR) + (s.pL - s.pR) / (2.0 * Z)).margin(1e-12));
        CHECK(star.p == Approx(0.5 * (s.pL + s.pR) + 0.5 * Z * (s.uL - s.uR)).margin(1e-9 * Z));

        // Unequal impedances: the two characteristic relations hold across the two waves.
        const double zL = 0.7 * Z, zR = 2.3 * Z;
        const AcousticStarState u = acousticStarState(s.uL, s.uR, s.pL, s.pR, zL, zR);
        CHECK(u.p + zL * u.u == Approx(s.pL + zL * s.uL).margin(1e-9 * Z));
        CHECK(u.p - zR * u.u == Approx(s.pR - zR * s.uR).margin(1e-9 * Z));
    }
    // A rigid right state (ZR -> inf) imposes its velocity.
    const AcousticStarState wall = acousticStarState(0.4, 0.0, 100.0, 100.0, rho0 * c0, 1e12 * rho0 * c0);
    CHECK(wall.u == Approx(0.0).margin(1e-9));
    CHECK(wall.p == Approx(100.0 + rho0 * c0 * 0.4).epsilon(1e-9));
}

TEST_CASE("centred parts + Theta^rho and Theta^u give the star-state fluxes of one pair (limiter none, switch off)",
          "[riemann][split]")
{
    // Two particles: i at the origin, j in the support; arbitrary states.
    sph::ParticleSet<2> set;
    set.add(Vec<2>(0.0, 0.0), Vec<2>(0.3, -0.1), 1003.0, c0 * c0 * 3.0, 0.1, Kind::fluid);
    set.add(Vec<2>(0.06, 0.025), Vec<2>(-0.2, 0.25), 998.5, c0 * c0 * -1.5, 0.1, Kind::fluid);
    std::vector<double> volume, mask;
    sphTest::fillVolumeAndMask(set, volume, mask);
    const sph::StageFields<2> f = sphTest::stageFields(set, volume, mask);
    const sph::WendlandC2<2> kernel(0.05);
    const Vec<2> rij = set.position[0] - set.position[1];
    const double r = rij.norm();
    REQUIRE(r < kernel.support());
    const sph::PairGeometry<2> g{1, rij, r * r, r, kernel.gradient(rij, r), 0.0, 0.0};

    sph::Rates<2> out;
    out.resize(2);
    const sph::CentredContinuity<2> centredRho;
    const sph::RiemannDensityDiffusion<2, sph::NoReconstruction> thetaRho(rho0, c0);
    const sph::ConservativePressureGradient<2> centredU;
    const sph::RiemannVelocityDiffusion<2, sph::NoReconstruction> thetaU(rho0, c0, switchOff);
    sph::CentredContinuity<2>::Sum s1;
    sph::RiemannDensityDiffusion<2, sph::NoReconstruction>::Sum s2;
    sph::ConservativePressureGradient<2>::Sum s3;
    sph::RiemannVelocityDiffusion<2, sph::NoReconstruction>::Sum s4;
    centredRho.pair(f, 0, g, s1);
    thetaRho.pair(f, 0, g, s2);
    centredU.pair(f, 0, g, s3);
    thetaU.pair(f, 0, g, s4);
    centredRho.finish(f, 0, s1, out);
    thetaRho.finish(f, 0, s2, out);
    centredU.finish(f, 0, s3, out);
    thetaU.finish(f, 0, s4, out);

    // The Riemann form: e from i to j, star state with Z = rho0 c0 on both sides.
    const Vec<2> e = -rij / r;
    const double uL = set.velocity[0].dot(e), uR = set.velocity[1].dot(e);
    const double Z = rho0 * c0;
    const AcousticStarState star = acousticStarState(uL, uR, set.pressure[0], set.pressure[1], Z, Z);
    const Vec<2> uStar = star.u * e + (0.5 * (set.velocity[0] + set.velocity[1]) - 0.5 * (uL + uR) * e);
    const double rhoI = set.density[0];
    const double drhodt = 2.0 * rhoI * (set.velocity[0] - uStar).dot(g.gradW) * volume[1];
    const Vec<2> dudt = -(2.0 / rhoI) * star.p * volume[1] * g.gradW;
    INFO("drho/dt " << out.drhodt[0] << " vs " << drhodt << ", du/dt " << out.dudt[0].transpose() << " vs "
                    << dudt.transpose());
    CHECK(out.drhodt[0] == Approx(drhodt).epsilon(1e-12));
    CHECK((out.dudt[0] - dudt).norm() < 1e-12 * dudt.norm());
    // The diffusive parts alone are not zero here (the test can tell them from the centred parts).
    CHECK(std::abs(rhoI * s2.diffusion / Z) > 1e-3 * std::abs(drhodt));
}

TEST_CASE("limiters on their defining cases", "[riemann][limiter]")
{
    const double inf = std::numeric_limits<double>::infinity();
    for (double theta : {-inf, -10.0, -1.0, -0.3, 0.0}) {
        CHECK(sph::MinmodLimiter::phi(theta) == 0.0);
        CHECK(sph::VanLeerLimiter::phi(theta) == 0.0);
        CHECK(sph::VanAlbadaLimiter::phi(theta) == 0.0);
        CHECK(sph::NoReconstruction::phi(theta) == 0.0);
    }
    CHECK(sph::MinmodLimiter::phi(1.0) == 1.0);
    CHECK(sph::VanLeerLimiter::phi(1.0) == 1.0);
    CHECK(sph::VanAlbadaLimiter::phi(1.0) == 1.0);
    CHECK(sph::NoReconstruction::phi(1.0) == 0.0);
    // minmod: phi = theta below 1, capped at 1 above.
    CHECK(sph::MinmodLimiter::phi(0.4) == 0.4);
    for (double theta : {1.5, 10.0, 1e8, inf}) CHECK(sph::MinmodLimiter::phi(theta) == 1.0);
    // van Leer: 2 theta / (1 + theta) -> 2.
    CHECK(sph::VanLeerLimiter::phi(0.5) == Approx(2.0 / 3.0).epsilon(1e-15));
    CHECK(sph::VanLeerLimiter::phi(3.0) == Approx(1.5).epsilon(1e-15));
    CHECK(sph::VanLeerLimiter::phi(1e6) == Approx(2.0).epsilon(1e-5));
    CHECK(sph::VanLeerLimiter::phi(inf) == 2.0);
    // van Albada: (theta^2 + theta) / (theta^2 + 1) -> 1, with its maximum 1.207 at theta = 1 + sqrt 2.
    CHECK(sph::VanAlbadaLimiter::phi(0.5) == Approx(0.6).epsilon(1e-15));
    CHECK(sph::VanAlbadaLimiter::phi(1.0 + std::sqrt(2.0)) == Approx(0.5 * (1.0 + std::sqrt(2.0))).epsilon(1e-14));
    CHECK(sph::VanAlbadaLimiter::phi(1e6) == Approx(1.0).epsilon(1e-5));
    CHECK(sph::VanAlbadaLimiter::phi(inf) == 1.0);
    // Continuous across theta = 1, where the written forms change.
    for (double theta : {1.0 - 1e-12, 1.0 + 1e-12}) {
        CHECK(sph::VanLeerLimiter::phi(theta) == Approx(1.0).epsilon(1e-11));
        CHECK(sph::VanAlbadaLimiter::phi(theta) == Approx(1.0).epsilon(1e-11));
    }
}

TEST_CASE("limited jump: zero for a linear field, the sign of the particle difference, antisymmetric",
          "[riemann][limiter]")
{
    // linear field: a_i = a_j = d -> theta = 1 on both sides -> no jump
    CHECK(sph::limitedJump<sph::MinmodLimiter>(0.7, 0.7, 0.7) == 0.0);
    CHECK(sph::limitedJump<sph::VanLeerLimiter>(0.7, 0.7, 0.7) == 0.0);
    CHECK(sph::limitedJump<sph::VanAlbadaLimiter>(0.7, 0.7, 0.7) == 0.0);
    CHECK(sph::limitedJump<sph::NoReconstruction>(0.7, 0.7, 0.7) == 0.7);
    // a step (gradients zero: theta = -1) -> first order, the full difference
    CHECK(sph::limitedJump<sph::VanLeerLimiter>(-2.0, 0.0, 0.0) == -2.0);
    // no difference -> no jump, whatever the gradients
    CHECK(sph::limitedJump<sph::VanLeerLimiter>(0.0, 3.0, -1.0) == 0.0);
    std::mt19937 rng(5u);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    for (int k = 0; k < 1000; ++k) {
        const double d = uniform(rng), ai = 2.0 * uniform(rng), aj = 2.0 * uniform(rng);
        for (double jump : {sph::limitedJump<sph::MinmodLimiter>(d, ai, aj),
                            sph::limitedJump<sph::VanLeerLimiter>(d, ai, aj),
                            sph::limitedJump<sph::VanAlbadaLimiter>(d, ai, aj)}) {
            CHECK(jump * d >= 0.0);
            CHECK(std::abs(jump) <= std::abs(d));
        }
        CHECK(sph::limitedJump<sph::VanLeerLimiter>(-d, -aj, -ai) == -sph::limitedJump<sph::VanLeerLimiter>(d, ai, aj));
    }
}

TEST_CASE("low-dissipation switch: beta = 1 off, compression reading acts only on approaching pairs",
          "[riemann][switch]")
{
    const sph::DissipationSwitch compression{0.0, 1.0, 3.0 / c0}, expansion{0.0, -1.0, 3.0 / c0};
    for (double approach : {-5.0, -0.1, 0.0, 0.1, 5.0}) CHECK(switchOff.beta(approach) == 1.0);
    CHECK(compression.beta(-0.5) == 0.0);
    CHECK(compression.beta(0.5) == Approx(3.0 * 0.5 / c0).epsilon(1e-15));
    CHECK(compression.beta(100.0) == 1.0);
    CHECK(expansion.beta(0.5) == 0.0);
    CHECK(expansion.beta(-0.5) == Approx(3.0 * 0.5 / c0).epsilon(1e-15));
}

TEMPLATE_TEST_CASE("MUSCL: no diffusion of linear pressure and velocity fields on a jittered lattice interior",
                   "[riemann][muscl]", sph::MinmodLimiter, sph::VanLeerLimiter, sph::VanAlbadaLimiter)
{
    Block b(24, 24, 0.2, 31u);
    randomise(b, 32u);
    const Vec<2> slope(0.01, -0.004);   // d rho / dx [kg/m^4 per m]: 1 % over the block
    Mat<2> A;
    A << 0.3, -1.2, 2.0, -0.3;
    for (std::size_t i = 0; i < b.set.size(); ++i) {
        b.set.density[i] = rho0 * (1.0 + slope.dot(b.set.position[i]));
        b.set.pressure[i] = c0 * c0 * (b.set.density[i] - rho0);
        b.set.velocity[i] = Vec<2>(0.1, -0.2) + A * b.set.position[i];
    }
    b.refresh();
    b.renormalise();
    b.evaluate(sph::RiemannDensityDiffusion<2, TestType>(rho0, c0), sph::RiemannVelocityDiffusion<2, TestType>(rho0, c0, switchOff));
    const sph::Rates<2> muscl = b.rates;
    b.evaluate(sph::RiemannDensityDiffusion<2, sph::NoReconstruction>(rho0, c0),
               sph::RiemannVelocityDiffusion<2, sph::NoReconstruction>(rho0, c0, switchOff));
    const sph::Rates<2> first = b.rates;
    int interior = 0;
    double worstRho = 0.0, worstU = 0.0, firstRho = 0.0, firstU = 0.0;
    for (std::size_t i = 0; i < b.set.size(); ++i) {
        if (b.depth(i) < 2.0 * b.h + 0.2 * b.dx) continue;
        ++interior;
        worstRho = std::max(worstRho, std::abs(muscl.drhodt[i]));
        worstU = std::max(worstU, muscl.dudt[i].norm());
        firstRho = std::max(firstRho, std::abs(first.drhodt[i]));
        firstU = std::max(firstU, first.dudt[i].norm());
    }
    std::printf("[muscl %s] %d interior particles: max |Theta^rho| %.2e (first order %.2e), max |Theta^u| %.2e (first "
                "order %.2e)\n",
                TestType::name, interior, worstRho, firstRho, worstU, firstU);
    REQUIRE(interior > 100);
    // The renormalised gradients are exact for linear fields, so theta = 1 and the jumps vanish to
    // round-off; the first-order terms are O(1) of the field's variation over a pair.
    CHECK(worstRho < 1e-9 * firstRho);
    CHECK(worstU < 1e-9 * firstU);
    CHECK(firstRho > 1e-3);
    CHECK(firstU > 1e-3);
}

TEMPLATE_TEST_CASE("Theta^rho keeps sum V, Theta^u keeps momentum, both powers non-positive (random fields)",
                   "[riemann][conservation]", sph::NoReconstruction, sph::MinmodLimiter, sph::VanLeerLimiter,
                   sph::VanAlbadaLimiter)
{
    Block b(20, 20, 0.25, 41u);
    randomise(b, 42u);
    b.renormalise();
    for (const sph::DissipationSwitch sw : {switchOff, sph::DissipationSwitch{0.0, 1.0, 3.0 / c0}}) {
        b.evaluate(sph::RiemannDensityDiffusion<2, TestType>(rho0, c0),
                   sph::RiemannVelocityDiffusion<2, TestType>(rho0, c0, sw));
        double volumeRate = 0.0, volumeScale = 0.0, pRho = 0.0, pU = 0.0;
        Vec<2> momentumRate = Vec<2>::Zero();
        double momentumScale = 0.0;
        for (std::size_t i = 0; i < b.set.size(); ++i) {
            const double m = b.set.mass[i], rho = b.set.density[i];
            // dV_i/dt = -(V_i / rho_i) drho_i/dt
            volumeRate += b.volume[i] / rho * b.rates.drhodt[i];
            volumeScale += std::abs(b.volume[i] / rho * b.rates.drhodt[i]);
            momentumRate += m * b.rates.dudt[i];
            momentumScale += m * b.rates.dudt[i].norm();
            pRho += m * b.set.pressure[i] / (rho * rho) * b.rates.drhodt[i];
            pU += m * b.set.velocity[i].dot(b.rates.dudt[i]);
        }
        std::printf("[theta %s floor %g] sum dV/dt %.2e of %.2e, |sum m du/dt| %.2e of %.2e, power rho %.3e W, u %.3e W\n",
                    TestType::name, sw.floor, volumeRate, volumeScale, momentumRate.norm(), momentumScale, pRho, pU);
        CHECK(std::abs(volumeRate) < 1e-13 * volumeScale);
        CHECK(momentumRate.norm() < 1e-13 * momentumScale);
        CHECK(volumeScale > 0.0);
        CHECK(momentumScale > 0.0);
        CHECK(pRho < 0.0);
        CHECK(pU < 0.0);
    }
}

TEST_CASE("Theta^rho with wall particles: a hydrostatic (linear) pressure continued into the wall is not diffused",
          "[riemann][walls]")
{
    // A jittered block whose lowest 4 rows are wall particles carrying the linear continuation of the
    // fluid's density (what the Adami filling gives for hydrostatics); the wall takes the fluid's
    // gradient, so every pair's jump vanishes. (A wall with its own, zero, gradient would give
    // theta = -1 on its side and half the difference as jump.) The jitter keeps the first-order sum
    // from cancelling by symmetry, so it is a non-zero reference.
    Block b(20, 16, 0.2, 1u);
    const double slope = -0.02;   // d rho / dy
    for (std::size_t i = 0; i < b.set.size(); ++i) {
        if (b.set.position[i][1] < 4.0 * b.dx) b.set.kind[i] = Kind::wall;
        b.set.density[i] = rho0 * (1.0 + slope * b.set.position[i][1]);
        b.set.pressure[i] = c0 * c0 * (b.set.density[i] - rho0);
    }
    b.refresh();
    b.renormalise();
    b.evaluate(sph::RiemannDensityDiffusion<2, sph::VanLeerLimiter>(rho0, c0));
    const sph::Rates<2> muscl = b.rates;
    b.evaluate(sph::RiemannDensityDiffusion<2, sph::NoReconstruction>(rho0, c0));
    double worst = 0.0, first = 0.0;
    int nearWall = 0;
    for (std::size_t i = 0; i < b.set.size(); ++i) {
        const double y = b.set.position[i][1];
        const double x = b.set.position[i][0];
        if (b.set.kind[i] != Kind::fluid || y > 4.0 * b.dx + 2.0 * b.h) continue;   // fluid rows seeing the wall
        if (x < 2.0 * b.h || x > b.nx * b.dx - 2.0 * b.h) continue;                  // away from the side faces
        ++nearWall;
        worst = std::max(worst, std::abs(muscl.drhodt[i]));
        first = std::max(first, std::abs(b.rates.drhodt[i]));
    }
    std::printf("[theta walls] %d fluid particles next to the wall: max |Theta^rho| %.2e (first order %.2e)\n", nearWall,
                worst, first);
    REQUIRE(nearWall > 20);
    CHECK(worst < 1e-9 * first);
    CHECK(first > 1e-3);
}

TEST_CASE("riemann settings: defaults vanLeer, no switch (the source's), eta 3, and the words map to the switch constants",
          "[riemann][settings]")
{
    const auto read = [](const std::string& text) {
        return sph::readRiemannSettings(sph::parseDictionary(text, "system/sphSchemes"));
    };
    const sph::RiemannSettings d = read("model riemannSPH;");
    CHECK(d.limiter == sph::RiemannLimiter::vanLeer);
    CHECK(d.lowDissipation == sph::LowDissipation::off);
    CHECK(d.eta == 3.0);
    CHECK(sph::describe(d) == "riemann { limiter vanLeer; lowDissipation off; } (the source's Riemann-SPH: MUSCL, no switch)");
    CHECK(sph::describe(read("riemann { lowDissipation expansion; eta 2; }")) ==
          "riemann { limiter vanLeer; lowDissipation expansion; eta 2; } (departs from the source: low-dissipation switch on)");
    CHECK(sph::describe(read("riemann { limiter none; }")) ==
          "riemann { limiter none; lowDissipation off; } (departs from the source: first order, no MUSCL)");
    CHECK(read("riemann { lowDissipation on; }").lowDissipation == sph::LowDissipation::expansion);
    CHECK(read("riemann { lowDissipation compression; }").lowDissipation == sph::LowDissipation::compression);
    CHECK(read("riemann { limiter none; }").limiter == sph::RiemannLimiter::none);
    CHECK(read("riemann { limiter minmod; }").limiter == sph::RiemannLimiter::minmod);
    CHECK(read("riemann { limiter vanAlbada; }").limiter == sph::RiemannLimiter::vanAlbada);
    const sph::DissipationSwitch off = read("riemann { lowDissipation off; }").dissipationSwitch(c0);
    CHECK(off.beta(0.3) == 1.0);
    CHECK(off.beta(-0.3) == 1.0);
    const sph::DissipationSwitch expansion = read("riemann { lowDissipation expansion; eta 2; }").dissipationSwitch(c0);
    CHECK(expansion.beta(0.3) == 0.0);   // approaching pair
    CHECK(expansion.beta(-0.3) == Approx(2.0 * 0.3 / c0).epsilon(1e-15));
    const sph::DissipationSwitch compression = read("riemann { lowDissipation compression; }").dissipationSwitch(c0);
    CHECK(compression.beta(0.3) == Approx(3.0 * 0.3 / c0).epsilon(1e-15));
    CHECK(compression.beta(-0.3) == 0.0);
}
