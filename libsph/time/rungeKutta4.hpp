// Classical fourth-order Runge-Kutta coefficients: stage times c, update weights a (of the
// next stage) and b (of the final combination).
#pragma once
#include <array>

namespace sph::rk4 {

inline constexpr std::array<double, 4> c{0.0, 0.5, 0.5, 1.0};
inline constexpr std::array<double, 4> a{0.5, 0.5, 1.0, 0.0};   // y_{s+1} = y0 + a[s] dt k_s
inline constexpr std::array<double, 4> b{1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
// The stability boundary on the negative real axis: 1 + z + z^2/2 + z^3/6 + z^4/24 = 1 at
// z = -2.78529356340528..., the real root of z^3 + 4 z^2 + 12 z + 24; a mode decaying at the rate
// lambda is damped while lambda dt <= this.
inline constexpr double realStabilityLimit = 2.7852935634052816;

} // namespace sph::rk4
