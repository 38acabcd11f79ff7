// Conservation<D>: totals over the fluid particles, to watch mass, momentum and volume drift
// (controlDict `functions { name { type conservation; } }`).
#pragma once
#include "functionObjects/datFile.hpp"
#include "functionObjects/functionObject.hpp"
#include "functionObjects/sampleSchedule.hpp"

#include <cstdint>
#include <string>

namespace sph {

// Fluid particles only: mass sum m, momentum sum m u, volume sum m/rho.
template <int D> struct FluidTotals {
    double mass = 0.0;
    Vec<D> momentum = Vec<D>::Zero();
    double volume = 0.0;
};
// (own: in a parallel run the mask of this rank's own particles; null: every particle.)
template <int D> [[nodiscard]] FluidTotals<D> fluidTotals(const ParticleSet<D>& set, const std::uint8_t* own = nullptr);

// Columns mass momentum_x momentum_y [momentum_z] volume volumeError massError, where the errors
// are value / value(first execute) - 1.
template <int D> class Conservation : public FunctionObject<D> {
public:
    Conservation(std::string name, const Dictionary& dict, const CaseDirectory& caseDir, double startTime);

    [[nodiscard]] const std::string& name() const override { return name_; }
    void execute(const SolverView<D>& view) override;
    [[nodiscard]] bool runsInParallel() const override { return true; }

private:
    std::string name_;
    SampleSchedule schedule_;
    DatFile file_;
    bool haveReference_ = false;
    double mass0_ = 0.0;
    double volume0_ = 0.0;
};

} // namespace sph
