// VTK output for ParaView: <time>/particles.vtp (one VTK_VERTEX per particle, every field a
// point array, field data TimeValue) and the <case>.pvd series at the case root.
#pragma once
#include "core/particleSet.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sph::io {

// Writes the particles as XML PolyData (binary appended, zlib compressed), atomically
// (temporary name + rename). Points are 3D (z = 0 in 2D); vectors get 3 components.
// Point arrays: velocity, density, pressure, mass, kind, id, and every optional field.
template <int D>
void writeParticlesVtp(const std::filesystem::path& file, const ParticleSet<D>& particles, double time);

struct PvdEntry {
    double time;
    std::string file;   // relative to the .pvd, e.g. "0.05/particles.vtp"
};

// Writes a ParaView collection file listing `entries` (sorted by time), atomically; a file
// that already has exactly this text is left as it is.
void writePvd(const std::filesystem::path& pvdFile, const std::vector<PvdEntry>& entries);

} // namespace sph::io
