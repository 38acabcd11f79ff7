// The ghost velocity a wall particle shows the viscous term and the velocity gradient (LES
// eddy viscosity, curl, deltaStarSPH's delta_i), built from the Shepard average u~ of the fluid
// around it (numerics.md section 8; system/sphSchemes `wallVelocity noSlip | freeSlip;`):
//   noSlip:   u_w = -u~                               (u = 0 on the wall)
//   freeSlip: u_w = u~ with the components normal to the faces the particle lies behind
//             reversed (the mirror image: no shear at the wall, the normal velocity still opposed;
//             in a corner both components are reversed, as for the no-slip ghost).
// Continuity and the pressure gradient see the wall at rest in either case (docs/theory.md, "Walls").
#pragma once
#include "core/vec.hpp"

namespace sph {

enum class WallVelocity { noSlip, freeSlip };

// The sphSchemes word of each rule.
[[nodiscard]] constexpr const char* wallVelocityName(WallVelocity v)
{
    return v == WallVelocity::noSlip ? "noSlip" : "freeSlip";
}

template <int D> struct WallVelocityRule {
    WallVelocity kind = WallVelocity::noSlip;
    // The tank's interior (the faces of caseSetupDict's domain); a wall particle lies behind the
    // faces along whose axis it is outside [faceLo, faceHi].
    Vec<D> faceLo = Vec<D>::Zero(), faceHi = Vec<D>::Zero();

    [[nodiscard]] Vec<D> ghost(const Vec<D>& wallPosition, const Vec<D>& shepardVelocity) const
    {
        if (kind == WallVelocity::noSlip) return -shepardVelocity;
        Vec<D> u = shepardVelocity;
        for (int a = 0; a < D; ++a)
            if (wallPosition[a] < faceLo[a] || wallPosition[a] > faceHi[a]) u[a] = -u[a];
        return u;
    }
};

} // namespace sph
