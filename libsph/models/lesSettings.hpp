// The LES closure settings of system/sphSchemes (docs/theory.md "LES closure"):
// les { Cs 0.12; Cdelta 6; lengthOverDx 1; } switches the eddy viscosity on for the model,
// `les off;` or no `les` entry leaves it out (a scene pays nothing for it).
#pragma once
#include "core/vec.hpp"
#include "dictionary/dictionary.hpp"

#include <cmath>

namespace sph {

struct LesSettings {
    bool enabled = false;
    double Cs = 0.12;           // Smagorinsky constant of nu_T = (Cs l)^2 ||D||
    double Cdelta = 6.0;        // constant of the adaptive diffusion delta_i = (Cdelta l)^2 ||D||
    double lengthOverDx = 1.0;  // l / dx (docs/theory.md "LES closure", "The LES length scale l")
};

[[nodiscard]] LesSettings readLesSettings(const Dictionary& schemes);

// ||D|| = sqrt(2 D:D), D = (G + G^T)/2, for the velocity gradient G.
template <int D> [[nodiscard]] double strainRateNorm(const Mat<D>& G)
{
    const Mat<D> S = 0.5 * (G + G.transpose());
    return std::sqrt(2.0 * S.squaredNorm());
}

} // namespace sph
