// Time-folder output (case-format.md, "Layout").
#include "io/timeFolderWriter.hpp"

#include "case/timeFolders.hpp"
#include "case/timeName.hpp"
#include "core/error.hpp"
#include "io/particleFile.hpp"
#include "io/stagedFolder.hpp"
#include "io/vtkOutput.hpp"
#include "parallel/rankErrors.hpp"

namespace sph::io {

namespace fs = std::filesystem;

template <int D>
void writeTimeFolder(const CaseDirectory& caseDir, const ParticleSet<D>& particles, const StateInfo& info, bool vtk)
{
    const fs::path folder = caseDir.timeFolder(info.time);
    const fs::path staging = beginStagedFolder(folder);
    try {
        if (vtk) writeParticlesVtp<D>(staging / "particles.vtp", particles, info.time);
        writeParticleFile<D>(staging / "particles.h5", particles, info);
        publishStagedFolder(staging, folder);
    } catch (...) {
        std::error_code ignored;
        fs::remove_all(staging, ignored);
        throw;
    }
    // After the folder: the .pvd never names a time that is not complete on disk.
    if (vtk) refreshPvd(caseDir);
}

template <int D>
void writeTimeFolder(const Communicator& comm, const CaseDirectory& caseDir, const ParticleSet<D>& block,
                     const IdBlock& rows, const ParticleSet<D>* all, const StateInfo& info)
{
    const fs::path folder = caseDir.timeFolder(info.time);
    const fs::path staging = stagingFolder(folder);
    onFirstRank(comm, [&] { static_cast<void>(beginStagedFolder(folder)); });   // makes `staging`
    try {
        onFirstRank(comm, [&] {
            if (all) writeParticlesVtp<D>(staging / "particles.vtp", *all, info.time);
        });
        writeParticleFileCollective<D>(comm, staging / "particles.h5", block, rows, info);
        onFirstRank(comm, [&] { publishStagedFolder(staging, folder); });
    } catch (...) {
        if (comm.rank() == 0) {
            std::error_code ignored;
            fs::remove_all(staging, ignored);
        }
        throw;
    }
    onFirstRank(comm, [&] {
        if (all) refreshPvd(caseDir);
    });
}

double storedTime(const TimeFolder& folder)
{
    try {
        return readParticleFileHeader(folder.path / "particles.h5").time;
    } catch (const Error&) {
        return folder.time;
    }
}

void refreshSeries(const CaseDirectory& caseDir, const fs::path& pvdFile, const std::string& name)
{
    const std::string vtp = name + ".vtp";
    std::vector<PvdEntry> entries;
    for (const TimeFolder& f : listTimeFolders(caseDir.root()))
        if (fs::exists(f.path / vtp)) entries.push_back({storedTime(f), f.name + "/" + vtp});
    writePvd(pvdFile, entries);
}

void refreshPvd(const CaseDirectory& caseDir) { refreshSeries(caseDir, caseDir.pvdFile(), "particles"); }

template void writeTimeFolder<2>(const CaseDirectory&, const ParticleSet<2>&, const StateInfo&, bool);
template void writeTimeFolder<3>(const CaseDirectory&, const ParticleSet<3>&, const StateInfo&, bool);
template void writeTimeFolder<2>(const Communicator&, const CaseDirectory&, const ParticleSet<2>&, const IdBlock&,
                                 const ParticleSet<2>*, const StateInfo&);
template void writeTimeFolder<3>(const Communicator&, const CaseDirectory&, const ParticleSet<3>&, const IdBlock&,
                                 const ParticleSet<3>*, const StateInfo&);

} // namespace sph::io
