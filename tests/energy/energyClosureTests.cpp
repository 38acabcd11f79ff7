// Closure of the discrete energy balance in short runs (docs/theory.md "Discrete energy balance"): a heaving tank,
// 20 x 10 particles, the energy function object on the solver's RK stages; the explicit Q_N
// (the numerical parts' powers + wall pressure work + shift term, integrated with the RK4 weights)
// against the residual Q_N = Etotal - Etotal(0) - W_NF - Q_V, relative to the energy exchanged W_NF.
// The measured numbers are printed; the bounds are a few times the measurements.
#include "case/caseDirectory.hpp"
#include "dictionary/dictionary.hpp"
#include "functionObjects/energy.hpp"
#include "models/modelRegistry.hpp"
#include "models/schemeSettings.hpp"
#include "physics/tankMotion.hpp"
#include "setup/initialState.hpp"
#include "solver/fluidSolver.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <cstdio>
#include <filesystem>
#include <random>

using sph::Vec;
namespace fs = std::filesystem;

namespace {

const std::string setupText = "dimension 2; dx 0.005; domain { min (0 0); max (0.1 0.1); } walls { layers auto; }"
                              "regions { water { shape box; min (0 0); max (0.1 0.05); pressure hydrostatic; } }";
const std::string physicalText = "rho0 1000; nu 1e-6; g (0 -9.81); c0 50;";

struct Closure {
    double workNF = 0.0, explicitQN = 0.0, residualQN = 0.0, viscous = 0.0, wall = 0.0;
    [[nodiscard]] double mismatch() const { return std::abs(explicitQN - residualQN) / std::abs(workNF); }
};

// sphFoam's set-up (solverRun.cpp) with the heave of the tutorial, run to endTime with an energy object.
Closure run(const std::string& schemesText, double endTime, double cfl = 1.0)
{
    const auto setup = sph::readSetupSettings<2>(sph::parseDictionary(setupText, "system/caseSetupDict"));
    const auto fluid = sph::readFluidProperties<2>(sph::parseDictionary(physicalText, "constant/physicalProperties"));
    const sph::Dictionary schemes = sph::parseDictionary(schemesText, "system/sphSchemes");
    sph::SetupSummary summary;
    sph::ParticleSet<2> particles = sph::buildInitialState<2>(setup, fluid, 2.0, summary);
    sph::SolverSetup<2> s;
    s.fluid = fluid;
    s.dx = setup.dx;
    s.h = 2.0 * setup.dx;
    s.cfl = cfl;
    for (int a = 0; a < 2; ++a) {
        s.boxLo[a] = setup.domainMin[a] - (summary.wallLayers + 1) * setup.dx;
        s.boxHi[a] = setup.domainMax[a] + (summary.wallLayers + 1) * setup.dx;
    }
    const sph::HeaveMotion heave = sph::heaveMotion(
        sph::readMotionSettings(sph::parseDictionary("type heave; heave { amplitude 0.057; frequency 6.51; decay 0.78; }",
                                                     "constant/motionProperties")));
    s.tank = std::make_shared<sph::PrescribedMotion<sph::HeaveMotion>>(heave);
    s.up = Vec<2>(0.0, 1.0);
    s.wallVelocity = sph::WallVelocityRule<2>{sph::readSchemeSettings(schemes).wallVelocity, setup.domainMin, setup.domainMax};
    s.freeSurfaceEveryStage = sph::readSchemeSettings(schemes).freeSurfaceEveryStage;
    auto model = sph::makeModel<2>(schemes, fluid, sph::ModelContext{s.h, s.dx});
    sph::FluidSolver<2> solver(std::move(particles), s, std::move(model), 0.0, 0);

    std::random_device rd;
    const fs::path root = fs::temp_directory_path() / ("sphFoam-closure-" + std::to_string(rd()));
    sph::Energy<2> energy("energy", sph::parseDictionary("type energy; writeInterval 1;", "system/controlDict"),
                          sph::CaseDirectory(root), 0.0);
    solver.addStageObserver(&energy);
    energy.execute(solver.view());
    const sph::EnergyTerms e0 = sph::energyTerms(solver.view());
    while (solver.time() < endTime * (1.0 - 1e-12)) {
        solver.advance(endTime);
        solver.refreshDerivedFields();
        energy.execute(solver.view());
    }
    const sph::EnergyTerms e1 = sph::energyTerms(solver.view());
    const sph::EnergyIntegrals& q = energy.integrals();
    const std::vector<sph::EnergyPart> parts = solver.model().energyParts();
    Closure c;
    c.workNF = q.nonInertial;
    c.viscous = q.viscous;
    c.wall = q.wall;
    c.explicitQN = q.wall + q.shift;
    for (std::size_t k = 0; k < parts.size(); ++k)
        if (parts[k].role == sph::EnergyRole::numerical) c.explicitQN += q.parts[k];
    c.residualQN = (e1.kinetic + e1.potential + e1.elastic) - (e0.kinetic + e0.potential + e0.elastic) - q.nonInertial -
                   q.viscous;
    fs::remove_all(root);
    std::printf("closure %-40s t %.3g: WNF %.5g QV %.4g QN %.6g QNresidual %.6g (wall %.4g) |QN - QNres| / WNF %.3g\n",
                schemesText.c_str(), endTime, c.workNF, c.viscous, c.explicitQN, c.residualQN, c.wall, c.mismatch());
    return c;
}

} // namespace

