// RK4 time stepping of the weakly-compressible SPH equations in the tank frame
// (docs/theory.md "Walls", "Time stepping"; architecture.md "The way data flows").
#include "solver/fluidSolver.hpp"

#include "boundary/wallFill.hpp"
#include "neighbour/caseCells.hpp"
#include "neighbour/reorder.hpp"
#include "time/rungeKutta4.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sph {

namespace {

// The cell list (cells of the support 2h, no skin) is rebuilt and the particles re-sorted at
// the start of every step: on the dam-break anchor that costs 9 % fewer instructions than a
// list with a 10 % skin rebuilt when needed (fewer candidates per pass outweigh the rebuilds),
// and it needs no reference positions. Pairs that come within 2h during one step from cells
// further apart are missed by both partners alike (no loss of conservation) and carry a kernel
// weight of order (distance moved / h)^3.
// The candidate list over those cells (CellList::recordCandidates), recorded once per step and
// walked by every pass of the four stages: the cell scan's candidates within (1 + skin) of the
// support, so each pass visits the pairs of the cell scan in the same order (bit-identical
// sums). It is recorded again within a step only if a particle moves skin * support / 2, which
// the time-step limit keeps far off (a step moves a particle a few % of h).
constexpr double candidateSkin = 0.1;

template <int D> CellList<D> makeCells(const SolverSetup<D>& s, double support)
{
    return caseCellList<D>(CaseBox<D>{s.boxLo, s.boxHi, s.periodic}, support);
}

template <int D> std::string positionText(const Vec<D>& r)
{
    std::ostringstream os;
    os << '(' << r[0];
    for (int a = 1; a < D; ++a) os << ' ' << r[a];
    os << ')';
    return os.str();
}

} // namespace

template <int D>
FluidSolver<D>::FluidSolver(ParticleSet<D> particles, SolverSetup<D> setup, std::unique_ptr<ModelBase<D>> model,
                            double time, std::int64_t step)
    : FluidSolver(std::move(particles), std::move(setup), std::move(model), time, step, Communicator::serial())
{
}

template <int D>
FluidSolver<D>::FluidSolver(ParticleSet<D> particles, SolverSetup<D> setup, std::unique_ptr<ModelBase<D>> model,
                            double time, std::int64_t step, const Communicator& comm)
    : set_(std::move(particles)), setup_(std::move(setup)), model_(std::move(model)), kernel_(setup_.h),
      cells_(makeCells(setup_, kernel_.support())), time_(time), step_(step)
{
    fluidCount_ = std::size_t(comm.sum(std::int64_t(set_.count(Kind::fluid))));
    particleCount_ = std::size_t(comm.sum(std::int64_t(set_.size())));
    for (std::size_t i = 0; i < set_.size(); ++i)
        if (set_.kind[i] == Kind::wall) set_.velocity[i].setZero();   // walls rest in the tank frame
    if (comm.parallel()) {
        // The copies within the support, with the candidate list's skin for the step's motion.
        const double width = kernel_.support() * (1.0 + candidateSkin);
        ranks_ = std::make_unique<RankDistribution<D>>(comm, Box<D>{setup_.boxLo, setup_.boxHi}, setup_.periodic, width);
        ranks_->distribute(set_);
    }
    rebuildNeighbours();
    refreshDerivedFields();
}

template <int D> void FluidSolver<D>::resizeStageStorage()
{
    // Every array is written before it is read in a step (the fluid mask at the rebuild, the rest
    // in each stage), so a parallel run's changing size keeps the allocations.
    const std::size_t n = set_.size();
    if (rates_.drhodt.size() == n) return;
    viscousVelocity_.resize(n, Vec<D>::Zero());
    volume_.resize(n, 0.0);
    fluidMask_.resize(n, 0.0);
    rates_.dudt.resize(n, Vec<D>::Zero());
    rates_.drhodt.resize(n, 0.0);
    r0_.resize(n);
    u0_.resize(n);
    rho0_.resize(n);
    rAcc_.resize(n);
    uAcc_.resize(n);
    rhoAcc_.resize(n);
}

template <int D> double FluidSolver<D>::largestFluidSpeed() const
{
    if (largestSpeed_ >= 0.0) return largestSpeed_;
    double uMax = 0.0;
    for (std::size_t i = 0; i < set_.size(); ++i)
        if (set_.kind[i] == Kind::fluid && owns(i)) uMax = std::max(uMax, set_.velocity[i].norm());
    largestSpeed_ = largestOwn(uMax);
    return largestSpeed_;
}

