// vorticityField: for each selected time folder, the vorticity omega = curl u of the fluid
// particles from the renormalised velocity gradient (walls are neighbours with the ghost velocity
// the solver gave them, sphSchemes wallVelocity noSlip | freeSlip; walls get 0), and the
// enstrophy density 0.5 |omega|^2. Writes
// the datasets `vorticity` (N x 1 in 2D, N x 3 in 3D) and `enstrophy` (N) into <time>/particles.h5
// and rewrites <time>/particles.vtp (unless -noVTK); one summary line per time.
#include "application/postProcessCase.hpp"
#include "case/applicationMain.hpp"
#include "case/commandLine.hpp"
#include "case/timeFolderLock.hpp"
#include "io/particleFile.hpp"
#include "io/timeFolderWriter.hpp"
#include "io/vtkOutput.hpp"
#include "operators/vorticity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace {

namespace fs = std::filesystem;

template <int D> void processTime(const sph::PostProcessCase& pc, const sph::TimeFolder& t, bool vtk, bool& newVtp)
{
    constexpr int c = sph::vorticityComponents<D>;
    const sph::TimeFolderLock lock(t.path);   // another utility on this time finishes first
    const fs::path file = t.path / "particles.h5";
    sph::StateInfo info;
    sph::ParticleSet<D> particles = sph::io::readParticleFile<D>(file, info);
    const sph::SortedParticles<D> sorted = sph::sortForNeighbours<D>(particles, pc, info.dx);

    std::vector<sph::Mat<D>> L;
    sph::VorticityFields<D> fields;
    sph::computeVorticity<D>(sorted.fields(), sorted.set.position, sorted.cells, sorted.kernel, L, fields);

    double maxOmega = 0.0, sumVOmega2 = 0.0;
    for (std::size_t i = 0; i < sorted.set.size(); ++i) {
        if (sorted.set.kind[i] != sph::Kind::fluid) continue;
        const double omega2 = 2.0 * fields.enstrophy[i];
        maxOmega = std::max(maxOmega, std::sqrt(omega2));
        sumVOmega2 += sorted.volume[i] * omega2;
    }

    std::vector<double> vorticity = sorted.toFileOrder(fields.vorticity, c);
    std::vector<double> enstrophy = sorted.toFileOrder(fields.enstrophy, 1);
    sph::io::writeExtraDatasets(
        file, {{"vorticity", vorticity, c, true,
                D == 2 ? "omega_z = du_y/dx - du_x/dy [1/s], renormalised velocity gradient; walls 0"
                       : "omega = curl u [1/s], renormalised velocity gradient; walls 0"},
               {"enstrophy", enstrophy, 1, false,
                "enstrophy density 0.5 |omega|^2 [1/s^2] (its volume integral sum V 0.5 |omega|^2 is the enstrophy); walls 0"}});
    if (vtk) {
        newVtp = newVtp || !fs::exists(t.path / "particles.vtp");
        if constexpr (D == 2) {
            particles.scalarFields["vorticity"] = vorticity;
        } else {
            auto& v = particles.vectorFields["vorticity"];
            v.resize(particles.size());
            for (std::size_t i = 0; i < particles.size(); ++i) v[i] = sph::Vec<3>(vorticity[3 * i], vorticity[3 * i + 1], vorticity[3 * i + 2]);
        }
        particles.scalarFields["enstrophy"] = enstrophy;
        sph::io::writeParticlesVtp<D>(t.path / "particles.vtp", particles, info.time);
    }
    std::printf("Time %s: max |omega| %.6g 1/s, sum V |omega|^2 %.6g m^%d/s^2 (%zu fluid particles)\n", t.name.c_str(),
                maxOmega, sumVOmega2, D, particles.count(sph::Kind::fluid));
    std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
    return sph::guardedMain("vorticityField", [&] {
        sph::CommandLine cl("vorticityField",
                            "Vorticity omega = curl u (2D: omega_z = du_y/dx - du_x/dy; 3D: the vector) of the fluid\n"
                            "particles from the renormalised velocity gradient, and the enstrophy density 0.5 |omega|^2,\n"
                            "written as datasets 'vorticity' and 'enstrophy' into each selected <time>/particles.h5\n"
                            "and <time>/particles.vtp. Wall particles are neighbours with the ghost velocity the\n"
                            "solver's viscous term saw (system/sphSchemes wallVelocity: noSlip -u~, freeSlip the\n"
                            "mirror of u~, u~ the Shepard average of the fluid around) and get 0.\n"
                            "h = hdx dx (hdx from system/sphSchemes).",
                            {.timeSelection = true, .noVTK = true});
        if (!cl.parse(argc, argv)) return 0;
        const sph::PostProcessCase pc = sph::openPostProcessCase(cl);
        bool newVtp = false;
        for (const sph::TimeFolder& t : pc.times) {
            if (pc.dimension == 2) processTime<2>(pc, t, !cl.noVTK(), newVtp);
            else processTime<3>(pc, t, !cl.noVTK(), newVtp);
        }
        if (newVtp) sph::io::refreshPvd(pc.caseDir);
        return 0;
    });
}
