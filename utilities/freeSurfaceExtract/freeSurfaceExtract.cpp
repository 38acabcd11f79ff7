// freeSurfaceExtract: for each selected time folder, the free-surface particles of the Marrone
// 2010 detection (library detectFreeSurface) with their normals, and the free surface itself as
// the 0.5 level set of the SPH colour function C(x) = sum_j W(x - x_j) V_j of the fluid particles,
// contoured on a grid of spacing dx/2 over the fluid's bounding box plus 2h (a polyline in 2D,
// a triangulated surface in 3D). With walls, the wall particles' colour is added (so the surface
// meets the walls) and the contour parts where the walls' colour exceeds the fluid's are removed. Writes <time>/freeSurfaceParticles.vtp, <time>/freeSurface.vtp, the datasets
// freeSurface and normal in <time>/particles.h5 (and particles.vtp unless -noVTK), and the
// series freeSurface.pvd and freeSurfaceParticles.pvd in the case directory.
#include "application/postProcessCase.hpp"
#include "case/applicationMain.hpp"
#include "case/commandLine.hpp"
#include "case/timeFolderLock.hpp"
#include "core/error.hpp"
#include "io/particleFile.hpp"
#include "io/surfaceOutput.hpp"
#include "io/timeFolderWriter.hpp"
#include "io/vtkOutput.hpp"
#include "operators/colourFunction.hpp"
#include "operators/freeSurface.hpp"
#include "operators/renormalisation.hpp"
#include "operators/surfaceMesh.hpp"

#include <cstdio>
#include <filesystem>

