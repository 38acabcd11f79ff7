// Shared set-up of the post-processing utilities.
#include "application/postProcessCase.hpp"

#include "boundary/wallFill.hpp"
#include "case/overrides.hpp"
#include "core/error.hpp"
#include "io/particleFile.hpp"
#include "models/schemeSettings.hpp"
#include "neighbour/reorder.hpp"
#include "setup/setupSettings.hpp"

#include <filesystem>
#include <limits>

namespace sph {

namespace fs = std::filesystem;

namespace {

template <int D> void readDomain(const Dictionary& setupDict, PostProcessCase& pc)
{
    const SetupSettings<D> s = readSetupSettings<D>(setupDict);
    for (int a = 0; a < D; ++a) {
        pc.periodic[a] = s.periodic[a];
        pc.domainMin[a] = s.domainMin[a];
        pc.domainMax[a] = s.domainMax[a];
    }
    pc.walls = s.walls;
}

template <int D> void checkReadable(const fs::path& file)
{
    StateInfo info;
    (void)io::readParticleFile<D>(file, info);
    if (!(info.dx > 0.0) || !std::isfinite(info.dx))
        throw Error(file.string() + ": attribute 'dx' is " + std::to_string(info.dx) + ", expected a positive spacing");
}

} // namespace

PostProcessCase openPostProcessCase(const CommandLine& cl)
{
    PostProcessCase pc;
    pc.caseDir = CaseDirectory(cl.caseDir());
    Dictionary schemes = pc.caseDir.readOptional("system/sphSchemes");
    Dictionary setup = pc.caseDir.readOptional("system/caseSetupDict");
    applyOverrides(cl.overrides(), {{"sphSchemes", &schemes, schemeSettingsKeys()},
                                    {"caseSetupDict", &setup, setupSettingsKeys()}});
    const SchemeSettings schemeSettings = readSchemeSettings(schemes);
    pc.hdx = schemeSettings.hdx;
    pc.wallVelocity = schemeSettings.wallVelocity;
    pc.times = cl.selectedTimes();

    bool first = true;
    for (const TimeFolder& t : pc.times) {
        const fs::path file = t.path / "particles.h5";
        if (!fs::exists(file)) throw Error(file.string() + ": no such file (time folder " + t.name + " has no particles.h5)");
        const int d = io::readParticleFileDimension(file);
        if (first) pc.dimension = d;
        else if (d != pc.dimension)
            throw Error(file.string() + ": particle file of dimension " + std::to_string(d) + ", the first selected time has " +
                        std::to_string(pc.dimension));
        first = false;
        if (d == 2) checkReadable<2>(file);
        else checkReadable<3>(file);
    }
    if (fs::exists(pc.caseDir.root() / "system/caseSetupDict")) {
        if (readSetupDimension(setup) != pc.dimension)
            throw Error((pc.times.front().path / "particles.h5").string() + ": particle file of dimension " +
                        std::to_string(pc.dimension) + ", but system/caseSetupDict says dimension " +
                        std::to_string(readSetupDimension(setup)));
        if (pc.dimension == 2) readDomain<2>(setup, pc);
        else readDomain<3>(setup, pc);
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
    Vec<D> lo = Vec<D>::Zero(), hi = Vec<D>::Zero();
    if (particles.size() > 0) {
        lo = particles.position.front();
        hi = lo;
    }
    for (const Vec<D>& r : particles.position) {
        if (!r.allFinite()) throw Error("a particle has a non-finite position");
        lo = lo.cwiseMin(r);
        hi = hi.cwiseMax(r);
    }
    std::array<bool, D> periodic{};
    for (int a = 0; a < D; ++a) {
        if (!pc.periodic[a]) continue;
        periodic[a] = true;
        lo[a] = pc.domainMin[a];
        hi[a] = pc.domainMax[a];
    }
    SortedParticles<D> s{particles, {}, {}, {}, {}, kernel, CellList<D>(lo, hi, kernel.support(), periodic)};
    s.cells.wrap(s.set.position);
    s.cells.build(s.set.position);
    s.fileRow = s.cells.permutation();
    reorder(s.set, s.fileRow);
    s.volume.resize(s.set.size());
    s.fluidMask.resize(s.set.size());
    for (std::size_t i = 0; i < s.set.size(); ++i) {
        s.volume[i] = s.set.mass[i] / s.set.density[i];
        s.fluidMask[i] = s.set.kind[i] == Kind::fluid ? 1.0 : 0.0;
    }
    Vec<D> faceLo, faceHi;
    for (int a = 0; a < D; ++a) {
        faceLo[a] = pc.domainMin[a];
        faceHi[a] = pc.domainMax[a];
    }
    const WallVelocityRule<D> rule(pc.wallVelocity, faceLo, faceHi);
    s.viscousVelocity = pc.walls ? wallGhostVelocities<D>(s.set, s.cells, kernel, rule) : s.set.velocity;
    return s;
}

template struct SortedParticles<2>;
template struct SortedParticles<3>;
template SortedParticles<2> sortForNeighbours<2>(const ParticleSet<2>&, const PostProcessCase&, double);
template SortedParticles<3> sortForNeighbours<3>(const ParticleSet<3>&, const PostProcessCase&, double);

} // namespace sph
