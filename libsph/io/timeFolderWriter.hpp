// Writing one time folder of a case: <time>/particles.h5, <time>/particles.vtp (unless
// VTK output is off) and the refreshed <case>.pvd listing every written time. The folder is
// filled as .<time>.writing and renamed to <time> when complete (io/stagedFolder.hpp).
#pragma once
#include "case/caseDirectory.hpp"
#include "case/timeFolders.hpp"
#include "core/particleSet.hpp"
#include "parallel/communicator.hpp"
#include "parallel/idOrder.hpp"

#include <filesystem>
#include <string>

namespace sph::io {

template <int D>
void writeTimeFolder(const CaseDirectory& caseDir, const ParticleSet<D>& particles, const StateInfo& info, bool vtk);

// The same from every rank of a parallel run: particles.h5 written by all ranks together, each its
// `block` of the id order (io/particleFile.hpp, writeParticleFileCollective); particles.vtp from
// `all`, every particle on rank 0 (ignored elsewhere; nullptr without VTK output). Rank 0 stages,
// publishes and lists the folder. Collective; an error of any rank is raised on every rank.
template <int D>
void writeTimeFolder(const Communicator& comm, const CaseDirectory& caseDir, const ParticleSet<D>& block,
                     const IdBlock& rows, const ParticleSet<D>* all, const StateInfo& info);

// Rewrites `pvdFile` from the time folders of the case that hold `<name>.vtp` (unchanged: not
// rewritten), each at the time its particles.h5 stores.
void refreshSeries(const CaseDirectory& caseDir, const std::filesystem::path& pvdFile, const std::string& name);

// refreshSeries of the particles: <case>.pvd over <time>/particles.vtp.
void refreshPvd(const CaseDirectory& caseDir);

// The time <folder>/particles.h5 stores; the time of the folder's name when the file cannot be
// read (the tool that reads it reports the damage).
[[nodiscard]] double storedTime(const TimeFolder& folder);

} // namespace sph::io