template <int D> ParticleSet<D> FluidSolver<D>::gatherParticles(int root)
{
    if (ranks_) return ranks_->gather(set_, root);
    sortById();
    return set_;
}

template <int D> ParticleSet<D> FluidSolver<D>::idOrderBlock(IdBlock& rows)
{
    if (ranks_) return ranks_->idOrderBlock(set_, rows);
    sortById();
    rows = IdBlock{0, set_.size(), set_.size()};
    return set_;
}

template <int D> Vec<D> FluidSolver<D>::frameAcceleration(double t) const
{
    return setup_.tank ? Vec<D>(setup_.tank->current(t).acceleration * setup_.up) : Vec<D>::Zero();
}

template <int D> TankKinematics FluidSolver<D>::tank() const
{
    return setup_.tank ? setup_.tank->current(time_) : TankKinematics{};
}

template <int D> void FluidSolver<D>::rebuildNeighbours()
{
    if (ranks_) {
        std::string line = ranks_->redistribute(set_, time_);
        if (!line.empty()) notices_.push_back(std::move(line));
    }
    resizeStageStorage();
    const std::vector<std::size_t> order = sortByCellAndId<D>(set_, cells_);
    if (ranks_) ranks_->reordered(order);
    cells_.recordCandidates(set_.position, candidateSkin);
    for (std::size_t i = 0; i < set_.size(); ++i) fluidMask_[i] = set_.kind[i] == Kind::fluid ? 1.0 : 0.0;
    activeWalls_ = wallsNearFluid<D>(set_, viscousVelocity_, cells_, setup_.fluid);
}

template <int D> void FluidSolver<D>::evaluate(double t, int stage, double dt)
{
    const std::size_t n = set_.size();
    const FluidProperties<D>& fluid = setup_.fluid;
    cells_.keepCandidates(set_.position);
    // Wall filling with the frame acceleration known before this stage's fluid force.
    const Vec<D> gWall =
        fluid.g - (setup_.tank ? Vec<D>(setup_.tank->wallFillAcceleration(t) * setup_.up) : Vec<D>::Zero());
    for (std::size_t i = 0; i < n; ++i) {
        if (set_.kind[i] != Kind::fluid) continue;
        set_.pressure[i] = fluid.pressure(set_.density[i]);
        viscousVelocity_[i] = set_.velocity[i];
    }
    fillWalls<D>(set_, viscousVelocity_, activeWalls_, cells_, kernel_, fluid, gWall, setup_.wallVelocity);
    refreshWallCopies();
    for (std::size_t i = 0; i < n; ++i) volume_[i] = set_.mass[i] / set_.density[i];

    StageFields<D>& f = stageFields_;
    f = particleStageFields<D>(set_, volume_, fluidMask_, viscousVelocity_.data());
    // The free surface is detected at the step's first stage and kept for the others (unless asked
    // for at every stage): its flags are discrete, and a switch between the stages of one step
    // costs RK4 its order (docs/theory.md, "Free-surface flags and the order in time").
    preparation_.prepare(*model_, set_, cells_, kernel_, setup_.dx, f, stage == 0 || setup_.freeSurfaceEveryStage,
                         ranks_.get());
    if (wantPartRates_) model_->ratesWithParts(f, set_.position, cells_, kernel_, rates_, partRates_);
    else model_->rates(f, set_.position, cells_, kernel_, rates_);
    // The force on the fluid from the walls and gravity (a coupled tank reacts to it), then the
    // body force g - a_tank of this stage.
    Vec<D> aTank = Vec<D>::Zero();
    if (setup_.tank) {
        // Only a coupled motion (one with a state) reacts to the force: a prescribed one is not given it.
        if (setup_.tank->hasState()) {
            double force = 0.0;
            for (std::size_t i = 0; i < n; ++i)
                if (set_.kind[i] == Kind::fluid && owns(i)) force += set_.mass[i] * (rates_.dudt[i] + fluid.g).dot(setup_.up);
            fluidForce_ = ranks_ ? ranks_->comm().sum(force) : force;
        }
        aTank = setup_.tank->stage(stage, t, dt, fluidForce_).acceleration * setup_.up;
    }
    stageTankAcceleration_ = aTank;
    const Vec<D> gEff = fluid.g - aTank;
    for (std::size_t i = 0; i < n; ++i)
        if (set_.kind[i] == Kind::fluid) rates_.dudt[i] += gEff;
}

