// The time-step limit of an explicit SPH diffusion term (docs/theory.md, "Stability of the
// Riemann diffusion"). A term df_i/dt = a sum_j (f_j - f_i) |grad_i W_ij| V_j damps the lattice
// mode of wave vector k at the rate a S(k), S(k) = sum_j |grad W(r_j)| dx^D (1 - cos k.r_j), and
// classical RK4 damps a real negative rate only while dt * rate <= rk4::realStabilityLimit.
#pragma once
#include "kernel/wendlandC2.hpp"

namespace sph {

// h max_k S(k) on the square (2D) or cubic (3D) lattice of spacing dx: the largest decay rate of
// the term above for a = 1, in units of 1/h. For h = 2 dx: 2.518 in 2D, 3.102 in 3D.
template <int D> [[nodiscard]] double latticeDiffusionNumber(const WendlandC2<D>& kernel, double dx);

} // namespace sph
