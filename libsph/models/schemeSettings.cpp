// Reading the model choice of system/sphSchemes (case-format.md, "The core keys").
#include "models/schemeSettings.hpp"

namespace sph {

const std::vector<std::string>& modelNames()
{
    static const std::vector<std::string> names{"standardSPH", "deltaSPH", "riemannSPH", "rhodSPH", "deltaStarSPH"};
    return names;
}

const std::vector<std::string>& schemeSettingsKeys()
{
    static const std::vector<std::string> keys{"model", "hdx", "deltaSPH", "deltaStarSPH", "rhodSPH", "les", "shifting", "riemann", "wallGuard", "wallVelocity", "freeSurfaceUpdate"};
    return keys;
}

SchemeSettings readSchemeSettings(const Dictionary& dict)
{
    dict.checkKnownKeys(schemeSettingsKeys());
    SchemeSettings s;
    if (dict.found("model")) s.model = dict.getChoice("model", modelNames(), "model");
    s.hdx = dict.getOrDefault<double>("hdx", 2.0);
    if (dict.found("wallGuard")) s.wallGuard = dict.getChoice("wallGuard", {"on", "off"}, "wallGuard setting") == "on";
    if (dict.found("wallVelocity"))
        s.wallVelocity = dict.getChoice("wallVelocity", {"noSlip", "freeSlip"}, "wallVelocity setting") == "noSlip"
                             ? WallVelocity::noSlip
                             : WallVelocity::freeSlip;
    if (dict.found("freeSurfaceUpdate"))
        s.freeSurfaceEveryStage =
            dict.getChoice("freeSurfaceUpdate", {"step", "stage"}, "freeSurfaceUpdate setting") == "stage";
    if (s.hdx < 1.0 || s.hdx > 4.0)
        dict.fail(dict.entry("hdx").line, "'hdx' (h/dx) must lie in [1, 4], found " + std::to_string(s.hdx));
    return s;
}

} // namespace sph
