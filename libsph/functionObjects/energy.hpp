// Energy<D>: the mechanical and elastic energy of the fluid and the powers of the balance of
// docs/theory.md "Discrete energy balance" (controlDict `functions { name { type energy; } }`), integrated over
// the solver's RK4 stages.
#pragma once
#include "functionObjects/datFile.hpp"
#include "functionObjects/energyPowers.hpp"
#include "functionObjects/functionObject.hpp"
#include "functionObjects/sampleSchedule.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sph {

// e(rho) = c0^2 [ln(rho/rho0) + rho0/rho - 1], the elastic energy per unit mass of the linear EOS
// (docs/theory.md "Discrete energy balance"), evaluated without the cancellation of the closed form near rho0.
[[nodiscard]] double elasticEnergyPerMass(double rho, double rho0, double c0);

// Over fluid particles, tank frame (docs/theory.md "Discrete energy balance"): EK = 1/2 sum m |u|^2,
// EP = -sum m g.r (g = fluid->g), EC = sum m e(rho), PNF = -sum m a_tank.u.
struct EnergyTerms {
    double kinetic = 0.0;
    double potential = 0.0;
    double elastic = 0.0;
    double nonInertialPower = 0.0;
};
template <int D> [[nodiscard]] EnergyTerms energyTerms(const SolverView<D>& view);

// Power of the laminar viscous force, P_V = sum_i u_i . F^V_i over fluid i (docs/theory.md "The equations as composed terms"),
// in the pair form (K/2) sum_i sum_j mu V_i V_j (u_ij.r_ij)^2 W'(r)/r^3 <= 0, K = 2(d+2), mu = rho0 nu.
// Fluid-fluid pairs are summed both ways (K/2 each). A fluid-wall pair is visited once, from the
// fluid side, with weight K: the wall does no work, so the whole pair power u_i.F_ij is the
// fluid's. Walls enter with u = 0, not with their no-slip ghost velocity (-Shepard mean of the
// fluid), which the view does not carry. 0 when nu = 0.
template <int D> [[nodiscard]] double viscousPower(const SolverView<D>& view);

// The time integrals of the stage powers (functionObjects/energyPowers.hpp), accumulated with the
// RK4 weights: sum over steps and stages of b_s dt P_s.
struct EnergyIntegrals {
    double nonInertial = 0.0, viscous = 0.0, enstrophy = 0.0, enstrophyWall = 0.0, enstrophyEddy = 0.0, wall = 0.0,
           shift = 0.0;
    std::vector<double> parts;

    void add(const StagePowers& p, double weight);
    void add(const EnergyIntegrals& other, double factor = 1.0);
};

// Columns EK EP EC Etotal PNF WNF PV QV Pomega Qomega PN QN QNresidual, then PN_<part> QN_<part>
// for each numerical energy part of the model, then PN_wall QN_wall PN_shift QN_shift PN_guard
// QN_guard, then Pomega_wall Qomega_wall: the part of Pomega, Qomega from the fluid particles with a
// wall particle inside their support (docs/case-format.md "As implemented"). EK EP EC Etotal at
// the row's time; the P columns are the powers averaged over the step that ended at the row's
// time (sum_s b_s P_s; 0 in the start row);
// the Q and W columns their time integrals from the start, over every step (not only the rows),
// exact to the order of the RK4 state (docs/theory.md "Discrete energy balance"); QNresidual = Etotal - Etotal(start) - WNF - QV.
// The stage integration runs only when the solver calls stage() (the run registers the object).
template <int D> class Energy : public FunctionObject<D>, public StageObserver<D> {
public:
    Energy(std::string name, const Dictionary& dict, const CaseDirectory& caseDir, double startTime);

    [[nodiscard]] const std::string& name() const override { return name_; }
    void execute(const SolverView<D>& view) override;
    [[nodiscard]] StageObserver<D>* stageObserver() override { return this; }
    void stage(const StageState<D>& state) override;
    [[nodiscard]] bool wantsPartRates() const override { return true; }
    [[nodiscard]] bool runsInParallel() const override { return true; }

    [[nodiscard]] const EnergyIntegrals& integrals() const { return total_; }

private:
    void open(const SolverView<D>& view);

    std::string name_;
    std::filesystem::path root_;
    double startTime_;
    SampleSchedule schedule_;
    std::optional<DatFile> file_;
    std::vector<EnergyPart> parts_;
    EnergyPowers<D> powers_;
    EnergyIntegrals step_, total_, lastMean_;
    bool stepPending_ = false;
    bool started_ = false;
    double startEnergy_ = 0.0;
    double startGuard_ = 0.0, lastGuard_ = 0.0;   // SolverView::guardEnergy at the start, last step
    std::vector<double> row_;
};

} // namespace sph
