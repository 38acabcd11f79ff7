// Energy<D>: energies, non-inertial and viscous powers, and their time integrals.
#include "functionObjects/energy.hpp"

#include "case/caseDirectory.hpp"
#include "solver/rankDistribution.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

namespace sph {

double elasticEnergyPerMass(double rho, double rho0, double c0)
{
    // With y = 1 - rho0/rho: e/c0^2 = -ln(1 - y) - y = sum_{k>=2} y^k / k.
    const double y = 1.0 - rho0 / rho;
    if (std::abs(y) >= 0.1) return c0 * c0 * (-std::log1p(-y) - y);
    double sum = 0.0;
    double power = y;
    for (int k = 2; k < 40; ++k) {
        power *= y;
        const double term = power / k;
        sum += term;
        if (std::abs(term) <= 1e-18 * std::abs(sum)) break;
    }
    return c0 * c0 * sum;
}

template <int D> EnergyTerms energyTerms(const SolverView<D>& view)
{
    const ParticleSet<D>& set = *view.particles;
    const FluidProperties<D>& fluid = *view.fluid;
    EnergyTerms e;
    for (std::size_t i = 0; i < set.size(); ++i) {
        if (set.kind[i] != Kind::fluid || (view.ranks && !view.ranks->owns(i))) continue;
        const double m = set.mass[i];
        e.kinetic += 0.5 * m * set.velocity[i].squaredNorm();
        e.potential -= m * fluid.g.dot(set.position[i]);
        e.elastic += m * elasticEnergyPerMass(set.density[i], fluid.rho0, fluid.c0);
        e.nonInertialPower -= m * view.frameAcceleration.dot(set.velocity[i]);
    }
    if (view.ranks) {
        const std::vector<double> v =
            view.ranks->comm().sum(std::vector<double>{e.kinetic, e.potential, e.elastic, e.nonInertialPower});
        e.kinetic = v[0];
        e.potential = v[1];
        e.elastic = v[2];
        e.nonInertialPower = v[3];
    }
    return e;
}

template <int D> double viscousPower(const SolverView<D>& view)
{
    const FluidProperties<D>& fluid = *view.fluid;
    if (!(fluid.nu > 0.0)) return 0.0;
    const ParticleSet<D>& set = *view.particles;
    const WendlandC2<D>& kernel = *view.kernel;
    const double K = 2.0 * (D + 2);
    const double mu = fluid.rho0 * fluid.nu;
    const double support2 = kernel.supportSquared();
    const auto n = static_cast<std::ptrdiff_t>(set.size());
    std::vector<double> perParticle(set.size(), 0.0);   // summed serially: reproducible
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        const auto i = static_cast<std::size_t>(k);
        if (set.kind[i] != Kind::fluid || (view.ranks && !view.ranks->owns(i))) continue;
        const double Vi = set.mass[i] / set.density[i];
        double sum = 0.0;
        view.cells->forEachNeighbour(i, set.position, [&](std::size_t j, const Vec<D>& rij, double r2) {
            if (r2 >= support2 || !(r2 > 0.0)) return;   // coincident pair: u_ij.r_ij = 0
            const bool fluidJ = set.kind[j] == Kind::fluid;
            const Vec<D> uij = fluidJ ? Vec<D>(set.velocity[i] - set.velocity[j]) : set.velocity[i];
            const double ur = uij.dot(rij);
            const double Vj = set.mass[j] / set.density[j];
            // W'(r)/r^3 = gradientFactor(r)/r^2
            sum += (fluidJ ? 0.5 : 1.0) * Vj * ur * ur * kernel.gradientFactor(std::sqrt(r2)) / r2;
        });
        perParticle[i] = K * mu * Vi * sum;
    }
    double total = 0.0;
    for (double p : perParticle) total += p;
    return view.ranks ? view.ranks->comm().sum(total) : total;
}

