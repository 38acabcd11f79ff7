// The particle-shifting velocity of the quasi-Lagrangian models (docs/theory.md "Shifting at a wall", the
// delta-LES-SPH law): du_i = -l Ma c0 sum_j [1 + R (W_ij / W(dx))^n] grad_i W_ij V_j with
// l Ma c0 = l Umax, bounded by |du_i| <= Umax / 2; zero on free-surface particles, tangential
// (I - n n) du in the band near the free surface; zero on walls, and scaled by
// max(0, 1 - 2 sum_{j wall} W_ij V_j) near them, so that it fades out to 0 at a wall face (the ALE
// wall condition, docs/theory.md "Shifting at a wall").
#pragma once
#include "kernel/wendlandC2.hpp"
#include "neighbour/cellList.hpp"
#include "stage/shiftingSettings.hpp"
#include "stage/stageFields.hpp"

#include <cstdint>
#include <vector>

namespace sph {

// surface / band / normal come from the free-surface detection (docs/theory.md "Free-surface flags and the order in time"); all null for a
// scene without free surface (then the full shift applies everywhere).
template <int D>
void computeShiftingVelocity(const StageFields<D>& f, const std::vector<Vec<D>>& positions, const CellList<D>& cells,
                             const WendlandC2<D>& kernel, double dx, double uMax, const ShiftingSettings& settings,
                             const std::uint8_t* surface, const std::uint8_t* band, const Vec<D>* normal,
                             std::vector<Vec<D>>& shifting);

} // namespace sph
