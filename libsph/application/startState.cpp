// The start of a run (startState.hpp).
#include "application/startState.hpp"

#include "case/timeMatch.hpp"
#include "case/timeName.hpp"
#include "core/error.hpp"
#include "io/particleChecks.hpp"
#include "io/particleFile.hpp"
#include "io/timeFolderWriter.hpp"
#include "parallel/idOrder.hpp"
#include "parallel/rankErrors.hpp"
#include "setup/initialState.hpp"

#include <cstdio>

namespace sph {

namespace fs = std::filesystem;

TimeFolder startFolder(const CaseDirectory& caseDir, const ControlSettings& control)
{
    const std::vector<TimeFolder> folders = listTimeFolders(caseDir.root());
    if (folders.empty())
        throw Error("no time folder with particles.h5 in case '" + caseDir.root().string() + "'; run caseSetup first");
    const TimeFolder* start = control.startFrom == "latestTime" ? &folders.back() : nullptr;
    for (const TimeFolder& f : folders)
        if (!start && sameTime(f.time, control.startTime)) start = &f;
    if (!start)
        throw Error("system/controlDict: startTime " + timeName(control.startTime) + " has no time folder with particles.h5");
    // Every other folder stores the time its name says, so the run's .pvd and a later restart see
    // the states at their times (startDimension checks the start folder; a damaged file is reported
    // by whatever reads it, not here).
    for (const TimeFolder& f : folders)
        if (&f != start) checkStoredTime(f, io::storedTime(f));
    const fs::path file = start->path / "particles.h5";
    if (!fs::exists(file))
        throw Error(file.string() + ": no such file: time folder " + start->name +
                    " is incomplete (sphFoam does not write such folders); remove it, or run caseSetup if it is 0");
    return *start;
}

int startDimension(const CaseDirectory& caseDir, const TimeFolder& start)
{
    const fs::path file = start.path / "particles.h5";
    const io::ParticleFileHeader header = io::readParticleFileHeader(file);
    const CaseDescription& description = requireCaseDescription(header.description, start.name + "/particles.h5");
    const fs::path setUp = caseDir.root() / "0" / "particles.h5";
    if (start.name != "0" && fs::exists(setUp)) {
        const io::ParticleFileHeader zero = io::readParticleFileHeader(setUp);
        const CaseDescription& original = requireCaseDescription(zero.description, "0/particles.h5");
        if (const std::string d = geometryDifference(description, original); !d.empty())
            throw Error(start.name + "/particles.h5 is not a state of the case set up in 0/particles.h5 (" + d +
                        "); remove the folder, or rerun caseSetup");
    }
    checkStoredTime(start, header.time);
    return header.dimension;
}

void refuseOversizedStart(const TimeFolder& start, double hdx, const Communicator& comm)
{
    const io::ParticleFileHeader header = io::readParticleFileHeader(start.path / "particles.h5");
    const double particles = static_cast<double>(header.particles) * comm.ranksOnThisNode() / comm.size();
    const double needed = particles * runBytesPerParticle(header.dimension, hdx);
    const double available = availableMemoryBytes();
    if (needed <= available) return;
    constexpr double GiB = 1024.0 * 1024.0 * 1024.0;
    char share[120] = "";
    if (comm.parallel())
        std::snprintf(share, sizeof share, " (the share of the %d of %d ranks on this machine)", comm.ranksOnThisNode(),
                      comm.size());
    char text[600];
    std::snprintf(text, sizeof text,
                  "%s/particles.h5: %.0f particles%s need about %.3g GiB to run (h/dx %g), more than the %.3g GiB this "
                  "process may take (MemAvailable in /proc/meminfo, or ulimit -v when lower); a coarser dx "
                  "(caseSetup), a larger machine or more of them (mpirun)",
                  start.name.c_str(), particles, share, needed / GiB, hdx, available / GiB);
    throw Error(text);
}

template <int D> StartState<D> readStartState(const TimeFolder& start, const Communicator& comm)
{
    StartState<D> s;
    const fs::path file = start.path / "particles.h5";
    const std::string name = start.name + "/particles.h5";
    if (!comm.parallel()) {
        s.particles = io::readParticleFile<D>(file, s.info);
        io::checkStoredValues<D>(s.particles, name);
    } else {
        onEveryRank(comm, [&] {
            const std::uint64_t n = io::readParticleFileHeader(file).particles;
            const auto r = std::uint64_t(comm.rank()), p = std::uint64_t(comm.size());
            const std::uint64_t first = n * r / p;
            s.particles = io::readParticleFileRows<D>(file, s.info, first, n * (r + 1) / p - first);
            io::checkStoredValues<D>(s.particles, name, first);
        });
        if (const std::int64_t twice = sharedId(comm, s.particles.id); twice >= 0)
            throw Error(name + ": dataset 'id' holds " + std::to_string(twice) + " twice");
    }
    s.description = requireCaseDescription(s.info.description, name);
    return s;
}

template StartState<2> readStartState<2>(const TimeFolder&, const Communicator&);
template StartState<3> readStartState<3>(const TimeFolder&, const Communicator&);

} // namespace sph
