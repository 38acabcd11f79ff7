// HDF5 particle files (<time>/particles.h5), case-format.md: datasets position, velocity,
// density, pressure, mass, kind, id (+ optional fields), root attributes time, step,
// dimension, dx, model, version. Written to a temporary name, then renamed.
#pragma once
#include "core/particleSet.hpp"
#include "parallel/communicator.hpp"
#include "parallel/idOrder.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sph::io {

// Writes `particles` atomically to `file` (via "<file>.tmp" + rename). Optional fields of
// the set (scalarFields, vectorFields) become datasets of the same name.
template <int D>
void writeParticleFile(const std::filesystem::path& file, const ParticleSet<D>& particles, const StateInfo& info);

// The same file from every rank of a parallel run (docs/parallel.md, "Output"): each rank gives its
// block of the global id order (parallel/idOrder.hpp), rows [rows.first, + rows.count) of
// rows.total, the same `info` and the same optional fields on every rank; the datasets are written
// collectively through MPI-IO (a build with SPH_WITH_MPI). Atomic as above: rank 0 names the
// temporary and renames it, after every rank has read its rows back. Collective; an error of any
// rank is raised on every rank.
template <int D>
void writeParticleFileCollective(const Communicator& comm, const std::filesystem::path& file,
                                 const ParticleSet<D>& block, const IdBlock& rows, const StateInfo& info);

// Reads the `dimension` attribute; throws sph::Error naming the file when it is not a
// particle file (missing, truncated, not HDF5, no dimension attribute).
[[nodiscard]] int readParticleFileDimension(const std::filesystem::path& file);

// The root attributes and the particle count (the rows of 'position'; no dataset is read):
// dimension, time, dx and the case description.
struct ParticleFileHeader {
    int dimension = 2;
    double time = 0.0;
    double dx = 0.0;
    std::uint64_t particles = 0;
    std::optional<CaseDescription> description;
};
[[nodiscard]] ParticleFileHeader readParticleFileHeader(const std::filesystem::path& file);

// Reads a particle file; checks the dimension equals D and every required dataset exists
// with N rows (N x D for vectors). Optional datasets present are loaded into the optional
// field maps (N rows: scalar; N x D: vector). Throws sph::Error naming file and dataset.
template <int D>
[[nodiscard]] ParticleSet<D> readParticleFile(const std::filesystem::path& file, StateInfo& info);

// Rows [first, first + count) of a particle file (a rank's share of a parallel run's start), with
// the attributes and the checks of readParticleFile (the shapes are the whole file's).
template <int D>
[[nodiscard]] ParticleSet<D> readParticleFileRows(const std::filesystem::path& file, StateInfo& info,
                                                  std::uint64_t first, std::uint64_t count);

// Adds or replaces one optional dataset (utilities use this: they never touch the solver's
// required datasets). `values` has N*components entries, row-major. Atomic as above.
void writeExtraDataset(const std::filesystem::path& file, const std::string& name,
                       const std::vector<double>& values, int components);

// Several optional datasets in one atomic rewrite (utilities writing fields that belong
// together, e.g. vorticity and enstrophy). `column` writes a scalar as N x 1 instead of N;
// a non-empty `description` becomes the dataset's string attribute "description".
struct ExtraDataset {
    std::string name;
    std::vector<double> values;   // N * components, row-major
    int components = 1;
    bool column = false;
    std::string description;
};
void writeExtraDatasets(const std::filesystem::path& file, const std::vector<ExtraDataset>& datasets);

// Adds (or replaces) the case description of an existing particle file, copy-on-write as above
// (caseSetup -upgrade: folders written before time folders described their case).
void writeCaseDescription(const std::filesystem::path& file, const CaseDescription& description);

// Names of all datasets in the file (sorted).
[[nodiscard]] std::vector<std::string> listDatasets(const std::filesystem::path& file);

} // namespace sph::io