namespace {

// q += factor * p for the members StagePowers and EnergyIntegrals share.
template <class Source> void accumulate(EnergyIntegrals& q, const Source& p, double factor)
{
    q.nonInertial += factor * p.nonInertial;
    q.viscous += factor * p.viscous;
    q.enstrophy += factor * p.enstrophy;
    q.enstrophyWall += factor * p.enstrophyWall;
    q.enstrophyEddy += factor * p.enstrophyEddy;
    q.wall += factor * p.wall;
    q.shift += factor * p.shift;
    if (q.parts.size() < p.parts.size()) q.parts.resize(p.parts.size(), 0.0);
    for (std::size_t k = 0; k < p.parts.size(); ++k) q.parts[k] += factor * p.parts[k];
}

} // namespace

void EnergyIntegrals::add(const StagePowers& p, double weight) { accumulate(*this, p, weight); }

void EnergyIntegrals::add(const EnergyIntegrals& o, double factor) { accumulate(*this, o, factor); }

namespace {

double numericalSum(const EnergyIntegrals& q, const std::vector<EnergyPart>& parts)
{
    double sum = q.wall + q.shift;
    for (std::size_t k = 0; k < parts.size() && k < q.parts.size(); ++k)
        if (parts[k].role == EnergyRole::numerical) sum += q.parts[k];
    return sum;
}

double partValue(const EnergyIntegrals& q, std::size_t k) { return k < q.parts.size() ? q.parts[k] : 0.0; }

// Appends "<P>_<name> <Q>_<name>" for each part of the role (P, Q: "PN", "QN" or "PV", "QV");
// returns the names, each after a space.
std::string appendPartColumns(std::vector<std::string>& columns, const std::vector<EnergyPart>& parts, EnergyRole role,
                              const std::string& power, const std::string& integral)
{
    std::string names;
    for (const EnergyPart& p : parts) {
        if (p.role != role) continue;
        columns.push_back(power + "_" + p.name);
        columns.push_back(integral + "_" + p.name);
        names += " " + p.name;
    }
    return names;
}

// Appends the mean power and the integral of each part of the role (the columns above).
void appendPartValues(std::vector<double>& row, const std::vector<EnergyPart>& parts, EnergyRole role,
                      const EnergyIntegrals& mean, const EnergyIntegrals& total)
{
    for (std::size_t k = 0; k < parts.size(); ++k) {
        if (parts[k].role != role) continue;
        row.push_back(partValue(mean, k));
        row.push_back(partValue(total, k));
    }
}

} // namespace

template <int D>
Energy<D>::Energy(std::string name, const Dictionary& dict, const CaseDirectory& caseDir, double startTime)
    : name_(std::move(name)), root_(caseDir.root()), startTime_(startTime),
      schedule_(readWriteInterval(checkFunctionObjectKeys(dict, {})))
{
}

