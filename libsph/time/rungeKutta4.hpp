// Classical fourth-order Runge-Kutta: the coefficients (stage times c, update weights a of the
// next stage and b of the final combination) and the update of a state by one stage's slope.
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

// Stage s of a step of length dt, with its weights b[s] and a[s] dt.
struct Stage {
    int s;
    double dt;
    double b;     // b[s]
    double adt;   // a[s] dt
};

[[nodiscard]] constexpr Stage stage(int s, double dt) { return {s, dt, b[s], a[s] * dt}; }

// The update of one value y (a position, velocity or density) by the slope k of stage st, from
// its value y0 at the start of the step: acc gathers the final combination sum_s b_s k_s, and y
// becomes the next stage's y0 + a_s dt k_s, after the last stage the end of the step y0 + dt acc.
template <class T, class K> void update(const Stage& st, const T& y0, const K& k, T& acc, T& y)
{
    if (st.s == 0) acc = st.b * k;
    else acc += st.b * k;
    if (st.s < 3) y = y0 + st.adt * k;
    else y = y0 + st.dt * acc;
}

} // namespace sph::rk4
