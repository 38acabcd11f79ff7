// The case description as root attributes of a particle file (case-format.md, "The case
// description"): caseFormat, hdx, domainMin, domainMax, periodic, wallLayers, wallFaces, and
// tankLength, tankWidth, fluidHeight where the set-up gives them.
#pragma once
#include "core/caseDescription.hpp"
#include "io/hdf5Access.hpp"

#include <optional>

namespace sph::io {

void writeCaseAttributes(const hdf5::File& h5, const CaseDescription& description);

// Absent (no caseFormat attribute): nullopt. Present: every attribute checked (shape, range),
// each failure an sph::Error naming the file and the attribute.
[[nodiscard]] std::optional<CaseDescription> readCaseAttributes(const hdf5::File& h5, int dimension, double dx);

} // namespace sph::io
