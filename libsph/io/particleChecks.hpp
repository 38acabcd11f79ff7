// Consistency checks shared by the particle writers: every field has one entry per
// particle, optional field names are usable as dataset/array names and not required ones.
#pragma once
#include "core/particleSet.hpp"

#include <array>
#include <string>
#include <string_view>

namespace sph::io {

// The datasets every particle file has (case-format.md, "HDF5 particle file").
inline constexpr std::array<std::string_view, 7> requiredDatasets{"position", "density", "pressure", "mass",
                                                                  "velocity", "kind",    "id"};

[[nodiscard]] bool isRequiredDataset(std::string_view name);

// Throws "<file>: invalid field name '<name>'" (empty, '/', "." or ".."), or "... is a required
// dataset" when `name` is one of requiredDatasets.
void checkOptionalFieldName(const std::string& name, const std::string& file);

// Throws "<file>: field 'x' has M entries, expected N" for the first inconsistent field.
template <int D> void checkParticleSet(const ParticleSet<D>& particles, const std::string& file);

// The values no state of the toolkit holds: a non-finite position, velocity, density, pressure
// or mass, a mass or density <= 0, one id twice. Throws "<file>: dataset 'mass' row 17 (particle
// id 17) is -1, expected a positive mass". The solver and the utilities call it on every state they
// read (the file readers do not: they give back whatever bits a file holds). `particles` are the
// file's rows from `firstRow` on (a rank's share: the rows named are the file's).
template <int D>
void checkStoredValues(const ParticleSet<D>& particles, const std::string& file, std::size_t firstRow = 0);

} // namespace sph::io
