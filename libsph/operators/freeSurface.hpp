// Free-surface detection of Marrone et al. 2010 (docs/theory.md "Free-surface flags and the order in time"): lambda_i, the normal n_i,
// the free-surface flags (eigenvalue thresholds + scan test), the band near the surface and the inner set.
#pragma once
#include "kernel/wendlandC2.hpp"
#include "neighbour/cellList.hpp"
#include "stage/haloRefresh.hpp"
#include "stage/stageFields.hpp"

#include <cstdint>
#include <vector>

namespace sph {

// docs/theory.md "Free-surface flags and the order in time" step 1: lambda <= this is free surface at once ...
inline constexpr double freeSurfaceLambdaSurface = 0.2;
// ... lambda > this is interior; in between the scan test of step 3 decides.
inline constexpr double freeSurfaceLambdaInterior = 0.75;
// Step 4: inner particles need Gamma_i >= this.
inline constexpr double freeSurfaceInnerGamma = 0.95;
// Relative widening of the scan regions of step 3, so that a neighbour exactly on their boundary
// (on a lattice: the first layer of a 45-degree staircase seen from the second) covers i, not round-off.
inline constexpr double freeSurfaceScanTieTolerance = 1e-9;
// |nu_i| h below this: the normal is undefined (0); a scan candidate without a normal is surface.
inline constexpr double freeSurfaceNormalFloor = 1e-8;

// Per-particle results, all of size N (local, cell-sorted index). Wall particles: lambda 1,
// gamma 1, normal 0, every flag 0.
template <int D> struct FreeSurfaceFields {
    // Min eigenvalue of (M_i + M_i^T)/2 (B_i of section 2): ~1 inside, ~0.5 at a flat surface.
    std::vector<double> lambda;
    // n_i = nu_i/|nu_i|, nu_i = -L_i sum_j grad_i W_ij V_j (outward, section 6 step 2); 0 if undefined.
    std::vector<Vec<D>> normal;
    std::vector<std::uint8_t> surface; // 1: free-surface particle (section 6 steps 1-3)
    std::vector<std::uint8_t> band;    // 1: not surface, a surface particle within 2h (step 4)
    std::vector<std::uint8_t> inner;   // 1: neither surface nor band, and Gamma_i >= 0.95 (step 4)
    std::vector<double> gamma;         // Gamma_i = sum_j W_ij V_j, j = i included
};

// Fills `out` for the sorted set. `L` is the renormalisation matrix of computeRenormalisation
// (operators/renormalisation.hpp), used for the normal only; M_i is recomputed here for lambda.
//
// Neighbours: wall particles count in M_i, Gamma_i and the normal sum (a fluid particle next to a
// wall is not surface). In the scan test only fluid neighbours can cover the umbrella: wall
// particles above the surface (tank sides at a contact line) are not fluid beyond the surface.
// The normal's direction is meaningful near the surface only (inside, nu_i is round-off or noise).
//
// Two neighbour passes: (1) per particle M_i, Gamma_i, the normal, and for candidates
// (0.2 < lambda_i <= 0.75) the scan test of step 3 with T = r_i + h n_i, test (A) and (B) in 2D,
// (A) and the 45-degree cone (B3D) in 3D; (2) the band, from the neighbours' surface flags.
template <int D>
void detectFreeSurface(const StageFields<D>& f, const std::vector<Vec<D>>& positions,
                       const CellList<D>& cells, const WendlandC2<D>& kernel, const std::vector<Mat<D>>& L,
                       FreeSurfaceFields<D>& out, const HaloRefresh* halo = nullptr);

} // namespace sph