template <int D> void Energy<D>::open(const SolverView<D>& view)
{
    if (view.model) parts_ = view.model->energyParts();
    std::vector<std::string> columns{"EK", "EP", "EC", "Etotal", "PNF", "WNF", "PV", "QV",
                                     "Pomega", "Qomega", "PN", "QN", "QNresidual"};
    const std::string partNames = appendPartColumns(columns, parts_, EnergyRole::numerical, "PN", "QN");
    for (const char* extra : {"wall", "shift", "guard"}) {
        columns.push_back(std::string("PN_") + extra);
        columns.push_back(std::string("QN_") + extra);
    }
    columns.push_back("Pomega_wall");
    columns.push_back("Qomega_wall");
    const std::string viscousNames = appendPartColumns(columns, parts_, EnergyRole::viscous, "PV", "QV");
    columns.push_back("Pomega_eddy");
    columns.push_back("Qomega_eddy");
    file_.emplace(root_, name_, startTime_, columns,
                  std::vector<std::string>{
                      "energy '" + name_ + "': fluid particles, tank frame (docs/theory.md 'Discrete energy balance'): EK = 1/2 sum m |u|^2, "
                                           "EP = -sum m g.r, EC = sum m c0^2 [ln(rho/rho0) + rho0/rho - 1], Etotal = EK + EP + EC",
                      "powers P (W): RK4-weighted means over the step ending at the row (0 in the start row); W, Q (J): their "
                      "integrals from the start with the RK4 stage weights over every step; dissipations negative",
                      "PNF = -sum m a_tank.u; PV = sum u.F of the model's viscous term (laminar + eddy, walls with the ghost velocity of sphSchemes wallVelocity); "
                      "Pomega = -sum rho0 (nu + nuT) |curl u|^2 V (renormalised curl)",
                      "PN = explicit numerical power = sum of the PN_ columns: the model's numerical parts (" +
                          (partNames.empty() ? std::string(" none") : partNames) +
                          " ), PN_wall = work of the wall particles' pressure in the centred terms, "
                          "PN_shift = -sum m g.du (particles moving with u + du), "
                          "PN_guard = minus the energy the wall guard removed (kinetic energy of the wall-normal velocity "
                          "minus the EP its mirrored positions added; per step, over dt)",
                      "QNresidual = Etotal - Etotal(start) - WNF - QV (the same Q_N as the residual of the balance)",
                      "Pomega_wall, Qomega_wall = the part of Pomega, Qomega from the fluid particles with a wall particle "
                      "inside their support (their curl includes the walls' ghost velocities)",
                      "PV_, QV_ = the viscous parts (" + (viscousNames.empty() ? std::string(" none") : viscousNames) +
                          " ; laminar: nu, eddy: the LES eddy viscosity nu_T), their sum is PV, QV; "
                          "Pomega_eddy, Qomega_eddy = the part of Pomega, Qomega with nuT in place of nu + nuT"});
}

template <int D> void Energy<D>::stage(const StageState<D>& state)
{
    if (state.stage == 0) {
        step_ = EnergyIntegrals{};
        stepPending_ = false;
    }
    step_.add(powers_.compute(state), state.weight);
    stepPending_ = state.stage == 3;
}

template <int D> void Energy<D>::execute(const SolverView<D>& view)
{
    if (!file_) open(view);
    const EnergyTerms e = energyTerms(view);
    const double total = e.kinetic + e.potential + e.elastic;
    if (!started_) {
        started_ = true;
        startEnergy_ = total;
        startGuard_ = lastGuard_ = view.guardEnergy;
    }
    // The wall guard acts after the last stage: its energy enters per step, not per stage.
    const double guardPower = view.dt > 0.0 ? -(view.guardEnergy - lastGuard_) / view.dt : 0.0;
    lastGuard_ = view.guardEnergy;
    const double guardQ = -(view.guardEnergy - startGuard_);
    if (stepPending_) {
        total_.add(step_);
        lastMean_ = EnergyIntegrals{};
        if (view.dt > 0.0) lastMean_.add(step_, 1.0 / view.dt);
        stepPending_ = false;
    }
    if (!schedule_.due(view.time)) return;
    const double qn = numericalSum(total_, parts_) + guardQ;
    row_ = {e.kinetic, e.potential, e.elastic, total,
            lastMean_.nonInertial, total_.nonInertial, lastMean_.viscous, total_.viscous,
            lastMean_.enstrophy, total_.enstrophy, numericalSum(lastMean_, parts_) + guardPower, qn,
            total - startEnergy_ - total_.nonInertial - total_.viscous};
    appendPartValues(row_, parts_, EnergyRole::numerical, lastMean_, total_);
    row_.insert(row_.end(), {lastMean_.wall, total_.wall, lastMean_.shift, total_.shift, guardPower, guardQ,
                             lastMean_.enstrophyWall, total_.enstrophyWall});
    appendPartValues(row_, parts_, EnergyRole::viscous, lastMean_, total_);
    row_.insert(row_.end(), {lastMean_.enstrophyEddy, total_.enstrophyEddy});
    file_->write(view.time, row_);
}

template EnergyTerms energyTerms<2>(const SolverView<2>&);
template EnergyTerms energyTerms<3>(const SolverView<3>&);
template double viscousPower<2>(const SolverView<2>&);
template double viscousPower<3>(const SolverView<3>&);
template class Energy<2>;
template class Energy<3>;

} // namespace sph
