// The per-particle fields a model needs before its pair loop, computed once per RK stage and
// only when asked for (architecture.md): renormalisation matrix and gradients (one fused
// pass), free-surface detection (by default at a step's first stage only), eddy viscosity and
// adaptive diffusivity, shifting velocity.
#pragma once
#include "core/particleSet.hpp"
#include "models/model.hpp"
#include "operators/freeSurface.hpp"
#include "operators/shiftingVelocity.hpp"
#include "solver/rankDistribution.hpp"

#include <vector>

namespace sph {

template <int D> class StagePreparation {
public:
    // Fills the work arrays `needs` asks for and points `f` at them. Output fields
    // (eddyViscosity, freeSurface, normal, shiftingVelocity) are kept in the particle set, so
    // they follow its reordering and are written with it. detectSurface false keeps the
    // free-surface fields of the previous call (the same particles in the same order: the
    // later stages of one step). In a parallel run (`ranks`) the shift's velocity scale is that of
    // every rank's own particles; the time-step limits below are this rank's (the solver reduces
    // them with its other maxima in one round).
    void prepare(const ModelBase<D>& model, ParticleSet<D>& set, const CellList<D>& cells,
                 const WendlandC2<D>& kernel, double dx, StageFields<D>& f, bool detectSurface = true,
                 const RankDistribution<D>* ranks = nullptr);

    // The largest eddy viscosity of this rank's own particles (0 without LES).
    [[nodiscard]] double maxEddyViscosity() const { return maxEddyViscosity_; }
    // The largest adaptive density diffusivity delta_i of this rank's own particles (0 without it):
    // an explicit diffusion too.
    [[nodiscard]] double maxDiffusivity() const { return maxDiffusivity_; }
    // The shifting velocity of the last prepared stage, or null when the model has none.
    [[nodiscard]] const std::vector<Vec<D>>* shiftingVelocity(const ParticleSet<D>& set) const;

private:
    std::vector<Mat<D>> renormalisation_;
    std::vector<Vec<D>> densityGradient_;
    std::vector<Mat<D>> velocityGradient_;
    ShiftSums<D> shiftSums_;   // the shift's neighbour sums of the stage (renormalisation pass)
    std::vector<double> diffusivity_;
    std::vector<std::uint8_t> renormalisedPressure_;
    FreeSurfaceFields<D> freeSurface_;
    double maxEddyViscosity_ = 0.0;
    double maxDiffusivity_ = 0.0;
};

} // namespace sph
