// FluidSolver<D>: the weakly-compressible SPH state and its RK4 time stepping in the tank
// frame: neighbour structure (rebuilt every step), wall filling,
// the model's pre-passes and right-hand side, body force g - a_tank(t), failure checks.
#pragma once
#include "boundary/wallVelocity.hpp"
#include "core/error.hpp"
#include "models/model.hpp"
#include "physics/tankMotion.hpp"
#include "solver/rankDistribution.hpp"
#include "solver/solverView.hpp"
#include "solver/stageObserver.hpp"
#include "solver/stagePreparation.hpp"
#include "time/timeStep.hpp"

#include <array>
#include <functional>
#include <memory>
#include <optional>

namespace sph {

template <int D> struct SolverSetup {
    FluidProperties<D> fluid;
    double h = 0.0;
    double dx = 0.0;
    double cfl = 1.0;
    Vec<D> boxLo = Vec<D>::Zero(), boxHi = Vec<D>::Zero();   // fluid leaving it stops the run
    std::array<bool, D> periodic{};
    // Wall guard (docs/theory.md): fluid beyond the box [guardLo, guardHi] (sphFoam: the centres of
    // the first wall layer, dx/2 beyond the tank's faces) at the end of a step is mirrored back and
    // its velocity into the wall removed. Off on periodic axes and without walls.
    bool wallGuard = false;
    Vec<D> guardLo = Vec<D>::Zero(), guardHi = Vec<D>::Zero();
    // The ghost velocity the walls show the viscous term and the velocity gradient (sphSchemes
    // wallVelocity; faces: the tank's interior).
    WallVelocityRule<D> wallVelocity;
    // The free-surface detection at every RK stage instead of once per step (sphSchemes
    // freeSurfaceUpdate stage).
    bool freeSurfaceEveryStage = false;
    // The tank's motion along `up` (nullptr: at rest); a_tank = acceleration * up.
    std::shared_ptr<TankMotion> tank;
    Vec<D> up = Vec<D>::Unit(D - 1);
};

// A step that produced a non-finite value or lost a particle; the solver state has been
// restored to the last good state (the start of the failed step).
class SolverFailure : public Error {
public:
    using Error::Error;
};

template <int D> class FluidSolver {
public:
    FluidSolver(ParticleSet<D> particles, SolverSetup<D> setup, std::unique_ptr<ModelBase<D>> model, double time,
                std::int64_t step);
    // A parallel run (comm.size() > 1; docs/parallel.md): every rank gives its share of the state
    // (each particle on one rank, any split), keeps its own particles and halo copies; every public
    // call is then collective.
    FluidSolver(ParticleSet<D> particles, SolverSetup<D> setup, std::unique_ptr<ModelBase<D>> model, double time,
                std::int64_t step, const Communicator& comm);

    // One RK4 step towards targetTime: the stable step, or exactly the rest when it is shorter
    // (so that write times are hit exactly). Returns the step taken.
    // Throws SolverFailure (state restored) naming particle id, field, position and time.
    double advance(double targetTime);
    // The stable step of the latest advance() and the limit that set it (before landing on the
    // target time).
    [[nodiscard]] const LimitedTimeStep& stableStep() const { return stableStep_; }


    [[nodiscard]] double time() const { return time_; }
    [[nodiscard]] std::int64_t step() const { return step_; }
    // This rank's particles: in a parallel run its own and the halo copies (ranks()->owns(i)).
    [[nodiscard]] const ParticleSet<D>& particles() const { return set_; }
    // The particles of every rank (fluid and wall), and the largest fluid speed of the run.
    [[nodiscard]] std::size_t particleCount() const { return particleCount_; }
    [[nodiscard]] double largestFluidSpeed() const;   // kept until the next step (one reduction a step)
    // The parallel run's ranks (null in a serial run).
    [[nodiscard]] const RankDistribution<D>* ranks() const { return ranks_.get(); }
    // Every rank's own particles on rank `root` in id order (empty elsewhere); in a serial run a
    // copy of the particles in id order. Collective.
    [[nodiscard]] ParticleSet<D> gatherParticles(int root);
    // This rank's block of the global id order (the rows it writes of a particles.h5; in a serial
    // run every particle). Collective.
    [[nodiscard]] ParticleSet<D> idOrderBlock(IdBlock& rows);
    // Lines for the log since the last call (rebalancing of the ranks).
    [[nodiscard]] std::vector<std::string> takeNotices() { return std::move(notices_); }
    // Puts the particles in id order, for output (the cell reordering stays invisible, and no
    // copy of the state is made). The neighbour structure is stale until the next advance(),
    // which rebuilds it first.
    void sortById();
    [[nodiscard]] const ModelBase<D>& model() const { return *model_; }
    [[nodiscard]] std::size_t fluidCount() const { return fluidCount_; }
    [[nodiscard]] SolverView<D> view() const;
    // The tank's kinematics now (all zero for a tank at rest).
    [[nodiscard]] TankKinematics tank() const;
    // The force along up on the fluid from the walls and gravity at the latest RK stage of a coupled
    // tank motion (what it reacts to; 0 for a prescribed motion); stored with an sdof state for restarts.
    [[nodiscard]] double fluidForce() const { return fluidForce_; }
    // Wall-guard corrections so far in this run; the kinetic energy their removed wall-normal
    // velocities took out and the potential energy EP = -sum m g.r their mirrored positions put in
    // [J]. guardEnergy() = kinetic - potential: the decrease of EK + EP (+ EC, unchanged: the
    // density is kept) across the corrections, all the energy the guard takes out of the balance.
    // (Summed over the ranks in a parallel run: collective.)
    [[nodiscard]] std::int64_t guardCorrections() const
    {
        return ranks_ ? ranks_->comm().sum(guardCorrections_) : guardCorrections_;
    }
    [[nodiscard]] double guardKineticEnergy() const { return ranks_ ? ranks_->comm().sum(guardKinetic_) : guardKinetic_; }
    [[nodiscard]] double guardPotentialEnergy() const
    {
        return ranks_ ? ranks_->comm().sum(guardPotential_) : guardPotential_;
    }
    [[nodiscard]] double guardEnergy() const
    {
        if (!ranks_) return guardKinetic_ - guardPotential_;
        const std::vector<double> both = ranks_->comm().sum(std::vector<double>{guardKinetic_, guardPotential_});
        return both[0] - both[1];
    }
    // Refreshes wall values and pressure for the current state (for output and analysis).
    void refreshDerivedFields();
    // Registers an observer of every RK stage (not owned; must outlive the solver's steps).
    void addStageObserver(StageObserver<D>* observer)
    {
        observers_.push_back(observer);
        wantPartRates_ = wantPartRates_ || observer->wantsPartRates();
    }

private:
    void rebuildNeighbours();
    void resizeStageStorage();
    void refreshWallCopies();
    [[nodiscard]] bool owns(std::size_t i) const { return !ranks_ || ranks_->owns(i); }
    [[nodiscard]] double largestOwn(double local) const { return ranks_ ? ranks_->comm().max(local) : local; }
    void evaluate(double t, int stage, double dt);   // rates_ at the current state (RK stage, step)
    void checkState(double t) const;  // throws on NaN/Inf or a lost particle (every rank alike)
    void checkOwnParticles(double t) const;
    void guardWalls();                // the wall guard of SolverSetup
    void notifyObservers(int stage, double t, double weight) const;
    Vec<D> frameAcceleration(double t) const;   // of the accepted state
    std::int64_t guardCorrections_ = 0;
    double guardKinetic_ = 0.0, guardPotential_ = 0.0;
    double fluidForce_ = 0.0;   // sum m (du/dt + a_tank) . up of the latest stage (TankMotion::stage)
    Vec<D> stageTankAcceleration_ = Vec<D>::Zero();   // a_tank of the latest evaluated stage

    ParticleSet<D> set_;
    SolverSetup<D> setup_;
    std::unique_ptr<ModelBase<D>> model_;
    WendlandC2<D> kernel_;
    CellList<D> cells_;
    double time_;
    std::int64_t step_;
    double lastDt_ = 0.0;
    LimitedTimeStep stableStep_;
    mutable double largestSpeed_ = -1.0;   // largestFluidSpeed() of the current state; < 0: not known
    std::size_t fluidCount_ = 0;
    std::size_t particleCount_ = 0;
    std::unique_ptr<RankDistribution<D>> ranks_;
    std::vector<std::string> notices_;

    // Stage storage (index = local particle index).
    std::vector<std::size_t> activeWalls_;   // walls that may see fluid before the next rebuild
    std::vector<Vec<D>> viscousVelocity_;
    std::vector<double> volume_, fluidMask_;
    StagePreparation<D> preparation_;
    Rates<D> rates_;
    std::vector<Vec<D>> r0_, u0_, rAcc_, uAcc_;
    std::vector<double> rho0_, rhoAcc_;
    StageFields<D> stageFields_;                 // of the last evaluate(), for the observers
    std::vector<StageObserver<D>*> observers_;
    bool wantPartRates_ = false;                 // an observer wants partRates_
    std::vector<Rates<D>> partRates_;            // each energy part's rates of the last evaluate()
};

} // namespace sph