TEST_CASE("energy closure: deltaSPH, explicit and residual Q_N agree", "[energy][closure]")
{
    const Closure c = run("model deltaSPH;", 0.15);
    CHECK(c.workNF > 1.0);
    CHECK(c.explicitQN < 0.0);
    CHECK(c.mismatch() < 2e-3);
}

TEST_CASE("energy closure: deltaSPH with free-slip walls, explicit and residual Q_N agree", "[energy][closure][walls]")
{
    // The wall ghosts of the viscous term change (mirrored, not reversed); Q_V is still the power
    // of the force the model applies, so the balance closes as with no-slip walls, and the walls
    // take less: the free-slip Q_V is smaller in magnitude than the no-slip one.
    const Closure freeSlip = run("model deltaSPH; wallVelocity freeSlip;", 0.15);
    const Closure noSlip = run("model deltaSPH;", 0.15);
    CHECK(freeSlip.workNF > 1.0);
    CHECK(freeSlip.mismatch() < 2e-3);
    CHECK(freeSlip.viscous < 0.0);
    CHECK(std::abs(freeSlip.viscous) < std::abs(noSlip.viscous));
}

TEST_CASE("energy closure: riemannSPH, explicit and residual Q_N agree", "[energy][closure]")
{
    const Closure c = run("model riemannSPH;", 0.15);
    CHECK(c.explicitQN < 0.0);
    CHECK(c.mismatch() < 2e-3);
}

TEST_CASE("energy closure: deltaStarSPH and rhodSPH, explicit and residual Q_N agree", "[energy][closure]")
{
    // deltaStarSPH: with delta_i capped at 0.1 h c0 (deltaMax) its step is the acoustic one, as
    // deltaSPH's, no longer cut by the diffusive limit; the residual left is then RK4 error at the
    // impact near t = 0.08 s, which falls with the step. Measured with the free surface detected
    // once per step: 0.66 % at CFL 1, 4e-6 at 0.25 (at every stage, as before c. 2026-12-14: 1.17 %
    // and 0.099 %).
    const Closure starCoarse = run("model deltaStarSPH;", 0.15, 1.0);
    const Closure starFine = run("model deltaStarSPH;", 0.15, 0.25);
    INFO("deltaStarSPH |QN - QNres| / WNF at CFL 1 and 0.25: " << starCoarse.mismatch() << ", " << starFine.mismatch());
    CHECK(starCoarse.mismatch() < 2e-2);
    CHECK(starFine.mismatch() < 2e-3);
    CHECK(starFine.mismatch() < 0.25 * starCoarse.mismatch());
    // rhodSPH at CFL 1 leaves 0.50 % (measured; 1.1 % with the free surface detected at every
    // stage): RK4 error, which CFL 0.5 takes to 1.2e-4 (0.2 % at every stage).
    const Closure coarse = run("model rhodSPH;", 0.15, 1.0);
    const Closure fine = run("model rhodSPH;", 0.15, 0.5);
    CHECK(coarse.mismatch() < 3e-2);
    CHECK(fine.mismatch() < 5e-3);
    CHECK(fine.mismatch() < 0.5 * coarse.mismatch());
}

