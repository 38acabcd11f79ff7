// The ghost velocity a wall particle shows the viscous term and the velocity gradient (LES
// eddy viscosity, curl, deltaStarSPH's delta_i), built from the Shepard average u~ of the fluid
// around it (docs/theory.md "Walls"; system/sphSchemes `wallVelocity`):
//   noSlip:   u_w = -u~                               (u = 0 on the wall)
//   freeSlip: u_w = u~ with the component normal to the face reversed (the mirror image: no
//             shear at the wall, the normal velocity still opposed).
// The rule is chosen per face of the tank (xMin xMax yMin yMax, and zMin zMax in 3D):
//   wallVelocity noSlip;                                        // the whole tank
//   wallVelocity { default noSlip; zMin freeSlip; zMax freeSlip; }   // one rule per face
// A wall particle behind several faces (a corner or an edge) takes the no-slip ghost when any of
// them is no-slip, otherwise every normal component reversed; a wall particle behind no face
// (none in a tank) takes the `default` rule.
// Continuity and the pressure gradient see the wall at rest in either case (docs/theory.md, "Walls").
#pragma once
#include "core/vec.hpp"

#include <array>
#include <string>

namespace sph {

enum class WallVelocity { noSlip, freeSlip };

// The sphSchemes word of each rule.
[[nodiscard]] constexpr const char* wallVelocityName(WallVelocity v)
{
    return v == WallVelocity::noSlip ? "noSlip" : "freeSlip";
}

// The faces of the tank, in the order of WallVelocitySetting::face: face 2a is the low face of
// axis a, face 2a + 1 the high one.
inline constexpr std::array<const char*, 6> wallFaceNames{"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};

// What sphSchemes `wallVelocity` says, before the dimension is known.
struct WallVelocitySetting {
    std::array<WallVelocity, 6> face{WallVelocity::noSlip, WallVelocity::noSlip, WallVelocity::noSlip,
                                     WallVelocity::noSlip, WallVelocity::noSlip, WallVelocity::noSlip};
    WallVelocity fallback = WallVelocity::noSlip;   // `default`
    // "system/sphSchemes line 7: wallVelocity face 'zMin'" when a z face is named: a 2D case
    // refuses it.
    std::string zFaceOrigin;

    [[nodiscard]] static WallVelocitySetting all(WallVelocity v);
    // The log's words: "noSlip walls" for one rule on every face of a `dimension`-D tank,
    // "walls noSlip on xMin xMax yMin yMax, freeSlip on zMin zMax" for several.
    [[nodiscard]] std::string describe(int dimension) const;
};

template <int D> struct WallVelocityRule {
    std::array<WallVelocity, 2 * D> face{};   // all noSlip
    WallVelocity fallback = WallVelocity::noSlip;
    // The tank's interior (the faces of the case's domain); a wall particle lies behind the
    // faces along whose axis it is outside [faceLo, faceHi].
    Vec<D> faceLo = Vec<D>::Zero(), faceHi = Vec<D>::Zero();

    WallVelocityRule() = default;
    // One rule for every face.
    WallVelocityRule(WallVelocity all, const Vec<D>& lo, const Vec<D>& hi);
    // The faces of a D-dimensional tank; throws sph::Error naming the line of a z face in 2D.
    WallVelocityRule(const WallVelocitySetting& setting, const Vec<D>& lo, const Vec<D>& hi);

    [[nodiscard]] Vec<D> ghost(const Vec<D>& wallPosition, const Vec<D>& shepardVelocity) const
    {
        Vec<D> u = shepardVelocity;
        bool behind = false;
        for (int a = 0; a < D; ++a) {
            const int side = wallPosition[a] < faceLo[a] ? 0 : wallPosition[a] > faceHi[a] ? 1 : -1;
            if (side < 0) continue;
            behind = true;
            if (face[2 * a + side] == WallVelocity::noSlip) return -shepardVelocity;
            u[a] = -u[a];
        }
        if (!behind && fallback == WallVelocity::noSlip) return -shepardVelocity;
        return u;
    }
};

} // namespace sph