template <int D> double FluidSolver<D>::advance(double targetTime)
{
    rebuildNeighbours();
    const std::size_t n = set_.size();
    const double uMax = largestFluidSpeed();
    largestSpeed_ = -1.0;   // the step changes the velocities (a failed one restores them: known again on demand)

    for (std::size_t i = 0; i < n; ++i) {
        r0_[i] = set_.position[i];
        u0_[i] = set_.velocity[i];
        rho0_[i] = set_.density[i];
    }
    const double t0 = time_;

    // The step length is not known before the first stage; stage 0 does not depend on it.
    evaluate(t0, 0, 0.0);
    double aMax = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        if (set_.kind[i] == Kind::fluid && owns(i)) aMax = std::max(aMax, rates_.dudt[i].norm());
    // The step's three maxima over the ranks in one reduction (stage 0's eddy viscosity and diffusivity).
    std::vector<double> largest{aMax, preparation_.maxEddyViscosity(), preparation_.maxDiffusivity()};
    if (ranks_) largest = ranks_->comm().max(largest);
    aMax = largest[0];
    const TimeStepLimits limits{setup_.cfl, setup_.h, setup_.fluid.c0,
                                std::max(setup_.fluid.nu + largest[1], largest[2]), model_->constants().diffusionRate};
    stableStep_ = limitedTimeStep(limits, uMax, aMax);
    const double stable = stableStep_.dt;
    const double rest = targetTime - t0;
    const bool lands = rest <= stable * (1.0 + 1e-12);
    const double dt = lands ? rest : stable;

    try {
        for (int s = 0; s < 4; ++s) {
            if (s > 0) evaluate(t0 + rk4::c[s] * dt, s, dt);
            if (!observers_.empty()) notifyObservers(s, t0 + rk4::c[s] * dt, rk4::b[s] * dt);
            const rk4::Stage stage = rk4::stage(s, dt);
            // Particles move with u + du in the quasi-Lagrangian models (seed Eq. 1).
            const std::vector<Vec<D>>* shift = preparation_.shiftingVelocity(set_);
            for (std::size_t i = 0; i < n; ++i) {
                if (set_.kind[i] != Kind::fluid || !owns(i)) continue;
                const Vec<D> drdt = shift ? Vec<D>(set_.velocity[i] + (*shift)[i]) : set_.velocity[i];
                rk4::update(stage, r0_[i], drdt, rAcc_[i], set_.position[i]);
                rk4::update(stage, u0_[i], rates_.dudt[i], uAcc_[i], set_.velocity[i]);
                rk4::update(stage, rho0_[i], rates_.drhodt[i], rhoAcc_[i], set_.density[i]);
            }
            if (ranks_) ranks_->refreshCopies(set_);
        }
        time_ = lands ? targetTime : t0 + dt;
        if (setup_.wallGuard) guardWalls();
        if (ranks_ && setup_.wallGuard) ranks_->refreshCopies(set_);
        checkState(time_);
        cells_.keepCandidates(set_.position);   // for the refresh and the function objects
        if (setup_.tank) setup_.tank->accept(dt);
    } catch (const Error& e) {
        for (std::size_t i = 0; i < n; ++i) {
            set_.position[i] = r0_[i];
            set_.velocity[i] = u0_[i];
            set_.density[i] = rho0_[i];
        }
        time_ = t0;
        refreshDerivedFields();
        throw SolverFailure(e.what());
    }
    ++step_;
    lastDt_ = dt;
    return dt;
}

template <int D> void FluidSolver<D>::notifyObservers(int stage, double t, double weight) const
{
    const StageState<D> state{stage, t, weight, &set_, &stageFields_, &cells_, &kernel_, model_.get(), &setup_.fluid,
                              stageTankAcceleration_, wantPartRates_ ? &partRates_ : nullptr, ranks_.get()};
    for (StageObserver<D>* o : observers_) o->stage(state);
}

