// The case description in a particle file (caseAttributes.hpp).
#include "io/caseAttributes.hpp"

#include "core/error.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace sph::io {

namespace {

std::vector<std::int32_t> flags(const bool* values, int count)
{
    std::vector<std::int32_t> out;
    for (int k = 0; k < count; ++k) out.push_back(values[k] ? 1 : 0);
    return out;
}

void readFlags(const hdf5::File& h5, const std::string& attribute, bool* out, int count)
{
    const std::vector<double> v = hdf5::readDoubleArrayAttribute(h5, attribute, static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k) {
        if (v[static_cast<std::size_t>(k)] != 0.0 && v[static_cast<std::size_t>(k)] != 1.0)
            hdf5::fail(h5.name, "attribute '" + attribute + "' holds " + std::to_string(v[static_cast<std::size_t>(k)]) +
                                    ", expected 0 or 1");
        out[k] = v[static_cast<std::size_t>(k)] == 1.0;
    }
}

double readLength(const hdf5::File& h5, const std::string& attribute)
{
    if (!hdf5::hasAttribute(h5, attribute)) return NAN;
    const double v = hdf5::readDoubleAttribute(h5, attribute);
    if (!(v > 0.0) || !std::isfinite(v))
        hdf5::fail(h5.name, "attribute '" + attribute + "' is " + std::to_string(v) + ", expected a positive length");
    return v;
}

} // namespace

void writeCaseAttributes(const hdf5::File& h5, const CaseDescription& c)
{
    const int d = c.dimension;
    hdf5::writeAttribute(h5, "caseFormat", std::int32_t{c.format});
    hdf5::writeAttribute(h5, "hdx", c.hdx);
    hdf5::writeAttribute(h5, "domainMin", std::vector<double>(c.domainMin.begin(), c.domainMin.begin() + d));
    hdf5::writeAttribute(h5, "domainMax", std::vector<double>(c.domainMax.begin(), c.domainMax.begin() + d));
    hdf5::writeAttribute(h5, "periodic", flags(c.periodic.data(), d));
    hdf5::writeAttribute(h5, "wallLayers", std::int32_t{c.wallLayers});
    hdf5::writeAttribute(h5, "wallFaces", flags(c.wallFaces.data(), 2 * d));
    if (std::isfinite(c.tankLength)) hdf5::writeAttribute(h5, "tankLength", c.tankLength);
    if (std::isfinite(c.tankWidth)) hdf5::writeAttribute(h5, "tankWidth", c.tankWidth);
    if (std::isfinite(c.fluidHeight)) hdf5::writeAttribute(h5, "fluidHeight", c.fluidHeight);
}

std::optional<CaseDescription> readCaseAttributes(const hdf5::File& h5, int dimension, double dx)
{
    if (!hdf5::hasAttribute(h5, "caseFormat")) return std::nullopt;
    CaseDescription c;
    const std::int64_t format = hdf5::readIntegerAttribute(h5, "caseFormat");
    if (format != CaseDescription::currentFormat)
        hdf5::fail(h5.name, "attribute 'caseFormat' is " + std::to_string(format) + "; this version of sphFoam reads " +
                                std::to_string(CaseDescription::currentFormat));
    const auto d = static_cast<std::size_t>(dimension);
    c.dimension = dimension;
    c.dx = dx;
    c.hdx = hdf5::readDoubleAttribute(h5, "hdx");
    if (!(c.hdx > 0.0) || !std::isfinite(c.hdx))
        hdf5::fail(h5.name, "attribute 'hdx' is " + std::to_string(c.hdx) + ", expected a positive h/dx");
    const std::vector<double> lo = hdf5::readDoubleArrayAttribute(h5, "domainMin", d);
    const std::vector<double> hi = hdf5::readDoubleArrayAttribute(h5, "domainMax", d);
    for (std::size_t a = 0; a < d; ++a) {
        if (!std::isfinite(lo[a]) || !std::isfinite(hi[a]) || !(hi[a] > lo[a]))
            hdf5::fail(h5.name, "attributes 'domainMin', 'domainMax' give an empty or non-finite domain along " +
                                    std::string(1, "xyz"[a]));
        c.domainMin[a] = lo[a];
        c.domainMax[a] = hi[a];
    }
    readFlags(h5, "periodic", c.periodic.data(), dimension);
    const std::int64_t layers = hdf5::readIntegerAttribute(h5, "wallLayers");
    if (layers < 0 || layers > 1000)
        hdf5::fail(h5.name, "attribute 'wallLayers' is " + std::to_string(layers) + ", expected 0 to 1000");
    c.wallLayers = static_cast<int>(layers);
    readFlags(h5, "wallFaces", c.wallFaces.data(), 2 * dimension);
    c.tankLength = readLength(h5, "tankLength");
    c.tankWidth = readLength(h5, "tankWidth");
    c.fluidHeight = readLength(h5, "fluidHeight");
    return c;
}

} // namespace sph::io