TEST_CASE("energy closure: the free surface detected once per step restores RK4's order (deltaStarSPH, rhodSPH)",
          "[energy][closure][freeSurface]")
{
    for (const char* model : {"deltaStarSPH", "rhodSPH"}) {
        const std::string once = std::string("model ") + model + ";";
        const std::string every = once + " freeSurfaceUpdate stage;";
        const double onceCoarse = run(once, 0.15, 0.5).mismatch(), onceFine = run(once, 0.15, 0.25).mismatch();
        const double everyCoarse = run(every, 0.15, 0.5).mismatch(), everyFine = run(every, 0.15, 0.25).mismatch();
        std::printf("[closure order] %s |QN - QNres| / WNF at CFL 0.5 / 0.25: once per step %.3g / %.3g (ratio %.3g), "
                    "every stage %.3g / %.3g (ratio %.3g)\n",
                    model, onceCoarse, onceFine, onceCoarse / onceFine, everyCoarse, everyFine, everyCoarse / everyFine);
        // Measured: once per step 1.05e-4 / 4.0e-6 (deltaStarSPH), 1.17e-4 / 5.5e-6 (rhodSPH), ratios
        // 26 and 21 (RK4: 16); every stage 8.0e-3 / 9.8e-4 and 5.5e-4 / 9.7e-5, ratios 8.2 and 5.6.
        INFO(model);
        CHECK(onceCoarse / onceFine > 12.0);
        CHECK(onceFine < 2e-5);
        CHECK(onceFine < 0.1 * everyFine);
    }
}

TEST_CASE("energy closure: standardSPH, the residual is the time-integration error and shrinks with dt",
          "[energy][closure]")
{
    // No diffusive term: the explicit Q_N is the wall pressure work alone; the rest of the residual
    // is RK4's error on the undamped acoustic noise, which falls steeply with the step.
    const Closure coarse = run("model standardSPH;", 0.05, 1.0);
    const Closure fine = run("model standardSPH;", 0.05, 0.25);
    CHECK(coarse.explicitQN == Approx(coarse.wall).epsilon(1e-12));
    CHECK(fine.mismatch() < 0.25 * coarse.mismatch());
}

