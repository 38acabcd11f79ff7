// Shared set-up of the post-processing utilities.
#include "application/postProcessCase.hpp"

#include "boundary/wallFill.hpp"
#include "case/overrides.hpp"
#include "case/timeFolders.hpp"
#include "core/error.hpp"
#include "io/particleChecks.hpp"
#include "io/particleFile.hpp"
#include "models/schemeSettings.hpp"
#include "neighbour/caseCells.hpp"

#include <filesystem>
#include <limits>
#include <optional>

namespace sph {

namespace fs = std::filesystem;

namespace {

template <int D> void checkReadable(const fs::path& file)
{
    StateInfo info;
    io::checkStoredValues<D>(io::readParticleFile<D>(file, info), file.string());
    if (!(info.dx > 0.0) || !std::isfinite(info.dx))
        throw Error(file.string() + ": attribute 'dx' is " + std::to_string(info.dx) + ", expected a positive spacing");
}

} // namespace

PostProcessCase openPostProcessCase(const CommandLine& cl)
{
    PostProcessCase pc;
    pc.caseDir = CaseDirectory(cl.caseDir());
    const bool hasSchemes = fs::exists(pc.caseDir.root() / "system/sphSchemes");
    Dictionary schemes = pc.caseDir.readOptional("system/sphSchemes");
    applyOverrides(cl.overrides(), {{"sphSchemes", &schemes, schemeSettingsKeys()}});
    const SchemeSettings schemeSettings = readSchemeSettings(schemes);
    pc.hdx = schemeSettings.hdx;
    pc.wallVelocity = schemeSettings.wallVelocity;
    pc.times = cl.selectedTimes();

    std::optional<CaseDescription> first;
    std::string firstName;
    std::vector<double> storedTimes;   // checked after the geometry: a foreign file is named as such
    for (const TimeFolder& t : pc.times) {
        const fs::path file = t.path / "particles.h5";
        if (!fs::exists(file)) throw Error(file.string() + ": no such file (time folder " + t.name + " has no particles.h5)");
        const io::ParticleFileHeader header = io::readParticleFileHeader(file);
        storedTimes.push_back(header.time);
        const CaseDescription& d = requireCaseDescription(header.description, file.string());
        if (!first) {
            first = d;
            firstName = file.string();
        } else if (const std::string diff = geometryDifference(d, *first); !diff.empty()) {
            throw Error(file.string() + ": not a state of the same case as " + firstName + " (" + diff + ")");
        }
        if (header.dimension == 2) checkReadable<2>(file);
        else checkReadable<3>(file);
    }
    // The set-up in 0/ (when it is not selected) names the case the selected times must belong to.
    const fs::path setUp = pc.caseDir.root() / "0" / "particles.h5";
    if (first && fs::exists(setUp) && firstName != setUp.string()) {
        const io::ParticleFileHeader zero = io::readParticleFileHeader(setUp);
        if (zero.description)
            if (const std::string diff = geometryDifference(*first, *zero.description); !diff.empty())
                throw Error(firstName + ": not a state of the case set up in 0/particles.h5 (" + diff + ")");
    }
    for (std::size_t k = 0; k < pc.times.size(); ++k) checkStoredTime(pc.times[k], storedTimes[k]);
    if (first) {
        pc.description = *first;
        pc.dimension = first->dimension;
        if (!hasSchemes) pc.hdx = first->hdx;
    }
    return pc;
}

template <int D> StageFields<D> SortedParticles<D>::fields() const
{
    return particleStageFields<D>(set, volume, fluidMask, viscousVelocity.data());
}

template <int D>
std::vector<double> SortedParticles<D>::toFileOrder(const std::vector<double>& sorted, int components) const
{
    const auto c = static_cast<std::size_t>(components);
    if (sorted.size() != fileRow.size() * c)
        throw Error("toFileOrder: " + std::to_string(sorted.size()) + " values for " + std::to_string(fileRow.size()) +
                    " particles x " + std::to_string(components));
    std::vector<double> out(sorted.size());
    for (std::size_t k = 0; k < fileRow.size(); ++k)
        for (std::size_t m = 0; m < c; ++m) out[fileRow[k] * c + m] = sorted[k * c + m];
    return out;
}

template <int D> SortedParticles<D> sortForNeighbours(const ParticleSet<D>& particles, const PostProcessCase& pc, double dx)
{
    const double h = pc.hdx * dx;
    const WendlandC2<D> kernel(h);
    for (std::size_t i = 0; i < particles.size(); ++i)
        if (!particles.position[i].allFinite())
            throw Error("particle id " + std::to_string(particles.id[i]) + " has a non-finite position");
    SortedParticles<D> s{particles, {}, {}, {}, {}, kernel, caseCellList<D>(caseBox<D>(pc.description), kernel.support())};
    s.fileRow = sortByCellAndId<D>(s.set, s.cells);
    s.volume.resize(s.set.size());
    s.fluidMask.resize(s.set.size());
    for (std::size_t i = 0; i < s.set.size(); ++i) {
        s.volume[i] = s.set.mass[i] / s.set.density[i];
        s.fluidMask[i] = s.set.kind[i] == Kind::fluid ? 1.0 : 0.0;
    }
    const WallVelocityRule<D> rule(pc.wallVelocity, pc.description.lo<D>(), pc.description.hi<D>());
    s.viscousVelocity = pc.description.walls() ? wallGhostVelocities<D>(s.set, s.cells, kernel, rule) : s.set.velocity;
    return s;
}

template struct SortedParticles<2>;
template struct SortedParticles<3>;
template SortedParticles<2> sortForNeighbours<2>(const ParticleSet<2>&, const PostProcessCase&, double);
template SortedParticles<3> sortForNeighbours<3>(const ParticleSet<3>&, const PostProcessCase&, double);

} // namespace sph
