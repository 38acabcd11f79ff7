// Consistency checks of a ParticleSet before it is written (HDF5 or VTK).
#include "io/particleChecks.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>

namespace sph::io {

namespace {

void checkSize(std::size_t size, std::size_t n, const std::string& field, const std::string& file)
{
    if (size != n)
        throw Error(file + ": field '" + field + "' has " + std::to_string(size) + " entries, expected " +
                    std::to_string(n) + " (one per particle)");
}

} // namespace

bool isRequiredDataset(std::string_view name)
{
    return std::find(requiredDatasets.begin(), requiredDatasets.end(), name) != requiredDatasets.end();
}

void checkOptionalFieldName(const std::string& name, const std::string& file)
{
    if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos)
        throw Error(file + ": invalid field name '" + name + "'");
    if (isRequiredDataset(name))
        throw Error(file + ": '" + name + "' is a required dataset, not an optional field");
}

template <int D> void checkParticleSet(const ParticleSet<D>& particles, const std::string& file)
{
    const std::size_t n = particles.size();
    checkSize(particles.velocity.size(), n, "velocity", file);
    checkSize(particles.density.size(), n, "density", file);
    checkSize(particles.pressure.size(), n, "pressure", file);
    checkSize(particles.mass.size(), n, "mass", file);
    checkSize(particles.kind.size(), n, "kind", file);
    checkSize(particles.id.size(), n, "id", file);
    for (const auto& [name, values] : particles.scalarFields) {
        checkOptionalFieldName(name, file);
        checkSize(values.size(), n, name, file);
    }
    for (const auto& [name, values] : particles.vectorFields) {
        checkOptionalFieldName(name, file);
        checkSize(values.size(), n, name, file);
        if (particles.scalarFields.count(name) != 0)
            throw Error(file + ": field '" + name + "' is both a scalar and a vector field");
    }
}

template <int D> void checkStoredValues(const ParticleSet<D>& p, const std::string& file, std::size_t firstRow)
{
    auto fail = [&](const std::string& dataset, std::size_t row, const std::string& what) {
        throw Error(file + ": dataset '" + dataset + "' row " + std::to_string(firstRow + row) + " (particle id " +
                    std::to_string(p.id[row]) + ") " + what);
    };
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!p.position[i].allFinite()) fail("position", i, "is not finite");
        if (!p.velocity[i].allFinite()) fail("velocity", i, "is not finite");
        if (!std::isfinite(p.pressure[i])) fail("pressure", i, "is not finite");
        if (!(p.density[i] > 0.0) || !std::isfinite(p.density[i]))
            fail("density", i, "is " + std::to_string(p.density[i]) + ", expected a positive density");
        if (!(p.mass[i] > 0.0) || !std::isfinite(p.mass[i]))
            fail("mass", i, "is " + std::to_string(p.mass[i]) + ", expected a positive mass");
    }
    std::vector<std::size_t> order(p.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&p](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
    for (std::size_t k = 1; k < order.size(); ++k)
        if (p.id[order[k]] == p.id[order[k - 1]])
            throw Error(file + ": dataset 'id' holds " + std::to_string(p.id[order[k]]) + " twice (rows " +
                        std::to_string(firstRow + std::min(order[k], order[k - 1])) + " and " +
                        std::to_string(firstRow + std::max(order[k], order[k - 1])) + ")");
}

template void checkStoredValues<2>(const ParticleSet<2>&, const std::string&, std::size_t);
template void checkStoredValues<3>(const ParticleSet<3>&, const std::string&, std::size_t);
template void checkParticleSet<2>(const ParticleSet<2>&, const std::string&);
template void checkParticleSet<3>(const ParticleSet<3>&, const std::string&);

} // namespace sph::io
