// What the post-processing utilities (vorticityField, freeSurfaceExtract) share: the selected
// time folders, each particles.h5 checked complete before anything is written, the case they
// describe (domain, periodic axes, walls: core/caseDescription.hpp), h / dx from system/sphSchemes
// (the folders' own when the case has none), and a time's particles sorted as the solver sorts
// them (neighbour/caseCells.hpp) with the stage arrays the operators read (walls with the
// solver's ghost velocity).
#pragma once
#include "boundary/wallVelocity.hpp"
#include "case/caseDirectory.hpp"
#include "case/commandLine.hpp"
#include "case/timeFolders.hpp"
#include "core/caseDescription.hpp"
#include "core/particleSet.hpp"
#include "kernel/wendlandC2.hpp"
#include "neighbour/cellList.hpp"
#include "stage/stageFields.hpp"

#include <array>
#include <vector>

namespace sph {

struct PostProcessCase {
    CaseDirectory caseDir{"."};
    std::vector<TimeFolder> times;   // selected by -time / -latestTime, all by default
    int dimension = 2;
    double hdx = 2.0;                // system/sphSchemes after -set; the folders' without sphSchemes
    CaseDescription description;     // of the first selected time (every other one the same case)
    WallVelocitySetting wallVelocity;   // system/sphSchemes, after -set
};

// Reads the settings and checks every selected <time>/particles.h5 reads completely (all
// datasets, one dimension across times): a missing or damaged file is an sph::Error naming it,
// thrown before any time folder is modified.
[[nodiscard]] PostProcessCase openPostProcessCase(const CommandLine& cl);

// A time's particles sorted by cell for the neighbour passes, and the way back to file order.
template <int D> struct SortedParticles {
    ParticleSet<D> set;                 // cell-sorted copy
    std::vector<std::size_t> fileRow;   // fileRow[k]: row in the file of sorted particle k
    std::vector<double> volume;         // m / rho
    std::vector<double> fluidMask;      // 1 fluid, 0 wall
    // Fluid: the stored velocity; walls: the ghost velocity the solver's viscous term and velocity
    // gradient saw (the case's wall velocity rule on the Shepard average of the fluid around).
    std::vector<Vec<D>> viscousVelocity;
    WendlandC2<D> kernel;
    CellList<D> cells;

    // Stage arrays over `set`, with the walls' ghost velocity as the viscous velocity.
    [[nodiscard]] StageFields<D> fields() const;
    // `sorted` holds `components` values per sorted particle; returns them in file order.
    [[nodiscard]] std::vector<double> toFileOrder(const std::vector<double>& sorted, int components) const;
};

// h = hdx * dx; the cell list and the order are the solver's. The wall ghost velocities are
// rebuilt as the solver builds them (boundary/wallFill.hpp).
template <int D>
[[nodiscard]] SortedParticles<D> sortForNeighbours(const ParticleSet<D>& particles, const PostProcessCase& pc,
                                                   double dx);

} // namespace sph