namespace {

namespace fs = std::filesystem;

constexpr double colourLevel = 0.5;        // C = 1/2 on a flat surface of a filled half-space
constexpr double gridSpacingOverDx = 0.5;  // contour grid spacing dx/2

template <int D> void processTime(const sph::PostProcessCase& pc, const sph::TimeFolder& t, bool vtk, bool& newVtp)
{
    const sph::TimeFolderLock lock(t.path);   // another utility on this time finishes first
    const fs::path file = t.path / "particles.h5";
    sph::StateInfo info;
    sph::ParticleSet<D> particles = sph::io::readParticleFile<D>(file, info);
    const sph::SortedParticles<D> sorted = sph::sortForNeighbours<D>(particles, pc, info.dx);
    const sph::StageFields<D> f = sorted.fields();

    std::vector<sph::Mat<D>> L;
    sph::computeRenormalisation<D>(f, sorted.set.position, sorted.cells, sorted.kernel, L);
    sph::FreeSurfaceFields<D> detected;
    sph::detectFreeSurface<D>(f, sorted.set.position, sorted.cells, sorted.kernel, L, detected);

    const std::size_t n = sorted.set.size();
    std::vector<double> flagSorted(n), normalSorted(n * D);
    for (std::size_t i = 0; i < n; ++i) {
        flagSorted[i] = detected.surface[i];
        for (int a = 0; a < D; ++a) normalSorted[i * D + static_cast<std::size_t>(a)] = detected.normal[i][a];
    }
    const std::vector<double> flag = sorted.toFileOrder(flagSorted, 1);
    const std::vector<double> normal = sorted.toFileOrder(normalSorted, D);

    // The free-surface particles, in file order, with their normals and ids.
    sph::ParticleSet<D> surface;
    std::vector<sph::Vec<D>>& surfaceNormal = surface.vectorFields["normal"];
    for (std::size_t i = 0; i < particles.size(); ++i) {
        if (flag[i] == 0.0) continue;
        surface.add(particles.position[i], particles.velocity[i], particles.density[i], particles.pressure[i],
                    particles.mass[i], particles.kind[i]);
        surface.id.back() = particles.id[i];
        surfaceNormal.back() = Eigen::Map<const sph::Vec<D>>(&normal[i * D]);
    }

    // The colour contour. With walls, their colour fills in what the fluid lacks along them, so the
    // free surface runs up to the wall; the contour's parts where the walls' colour exceeds the
    // fluid's (the dry inner faces and the outside of the walls) are then removed.
    const double dx = info.dx;
    const bool walls = particles.count(sph::Kind::wall) > 0;
    sph::ScalarGrid<D> grid;
    try {
        grid = sph::gridAroundFluid<D>(f, gridSpacingOverDx * dx, sorted.kernel.support());
    } catch (const sph::Error& e) {
        throw sph::Error(file.string() + " (time " + t.name + "): " + e.what());
    }
    sph::sampleColour<D>(f, sorted.set.position, sorted.cells, sorted.kernel, grid, walls);
    const sph::SurfaceMesh<D> contour = sph::io::contourGrid<D>(grid, colourLevel);
    const sph::SurfaceMesh<D> free = sph::keepCells<D>(contour, [&](const sph::Vec<D>& x) {
        if (!walls) return true;
        const auto colour = [&](sph::Kind k) {
            return sph::colourAt<D>(f, sorted.set.position, sorted.cells, sorted.kernel, x, k);
        };
        return colour(sph::Kind::fluid) >= colour(sph::Kind::wall);
    });

    sph::io::writeParticlesVtp<D>(t.path / "freeSurfaceParticles.vtp", surface, info.time);
    sph::io::writeSurfaceVtp<D>(t.path / "freeSurface.vtp", free, info.time);
    sph::io::writeExtraDatasets(
        file, {{"freeSurface", flag, 1, false, "1: free-surface particle (Marrone et al. 2010 detection), 0: not; walls 0"},
               {"normal", normal, D, false, "outward unit normal n = nu/|nu|, nu = -L sum_j grad W_ij V_j; 0 where undefined"}});
    if (vtk) {
        newVtp = newVtp || !fs::exists(t.path / "particles.vtp");
        particles.scalarFields["freeSurface"] = flag;
        auto& nv = particles.vectorFields["normal"];
        nv.resize(particles.size());
        for (std::size_t i = 0; i < particles.size(); ++i) nv[i] = Eigen::Map<const sph::Vec<D>>(&normal[i * D]);
        sph::io::writeParticlesVtp<D>(t.path / "particles.vtp", particles, info.time);
    }
    std::printf("Time %s: %zu free-surface particles, contour %s %.6g m%s (%.6g before removing the parts on walls)\n", t.name.c_str(),
                surface.size(), D == 2 ? "length" : "area", sph::measure<D>(free), D == 2 ? "" : "^2",
                sph::measure<D>(contour));
    std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
    return sph::guardedMain("freeSurfaceExtract", [&] {
        sph::CommandLine cl(
            "freeSurfaceExtract",
            "Free surface of each selected time: the free-surface particles (Marrone et al. 2010) with their\n"
            "normals as <time>/freeSurfaceParticles.vtp, and the 0.5 contour of the SPH colour function of\n"
            "the fluid (grid spacing dx/2; walls fill in the colour along them, contour parts on the walls\n"
            "removed) as <time>/freeSurface.vtp"
            " (a polyline in 2D, a surface in 3D), with the series freeSurface.pvd and freeSurfaceParticles.pvd.\n"
            "The flags and normals also go into <time>/particles.h5 as datasets freeSurface and normal\n"
            "(and into particles.vtp unless -noVTK). h = hdx dx (hdx from system/sphSchemes).",
            {.timeSelection = true, .noVTK = true});
        if (!cl.parse(argc, argv)) return 0;
        const sph::PostProcessCase pc = sph::openPostProcessCase(cl);
        bool newVtp = false;
        for (const sph::TimeFolder& t : pc.times) {
            if (pc.dimension == 2) processTime<2>(pc, t, !cl.noVTK(), newVtp);
            else processTime<3>(pc, t, !cl.noVTK(), newVtp);
        }
        for (const char* series : {"freeSurface", "freeSurfaceParticles"})
            sph::io::refreshSeries(pc.caseDir, pc.caseDir.root() / (std::string(series) + ".pvd"), series);
        if (newVtp) sph::io::refreshPvd(pc.caseDir);
        return 0;
    });
}
