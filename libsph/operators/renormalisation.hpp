// Per-particle pre-passes of the renormalised operators (docs/theory.md "The equations as composed terms"):
// L_i = M_i^{-1}, M_i[a][b] = sum_j d_a W_ij (x_j - x_i)_b V_j (identity where M_i is
// ill-conditioned), and the renormalised gradient <grad f>^L_i = L_i sum_j (f_j - f_i) grad_i W_ij V_j.
#pragma once
#include "kernel/wendlandC2.hpp"
#include "neighbour/cellList.hpp"
#include "operators/shiftingVelocity.hpp"
#include "stage/stageFields.hpp"

#include <vector>

namespace sph {

// |det M_i| below this: L_i = I (near a free surface M_i becomes singular).
inline constexpr double renormalisationDeterminantFloor = 1e-2;

// Fills L (size N) for fluid particles; wall entries are identity.
template <int D>
void computeRenormalisation(const StageFields<D>& f, const std::vector<Vec<D>>& positions, const CellList<D>& cells,
                            const WendlandC2<D>& kernel, std::vector<Mat<D>>& L);

// L as above and, in the same neighbour pass, the renormalised gradient of `field` for fluid
// particles (walls: zero).
template <int D>
void computeRenormalisedGradient(const StageFields<D>& f, const double* field, const std::vector<Vec<D>>& positions,
                                 const CellList<D>& cells, const WendlandC2<D>& kernel, std::vector<Mat<D>>& L,
                                 std::vector<Vec<D>>& gradient);

// L and, in the same neighbour pass, whichever of the renormalised density gradient
// <grad rho>^L_i and velocity gradient (grad u)_i[a][b] = d u_a / d x_b (docs/theory.md "The equations as composed terms";
// walls enter with their ghost velocity) are asked for (non-null), and the shift's sums with that
// weight (shiftingVelocity.hpp; both non-null, every fluid particle's). Walls get zero gradients.
template <int D>
void computeRenormalisedFields(const StageFields<D>& f, const std::vector<Vec<D>>& positions, const CellList<D>& cells,
                               const WendlandC2<D>& kernel, std::vector<Mat<D>>& L,
                               std::vector<Vec<D>>* densityGradient, std::vector<Mat<D>>* velocityGradient,
                               const ShiftWeight* shiftWeight = nullptr, ShiftSums<D>* shift = nullptr);

} // namespace sph