TEST_CASE("energy closure: the wall guard's corrections are booked in full (kinetic and potential energy)",
          "[energy][closure][walls]")
{
    // Three fluid particles far apart (no neighbour within 2h: each flies under g - a_tank alone,
    // which RK4 integrates to O(dt^5)), thrown at the floor, the ceiling and a side of a heaving
    // tank without wall particles, the guard planes dx/2 beyond the faces. Every guard correction
    // mirrors a particle back (EP = -sum m g.r changes with the height) and removes its velocity
    // into the wall (EK changes); Q_N explicit (= Q_N_guard here: no numerical term acts) must
    // equal the residual Etotal - Etotal(0) - W_NF - Q_V. W_NF = int -sum m a_tank.u dt sees the
    // velocities only, so the jump's work against -a_tank is in neither side.
    const auto fluid = sph::readFluidProperties<2>(sph::parseDictionary(physicalText, "constant/physicalProperties"));
    const double dx = 0.005, rho = fluid.rho0, m = rho * dx * dx;
    sph::ParticleSet<2> particles;
    particles.add(Vec<2>(0.03, 0.01), Vec<2>(0.5, -4.0), rho, 0.0, m, sph::Kind::fluid);    // to the floor
    particles.add(Vec<2>(0.07, 0.09), Vec<2>(-0.3, 4.0), rho, 0.0, m, sph::Kind::fluid);    // to the ceiling
    particles.add(Vec<2>(0.01, 0.05), Vec<2>(-4.0, 0.2), rho, 0.0, m, sph::Kind::fluid);    // to the left side
    sph::SolverSetup<2> s;
    s.fluid = fluid;
    s.dx = dx;
    s.h = 2.0 * dx;
    s.cfl = 1.0;
    s.boxLo = Vec<2>(-0.05, -0.05);
    s.boxHi = Vec<2>(0.15, 0.15);
    s.wallGuard = true;
    s.guardLo = Vec<2>(-0.5 * dx, -0.5 * dx);
    s.guardHi = Vec<2>(0.1 + 0.5 * dx, 0.1 + 0.5 * dx);
    const sph::HeaveMotion heave = sph::heaveMotion(
        sph::readMotionSettings(sph::parseDictionary("type heave; heave { amplitude 0.057; frequency 6.51; decay 0.78; }",
                                                     "constant/motionProperties")));
    s.tank = std::make_shared<sph::PrescribedMotion<sph::HeaveMotion>>(heave);
    s.up = Vec<2>(0.0, 1.0);
    auto model = sph::makeModel<2>(sph::parseDictionary("model standardSPH;", "system/sphSchemes"), fluid,
                                   sph::ModelContext{s.h, s.dx});
    sph::FluidSolver<2> solver(std::move(particles), s, std::move(model), 0.0, 0);

    std::random_device rd;
    const fs::path root = fs::temp_directory_path() / ("sphFoam-guard-closure-" + std::to_string(rd()));
    sph::Energy<2> energy("energy", sph::parseDictionary("type energy;", "system/controlDict"), sph::CaseDirectory(root),
                          0.0);
    solver.addStageObserver(&energy);
    energy.execute(solver.view());
    const sph::EnergyTerms e0 = sph::energyTerms(solver.view());
    // The largest change of EP one correction can make: 2 x (one step's travel) x m |g|.
    double jumpScale = 0.0;
    while (solver.time() < 0.03) {
        const double dt = solver.advance(1.0);
        jumpScale = std::max(jumpScale, 2.0 * 10.0 * dt * m * fluid.g.norm());
        solver.refreshDerivedFields();
        energy.execute(solver.view());
    }
    const sph::EnergyTerms e1 = sph::energyTerms(solver.view());
    const sph::EnergyIntegrals& q = energy.integrals();
    const double residual =
        (e1.kinetic + e1.potential + e1.elastic) - (e0.kinetic + e0.potential + e0.elastic) - q.nonInertial - q.viscous;
    const double explicitQN = q.wall + q.shift - solver.guardEnergy();
    fs::remove_all(root);
    std::printf("guard closure: %lld corrections, guard energy %.6g J (potential added %.6g J), WNF %.6g J, QN %.9g QNresidual %.9g J\n",
                static_cast<long long>(solver.guardCorrections()), solver.guardEnergy(), solver.guardPotentialEnergy(), q.nonInertial, explicitQN,
                residual);
    REQUIRE(solver.guardCorrections() >= 3);
    CHECK(q.wall == 0.0);   // no neighbours: no pressure work
    // Without the potential energy of the mirror (booking the kinetic part alone, as before) the
    // two differ by P = sum -m g.dr of the corrections: the scene makes P far larger than the
    // tolerance (1.5e-4 J against 7e-7 J, measured).
    const double tolerance = 1e-6 * (std::abs(q.nonInertial) + std::abs(solver.guardEnergy()));
    CHECK(std::abs(solver.guardPotentialEnergy()) > 100.0 * tolerance);
    CHECK(std::abs(explicitQN - residual) < tolerance);
    CHECK(std::abs(explicitQN - residual) < 1e-3 * jumpScale);
}
