// The per-face wall velocity rule: its log words and its check against the case's dimension.
#include "boundary/wallVelocity.hpp"

#include "core/error.hpp"

namespace sph {

WallVelocitySetting WallVelocitySetting::all(WallVelocity v)
{
    WallVelocitySetting s;
    s.face.fill(v);
    s.fallback = v;
    return s;
}

std::string WallVelocitySetting::describe(int dimension) const
{
    const int faces = 2 * dimension;
    bool uniform = true;
    for (int f = 1; f < faces; ++f) uniform = uniform && face[f] == face[0];
    if (uniform) return std::string(wallVelocityName(face[0])) + " walls";
    std::string text = "walls";
    for (const WallVelocity v : {WallVelocity::noSlip, WallVelocity::freeSlip}) {
        std::string names;
        for (int f = 0; f < faces; ++f)
            if (face[f] == v) names += std::string(" ") + wallFaceNames[f];
        if (!names.empty()) text += std::string(text == "walls" ? " " : ", ") + wallVelocityName(v) + " on" + names;
    }
    return text;
}

template <int D>
WallVelocityRule<D>::WallVelocityRule(WallVelocity all, const Vec<D>& lo, const Vec<D>& hi)
    : WallVelocityRule(WallVelocitySetting::all(all), lo, hi)
{
}

template <int D>
WallVelocityRule<D>::WallVelocityRule(const WallVelocitySetting& setting, const Vec<D>& lo, const Vec<D>& hi)
    : fallback(setting.fallback), faceLo(lo), faceHi(hi)
{
    if (D == 2 && !setting.zFaceOrigin.empty())
        throw Error(setting.zFaceOrigin + " in a 2D case; its faces are xMin xMax yMin yMax");
    for (int f = 0; f < 2 * D; ++f) face[f] = setting.face[f];
}

template struct WallVelocityRule<2>;
template struct WallVelocityRule<3>;

} // namespace sph