template <int D> void FluidSolver<D>::guardWalls()
{
    for (std::size_t i = 0; i < set_.size(); ++i) {
        if (set_.kind[i] != Kind::fluid || !owns(i)) continue;
        Vec<D>& r = set_.position[i];
        Vec<D>& u = set_.velocity[i];
        for (int a = 0; a < D; ++a) {
            if (setup_.periodic[a]) continue;
            const double lo = setup_.guardLo[a], hi = setup_.guardHi[a];
            const double sign = r[a] < lo ? -1.0 : r[a] > hi ? 1.0 : 0.0;   // outward normal
            if (sign == 0.0 || !std::isfinite(r[a])) continue;
            const double before = r[a];
            r[a] = sign < 0.0 ? 2.0 * lo - r[a] : 2.0 * hi - r[a];
            // EP = -sum m g.r of the energy budget changes with the mirrored position (a jump
            // along g: the floor and the ceiling); the work of -a_tank along the jump is not
            // counted: W_NF integrates the velocities, which the jump does not have.
            guardPotential_ -= set_.mass[i] * setup_.fluid.g[a] * (r[a] - before);
            if (sign * u[a] > 0.0) {
                guardKinetic_ += 0.5 * set_.mass[i] * u[a] * u[a];
                u[a] = 0.0;
            }
            ++guardCorrections_;
        }
    }
}

template <int D> void FluidSolver<D>::checkState(double t) const
{
    std::string failure;
    try {
        checkOwnParticles(t);
    } catch (const Error& e) {
        failure = e.what();
    }
    if (ranks_) {
        // Every rank stops with the message of the lowest rank that found a failure.
        const Communicator& comm = ranks_->comm();
        const double first = comm.min(failure.empty() ? double(comm.size()) : double(comm.rank()));
        if (first < comm.size()) {
            const std::vector<char> text =
                comm.broadcast(std::vector<char>(failure.begin(), failure.end()), static_cast<int>(first));
            failure.assign(text.begin(), text.end());
            failure += " (rank " + std::to_string(static_cast<int>(first)) + ")";
        }
    }
    if (!failure.empty()) throw Error(failure);
}

template <int D> void FluidSolver<D>::checkOwnParticles(double t) const
{
    auto fail = [&](std::size_t i, const std::string& what) {
        std::ostringstream os;
        os << "particle id " << set_.id[i] << ' ' << what << " at position " << positionText<D>(set_.position[i])
           << " at time " << t << " s (step " << step_ + 1 << ")";
        throw Error(os.str());
    };
    for (std::size_t i = 0; i < set_.size(); ++i) {
        if (set_.kind[i] != Kind::fluid || !owns(i)) continue;
        if (!set_.position[i].allFinite()) fail(i, "has a non-finite position");
        if (!set_.velocity[i].allFinite()) fail(i, "has a non-finite velocity");
        if (!std::isfinite(set_.density[i])) fail(i, "has a non-finite density");
        if (!(set_.density[i] > 0.0)) fail(i, "has a non-positive density " + std::to_string(set_.density[i]));
        for (int a = 0; a < D; ++a) {
            if (setup_.periodic[a]) continue;
            if (set_.position[i][a] < setup_.boxLo[a] || set_.position[i][a] > setup_.boxHi[a])
                fail(i, "left the domain");
        }
    }
}

template <int D> void FluidSolver<D>::refreshDerivedFields()
{
    cells_.keepCandidates(set_.position);
    for (std::size_t i = 0; i < set_.size(); ++i) {
        if (set_.kind[i] != Kind::fluid) continue;
        set_.pressure[i] = setup_.fluid.pressure(set_.density[i]);
        viscousVelocity_[i] = set_.velocity[i];
    }
    fillWalls<D>(set_, viscousVelocity_, activeWalls_, cells_, kernel_, setup_.fluid, setup_.fluid.g - frameAcceleration(time_),
                 setup_.wallVelocity);
    refreshWallCopies();
}

template <int D> void FluidSolver<D>::refreshWallCopies()
{
    // The wall filling reads the fluid near each wall particle: a wall copy at the halo's edge
    // takes its owner's values.
    if (!ranks_) return;
    (*ranks_)(set_.pressure, set_.density, viscousVelocity_);
}

template <int D> void FluidSolver<D>::sortById()
{
    std::vector<std::size_t> order(set_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [this](std::size_t a, std::size_t b) { return set_.id[a] < set_.id[b]; });
    reorder(set_, order);
    cells_.dropCandidates();   // indices of the cell order
}

template <int D> SolverView<D> FluidSolver<D>::view() const
{
    SolverView<D> v;
    v.time = time_;
    v.step = step_;
    v.dt = lastDt_;
    v.particles = &set_;
    v.cells = &cells_;
    v.kernel = &kernel_;
    v.fluid = &setup_.fluid;
    v.frameAcceleration = frameAcceleration(time_);
    v.guardEnergy = guardEnergy();
    v.h = setup_.h;
    v.dx = setup_.dx;
    v.model = model_.get();
    v.ranks = ranks_.get();
    return v;
}

template class FluidSolver<2>;
template class FluidSolver<3>;

} // namespace sph
