// Reading system/caseSetupDict (case-format.md, "The core keys").
#include "setup/setupSettings.hpp"

#include <cmath>

namespace sph {

const std::vector<std::string>& setupSettingsKeys()
{
    static const std::vector<std::string> keys{"dimension", "dx",      "domain",      "walls",
                                               "periodic",  "regions", "perturbation"};
    return keys;
}

int readSetupDimension(const Dictionary& dict)
{
    const int d = dict.get<int>("dimension");
    if (d != 2 && d != 3) dict.fail(dict.entry("dimension").line, "'dimension' must be 2 or 3, found " + std::to_string(d));
    return d;
}

template <int D> bool RegionSpec<D>::contains(const Vec<D>& r) const
{
    if (shape == Shape::box) return (r.array() >= min.array()).all() && (r.array() <= max.array()).all();
    return (r - centre).squaredNorm() <= radius * radius * (1.0 + 1e-12);
}

template <int D> double RegionSpec<D>::top(const Vec<D>& up) const
{
    if (shape == Shape::ball) return centre.dot(up) + radius;
    double t = 0.0;
    for (int a = 0; a < D; ++a) t += up[a] * (up[a] > 0 ? max[a] : min[a]);
    return t;
}

namespace {

constexpr const char* axisNames = "xyz";

template <int D> std::array<FieldExpression, D> readVelocity(const Dictionary& region)
{
    std::array<FieldExpression, D> velocity;
    for (auto& v : velocity) v = {"0", region.line()};
    if (!region.found("velocity")) return velocity;
    const Entry& e = region.entry("velocity");
    if (e.tokens.size() != 1 || e.tokens[0].type != Token::Type::list || e.tokens[0].items.size() != D)
        region.fail(e.line, "expected 'velocity' as a list of " + std::to_string(D) +
                                " numbers or quoted expressions, e.g. (0 0) or (\"-100*x\" \"100*y\")");
    for (int a = 0; a < D; ++a) {
        const Token& t = e.tokens[0].items[a];
        if (t.type != Token::Type::number && t.type != Token::Type::string)
            region.fail(e.line, std::string("velocity component ") + axisNames[a] +
                                    ": expected a number or a quoted expression, found " + t.describe());
        velocity[a] = {t.text, e.line};
    }
    return velocity;
}

template <int D> RegionSpec<D> readRegion(const Dictionary& region, const std::string& name)
{
    region.checkKnownKeys({"shape", "min", "max", "centre", "radius", "velocity", "pressure"});
    RegionSpec<D> spec;
    spec.name = name;
    spec.line = region.line();
    const std::vector<std::string> shapes = D == 2 ? std::vector<std::string>{"box", "circle"}
                                                   : std::vector<std::string>{"box", "sphere"};
    const std::string shape = region.getChoice("shape", shapes, "shape");
    if (shape == "box") {
        spec.min = region.get<Vec<D>>("min");
        spec.max = region.get<Vec<D>>("max");
        if (!(spec.max.array() > spec.min.array()).all())
            region.fail(region.entry("max").line, "region '" + name + "': 'max' must exceed 'min' on every axis");
    } else {
        spec.shape = RegionSpec<D>::Shape::ball;
        spec.centre = region.get<Vec<D>>("centre");
        spec.radius = region.get<double>("radius");
        if (spec.radius <= 0.0) region.fail(region.entry("radius").line, "region '" + name + "': 'radius' must be positive");
    }
    spec.velocity = readVelocity<D>(region);
    if (region.found("pressure")) {
        const Entry& e = region.entry("pressure");
        if (e.tokens.size() != 1 || e.tokens[0].type == Token::Type::list)
            region.fail(e.line, "expected 'pressure' as a number, hydrostatic or a quoted expression");
        const Token& t = e.tokens[0];
        if (t.type == Token::Type::word) {
            if (t.text != "hydrostatic")
                region.fail(e.line, "unknown pressure '" + t.text + "'; valid are: a number, hydrostatic, a quoted expression");
            spec.hydrostatic = true;
        } else {
            spec.pressure = {t.text, e.line};
        }
    }
    return spec;
}

} // namespace

template <int D> SetupSettings<D> readSetupSettings(const Dictionary& dict)
{
    dict.checkKnownKeys(setupSettingsKeys());
    if (readSetupDimension(dict) != D) dict.fail(dict.entry("dimension").line, "dimension mismatch");
    SetupSettings<D> s;
    s.file = dict.file();
    s.dx = dict.get<double>("dx");
    if (!(s.dx > 0.0) || !std::isfinite(s.dx)) dict.fail(dict.entry("dx").line, "'dx' must be a positive spacing [m]");

    const Dictionary& domain = dict.subDict("domain");
    domain.checkKnownKeys({"min", "max"});
    s.domainMin = domain.get<Vec<D>>("min");
    s.domainMax = domain.get<Vec<D>>("max");
    for (int a = 0; a < D; ++a) {
        if (!(s.domainMax[a] - s.domainMin[a] >= s.dx))
            domain.fail(domain.entry("max").line, std::string("the domain is empty along ") + axisNames[a] +
                                                      " (max - min must be at least dx)");
    }

    if (dict.found("periodic")) {
        for (const std::string& axis : dict.get<std::vector<std::string>>("periodic")) {
            const std::string valid = std::string(axisNames).substr(0, D);
            if (axis.size() != 1 || valid.find(axis) == std::string::npos)
                dict.fail(dict.entry("periodic").line, "unknown periodic axis '" + axis + "'; valid axes are: (" +
                                                           (D == 2 ? "x y" : "x y z") + ")");
            const int a = static_cast<int>(valid.find(axis));
            const double n = (s.domainMax[a] - s.domainMin[a]) / s.dx;
            if (std::abs(n - std::round(n)) > 1e-6 * n)
                dict.fail(dict.entry("periodic").line, "periodic axis " + axis + ": the domain extent is " +
                                                           std::to_string(n) + " spacings; it must be a whole number");
            s.periodic[a] = true;
        }
    }

    if (dict.found("walls")) {
        if (dict.isDict("walls")) {
            const Dictionary& walls = dict.subDict("walls");
            walls.checkKnownKeys({"layers"});
            s.walls = true;
            if (walls.found("layers") && walls.entry("layers").tokens.size() == 1 &&
                walls.entry("layers").tokens[0].text == "auto") {
                s.wallLayersSetting = 0;
            } else if (walls.found("layers")) {
                s.wallLayersSetting = walls.get<int>("layers");
                if (s.wallLayersSetting < 1) walls.fail(walls.entry("layers").line, "'layers' must be auto or at least 1");
            }
        } else if (dict.get<std::string>("walls") != "none") {
            dict.fail(dict.entry("walls").line, "expected 'walls { layers auto; }' or 'walls none;'");
        }
    }

    const Dictionary& regions = dict.subDict("regions");
    for (const std::string& name : regions.keys()) {
        if (!regions.isDict(name)) regions.fail(regions.entry(name).line, "region '" + name + "' must be a sub-dictionary");
        s.regions.push_back(readRegion<D>(regions.subDict(name), name));
        const RegionSpec<D>& r = s.regions.back();
        const Vec<D> lo = r.shape == RegionSpec<D>::Shape::box ? r.min : Vec<D>(r.centre.array() - r.radius);
        const Vec<D> hi = r.shape == RegionSpec<D>::Shape::box ? r.max : Vec<D>(r.centre.array() + r.radius);
        const double tol = 1e-9 * s.dx;
        if ((lo.array() < s.domainMin.array() - tol).any() || (hi.array() > s.domainMax.array() + tol).any())
            regions.fail(r.line, "region '" + name + "' extends outside the domain");
    }
    if (s.regions.empty()) dict.fail(regions.line(), "'regions' is empty: no fluid to set up");
    if (dict.found("perturbation")) {
        const Dictionary& p = dict.subDict("perturbation");
        p.checkKnownKeys({"amplitude", "seed"});
        s.perturbation = p.get<double>("amplitude");
        if (!(s.perturbation >= 0.0 && s.perturbation <= 0.1))
            p.fail(p.entry("amplitude").line, "'amplitude' must be between 0 and 0.1 (a fraction of dx)");
        const double seed = p.getOrDefault<double>("seed", 1.0);
        if (!(seed >= 0.0 && seed == std::floor(seed) && seed < 9.0e15))
            p.fail(p.entry("seed").line, "'seed' must be a whole number >= 0");
        s.perturbationSeed = static_cast<std::uint64_t>(seed);
    }
    return s;
}

template SetupSettings<2> readSetupSettings<2>(const Dictionary&);
template SetupSettings<3> readSetupSettings<3>(const Dictionary&);
template struct RegionSpec<2>;
template struct RegionSpec<3>;

} // namespace sph
