// Reading the model choice of system/sphSchemes (case-format.md, "The core keys").
#include "models/schemeSettings.hpp"

#include "models/modelRegistry.hpp"

#include <algorithm>

namespace sph {

const std::vector<std::string>& schemeSettingsKeys()
{
    // model, hdx, the sub-dictionaries the models of the registry read, then the settings of
    // every model.
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> k{"model", "hdx"};
        for (const ModelEntry& e : modelRegistry())
            for (const std::string& key : e.keys)
                if (std::find(k.begin(), k.end(), key) == k.end()) k.push_back(key);
        k.insert(k.end(), {"les", "wallGuard", "wallVelocity", "freeSurfaceUpdate"});
        return k;
    }();
    return keys;
}

namespace {

WallVelocity wallVelocityChoice(const Dictionary& dict, const std::string& key)
{
    return dict.getChoice(key, {"noSlip", "freeSlip"}, "wallVelocity setting") == "noSlip" ? WallVelocity::noSlip
                                                                                        : WallVelocity::freeSlip;
}

// `wallVelocity noSlip;` or `wallVelocity { default noSlip; zMin freeSlip; ... }`.
WallVelocitySetting readWallVelocity(const Dictionary& schemes)
{
    if (!schemes.isDict("wallVelocity")) return WallVelocitySetting::all(wallVelocityChoice(schemes, "wallVelocity"));
    const Dictionary& faces = schemes.subDict("wallVelocity");
    std::vector<std::string> known{"default"};
    known.insert(known.end(), wallFaceNames.begin(), wallFaceNames.end());
    faces.checkKnownKeys(known);
    WallVelocitySetting s;
    if (faces.found("default")) s.fallback = wallVelocityChoice(faces, "default");
    for (std::size_t f = 0; f < wallFaceNames.size(); ++f) {
        const std::string name = wallFaceNames[f];
        s.face[f] = faces.found(name) ? wallVelocityChoice(faces, name) : s.fallback;
        const bool zFace = f >= 4;   // zMin, zMax: refused in a 2D case (WallVelocityRule<2>)
        if (zFace && faces.found(name) && s.zFaceOrigin.empty())
            s.zFaceOrigin = located(faces.file(), faces.entry(name).line, "wallVelocity face '" + name + "'");
    }
    return s;
}

} // namespace

SchemeSettings readSchemeSettings(const Dictionary& dict)
{
    dict.checkKnownKeys(schemeSettingsKeys());
    SchemeSettings s;
    if (dict.found("model")) s.model = dict.getChoice("model", modelNames(), "model");
    s.hdx = dict.getOrDefault<double>("hdx", 2.0);
    if (dict.found("wallGuard")) s.wallGuard = dict.getChoice("wallGuard", {"on", "off"}, "wallGuard setting") == "on";
    if (dict.found("wallVelocity")) s.wallVelocity = readWallVelocity(dict);
    if (dict.found("freeSurfaceUpdate"))
        s.freeSurfaceEveryStage =
            dict.getChoice("freeSurfaceUpdate", {"step", "stage"}, "freeSurfaceUpdate setting") == "stage";
    if (s.hdx < 1.0 || s.hdx > 4.0)
        dict.fail(dict.entry("hdx").line, "'hdx' (h/dx) must lie in [1, 4], found " + std::to_string(s.hdx));
    return s;
}

} // namespace sph
