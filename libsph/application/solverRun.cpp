// sphFoam's run control (case-format.md; issue "sphFoam": run control, failure handling).
#include "application/solverRun.hpp"

#include "application/stopSignals.hpp"
#include "case/caseDirectory.hpp"
#include "case/caseLock.hpp"
#include "case/overrides.hpp"
#include "case/timeFolders.hpp"
#include "case/timeName.hpp"
#include "core/error.hpp"
#include "functionObjects/datFile.hpp"
#include "functionObjects/functionObject.hpp"
#include "io/particleFile.hpp"
#include "io/stagedFolder.hpp"
#include "io/timeFolderWriter.hpp"
#include "models/modelRegistry.hpp"
#include "models/schemeSettings.hpp"
#include "physics/motionSettings.hpp"
#include "physics/tankMotion.hpp"
#include "setup/initialState.hpp"
#include "setup/setupSettings.hpp"
#include "solver/controlSettings.hpp"
#include "solver/fluidSolver.hpp"
#include "time/timeStep.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

namespace sph {

namespace fs = std::filesystem;

namespace {

struct Dictionaries {
    Dictionary control, schemes, physical, setup, motion;
};

using Clock = std::chrono::steady_clock;

std::string duration(double seconds)
{
    const auto s = static_cast<long>(std::max(0.0, seconds));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    return buf;
}

// The folder to start from: the latest one, or the one at startTime. A time folder is complete
// or absent when sphFoam writes it (io/stagedFolder.hpp), so one without particles.h5 was made
// or damaged by hand: it stops the run rather than being passed over.
TimeFolder startFolder(const CaseDirectory& caseDir, const ControlSettings& control)
{
    const std::vector<TimeFolder> folders = listTimeFolders(caseDir.root());
    if (folders.empty())
        throw Error("no time folder with particles.h5 in case '" + caseDir.root().string() + "'; run caseSetup first");
    const TimeFolder* start = control.startFrom == "latestTime" ? &folders.back() : nullptr;
    for (const TimeFolder& f : folders)
        if (!start && std::abs(f.time - control.startTime) <= 1e-9 * std::max(1.0, std::abs(f.time))) start = &f;
    if (!start)
        throw Error("system/controlDict: startTime " + timeName(control.startTime) + " has no time folder with particles.h5");
    const fs::path file = start->path / "particles.h5";
    if (!fs::exists(file))
        throw Error(file.string() + ": no such file: time folder " + start->name +
                    " is incomplete (sphFoam does not write such folders); remove it, or run caseSetup if it is 0");
    return *start;
}

// The box fluid particles must stay in: the tank interior plus its wall layers (one spacing
// of margin), exactly the domain on periodic axes.
template <int D> void domainBox(const SetupSettings<D>& s, double hdx, SolverSetup<D>& setup)
{
    const int layers = wallLayers<D>(s, hdx);
    for (int a = 0; a < D; ++a) {
        const double margin = s.periodic[a] ? 0.0 : (layers + 1) * s.dx;
        setup.boxLo[a] = s.domainMin[a] - margin;
        setup.boxHi[a] = s.domainMax[a] + margin;
    }
    setup.periodic = s.periodic;
}

// The wall guard's line of the log (nothing if it never acted): the corrections of this run and
// the energy they removed.
template <class Solver> void reportWallGuard(const Solver& solver)
{
    if (solver.guardCorrections() > 0)
        std::printf("Wall guard: %lld corrections (fluid particles put back from beyond the first wall layer), kinetic "
                    "energy removed %.4g J, potential energy added %.4g J (energy removed %.4g J = -QN_guard)\n",
                    static_cast<long long>(solver.guardCorrections()), solver.guardKineticEnergy(),
                    solver.guardPotentialEnergy(), solver.guardEnergy());
    std::fflush(stdout);
}

template <int D>
int run(const CommandLine& cl, const CaseDirectory& caseDir, const Dictionaries& dicts, const TimeFolder& start)
{
    const ControlSettings control = readControlSettings(dicts.control);
    const SchemeSettings schemes = readSchemeSettings(dicts.schemes);
    const FluidProperties<D> fluid = readFluidProperties<D>(dicts.physical);
    const SetupSettings<D> setupSettings = readSetupSettings<D>(dicts.setup);
    const MotionSettings motion = readMotionSettings(dicts.motion);

    StateInfo info;
    ParticleSet<D> particles = io::readParticleFile<D>(start.path / "particles.h5", info);

    SolverSetup<D> setup;
    setup.fluid = fluid;
    setup.dx = info.dx > 0.0 ? info.dx : setupSettings.dx;
    setup.h = schemes.hdx * setup.dx;
    setup.cfl = control.cfl;
    domainBox<D>(setupSettings, schemes.hdx, setup);
    setup.wallGuard = schemes.wallGuard && setupSettings.walls;
    // The guard planes: the centres of the first wall-particle layer, dx/2 beyond each face. Fluid
    // packed against a wall under a large load crosses the face itself by a fraction of dx
    // without harm; beyond the first layer it is inside the wall.
    const Vec<D> halfSpacing = Vec<D>::Constant(0.5 * setup.dx);
    setup.guardLo = setupSettings.domainMin - halfSpacing;
    setup.guardHi = setupSettings.domainMax + halfSpacing;
    setup.wallVelocity = WallVelocityRule<D>{schemes.wallVelocity, setupSettings.domainMin, setupSettings.domainMax};
    setup.freeSurfaceEveryStage = schemes.freeSurfaceEveryStage;
    setup.up = fluid.g.norm() > 0.0 ? Vec<D>(-fluid.g.normalized()) : Vec<D>::Unit(D - 1);
    {
        const TankKinematics restart{info.tankDisplacement, info.tankVelocity, 0.0};
        setup.tank = makeTankMotion(motion, caseDir.root(), info.hasTankState ? &restart : nullptr,
                                    info.tankFluidForce);
    }

    const std::shared_ptr<TankMotion> tank = setup.tank;
    auto model = makeModel<D>(dicts.schemes, fluid, ModelContext{setup.h, setup.dx});
    const std::string modelName = model->name();
    FluidSolver<D> solver(std::move(particles), setup, std::move(model), info.time, info.step);
    auto functions = makeFunctionObjects<D>(dicts.control, caseDir, info.time);
    for (auto& fo : functions)
        if (StageObserver<D>* o = fo->stageObserver()) solver.addStageObserver(o);

    std::cout << "sphFoam: " << D << "D, model " << modelName << ", " << solver.fluidCount() << " fluid + "
              << solver.particles().size() - solver.fluidCount() << " wall particles, h = " << setup.h
              << " m, c0 = " << fluid.c0 << " m/s"
              << (setupSettings.walls ? ", " + schemes.wallVelocity.describe(D) : "")
              << "\n"
              << "Starting from time " << start.name << " (step " << info.step << "), endTime " << control.endTime
              << " s, writeInterval " << control.writeInterval << " s, CFL " << control.cfl << "\n";
    if (const double rate = solver.model().constants().diffusionRate; rate > 0.0) {
        const double longest = diffusionTimeStep(rate);
        std::cout << "The model's numerical diffusion limits the step to " << longest << " s ("
                  << longest * fluid.c0 / setup.h << " h/c0)\n";
    }
    std::cout << std::flush;

    // The tank's motion, logged every step (postProcessing/tankMotion/<startTime>/tankMotion.dat).
    std::optional<DatFile> tankLog;
    auto logTank = [&] {
        if (!tankLog) return;
        const TankKinematics k = solver.tank();
        tankLog->write(solver.time(), {k.displacement, k.velocity, k.acceleration});
    };
    if (tank) {
        tankLog.emplace(caseDir.root(), "tankMotion", info.time, std::vector<std::string>{"z", "dzdt", "d2zdt2"},
                        std::vector<std::string>{"Tank motion (" + motion.type + ") along the vertical, tank frame of the solver [m, m/s, m/s^2]"});
        logTank();
    }
    for (auto& fo : functions) fo->execute(solver.view());

    double lastWritten = info.time;   // the start folder holds the start state
    auto write = [&](const char* why) {
        StateInfo out;
        out.time = solver.time();
        out.step = solver.step();
        out.dimension = D;
        out.dx = setup.dx;
        out.model = modelName;
        if (tank && tank->hasState()) {
            const TankKinematics k = solver.tank();
            out.hasTankState = true;
            out.tankDisplacement = k.displacement;
            out.tankVelocity = k.velocity;
            out.tankFluidForce = solver.fluidForce();
        }
        solver.sortById();
        io::writeTimeFolder<D>(caseDir, solver.particles(), out, !cl.noVTK());
        lastWritten = solver.time();
        std::cout << why << " time " << timeName(solver.time()) << " (step " << solver.step() << ")\n" << std::flush;
    };

    const auto wallStart = Clock::now();
    auto lastReport = wallStart;
    const std::int64_t firstStep = solver.step();
    const double startTime = solver.time();
    auto nextWrite = [&](double t) {
        const double k = std::floor(t / control.writeInterval * (1.0 + 1e-12) + 1e-9) + 1.0;
        return std::min(control.endTime, k * control.writeInterval);
    };
    double target = nextWrite(solver.time());
    const StopSignals stopSignals("sphFoam");
    try {
        while (solver.time() < control.endTime * (1.0 - 1e-12) && StopSignals::caught() == 0) {
            const double dt = solver.advance(target);
            solver.refreshDerivedFields();
            logTank();
            for (auto& fo : functions) fo->execute(solver.view());
            if (solver.time() >= target) {
                write("Wrote");
                target = nextWrite(solver.time());
            }
            const auto now = Clock::now();
            if (std::chrono::duration<double>(now - lastReport).count() >= control.progressInterval) {
                lastReport = now;
                const double wall = std::chrono::duration<double>(now - wallStart).count();
                const double steps = static_cast<double>(solver.step() - firstStep);
                const double rate = steps / wall;
                const double simRate = (solver.time() - startTime) / wall;
                std::printf("t = %-10.6g dt = %-10.4g step %-8lld %8.1f steps/s %10.4g particle-steps/s  ETA %s\n",
                            solver.time(), dt, static_cast<long long>(solver.step()), rate,
                            rate * static_cast<double>(solver.fluidCount()),
                            duration((control.endTime - solver.time()) / std::max(simRate, 1e-300)).c_str());
                std::fflush(stdout);
            }
        }
    } catch (const SolverFailure& e) {
        write("Wrote the last good state at");
        throw Error(std::string(e.what()) + "; the last good state is in time folder " + timeName(solver.time()));
    }
    if (const int signal = StopSignals::caught()) {
        if (solver.time() != lastWritten) write("Wrote");
        reportWallGuard(solver);   // this run's share, as for a finished run
        // the steps and wall time of this run let a script add up a run continued in segments
        char spent[96];
        std::snprintf(spent, sizeof spent, "%lld steps in %.2f s wall time",
                      static_cast<long long>(solver.step() - firstStep),
                      std::chrono::duration<double>(Clock::now() - wallStart).count());
        std::cerr << "sphFoam: stopped by " << signalName(signal) << " at time " << timeName(solver.time()) << " (step "
                  << solver.step() << ", " << spent << "); the state is in time folder " << timeName(solver.time())
                  << ", startFrom latestTime continues from it" << std::endl;
        return 128 + signal;
    }
    const double wall = std::chrono::duration<double>(Clock::now() - wallStart).count();
    const double steps = static_cast<double>(solver.step() - firstStep);
    // the summary lines come before "End:", the last line of the log (scripts look for it there)
    reportWallGuard(solver);
    if (steps > 0) {
        std::printf("End: %lld steps in %.2f s wall time (%.1f steps/s, %.4g particle-steps/s, %.3g us per particle per RK stage)\n",
                    static_cast<long long>(steps), wall, steps / wall, steps * static_cast<double>(solver.fluidCount()) / wall,
                    wall * 1e6 / (4.0 * steps * static_cast<double>(solver.fluidCount())));
    } else {
        std::printf("End: 0 steps: the case is already at endTime %g s\n", control.endTime);
    }
    return 0;
}

} // namespace

int runSolver(const CommandLine& cl)
{
    const CaseDirectory caseDir(cl.caseDir());
    Dictionaries dicts{caseDir.read("system/controlDict"), caseDir.read("system/sphSchemes"),
                       caseDir.read("constant/physicalProperties"), caseDir.read("system/caseSetupDict"),
                       caseDir.readOptional("constant/motionProperties")};
    applyOverrides(cl.overrides(), {{"controlDict", &dicts.control, controlSettingsKeys()},
                                    {"sphSchemes", &dicts.schemes, schemeSettingsKeys()},
                                    {"physicalProperties", &dicts.physical, fluidPropertiesKeys()},
                                    {"caseSetupDict", &dicts.setup, setupSettingsKeys()},
                                    {"motionProperties", &dicts.motion, motionSettingsKeys()}});
    const ControlSettings control = readControlSettings(dicts.control);
    // One solver per case, from the first change to the case on (a second one would remove the
    // first's staging folders; docs/robustness.md).
    const CaseLock lock(caseDir.root(), "sphFoam");
    for (const std::string& line : io::recoverStagedFolders(caseDir.root())) std::cout << "sphFoam: " << line << '\n';
    // A run killed between publishing a folder and rewriting the .pvd left it one time short.
    if (!cl.noVTK() && fs::exists(caseDir.pvdFile())) io::refreshPvd(caseDir);
    const TimeFolder start = startFolder(caseDir, control);
    const int dimension = io::readParticleFileDimension(start.path / "particles.h5");
    if (dimension != readSetupDimension(dicts.setup))
        throw Error(start.name + "/particles.h5 is " + std::to_string(dimension) +
                    "D but system/caseSetupDict says dimension " + std::to_string(readSetupDimension(dicts.setup)));
    return dimension == 2 ? run<2>(cl, caseDir, dicts, start) : run<3>(cl, caseDir, dicts, start);
}

} // namespace sph
