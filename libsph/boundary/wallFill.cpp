// Adami wall filling (docs/theory.md "Walls").
#include "boundary/wallFill.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

template <int D>
std::vector<std::size_t> wallsNearFluid(ParticleSet<D>& set, std::vector<Vec<D>>& viscousVelocity,
                                        const CellList<D>& cells, const FluidProperties<D>& fluid)
{
    std::vector<std::size_t> near;
    for (std::size_t w = 0; w < set.size(); ++w) {
        if (set.kind[w] != Kind::wall) continue;
        bool seesFluid = false;
        cells.forEachNeighbour(w, set.position, [&](std::size_t f, const Vec<D>&, double) {
            seesFluid = seesFluid || set.kind[f] == Kind::fluid;
        });
        if (seesFluid) {
            near.push_back(w);
        } else {
            set.pressure[w] = 0.0;
            set.density[w] = fluid.rho0;
            viscousVelocity[w].setZero();
        }
    }
    return near;
}

namespace {

// The kernel-weighted sums over the fluid within the support of wall particle w that the Adami
// filling and the ghost velocity are made of.
template <int D> struct FluidSums {
    double W = 0.0, pW = 0.0;
    Vec<D> rhoRW = Vec<D>::Zero(), uW = Vec<D>::Zero();
};

template <int D>
FluidSums<D> fluidSums(const ParticleSet<D>& set, const CellList<D>& cells, const WendlandC2<D>& kernel, std::size_t w)
{
    const double support2 = kernel.supportSquared();
    return cells.foldNeighbours(w, set.position, FluidSums<D>{},
                                [kind = set.kind.data(), pressure = set.pressure.data(), density = set.density.data(),
                                 velocity = set.velocity.data(), support2,
                                 kernel](FluidSums<D>& s, std::size_t f, const Vec<D>& rwf, double r2) {
                                    if (r2 >= support2 || kind[f] != Kind::fluid) return;
                                    const double W = kernel.value(std::sqrt(r2));
                                    s.W += W;
                                    s.pW += pressure[f] * W;
                                    s.rhoRW += (density[f] * W) * rwf;
                                    s.uW += W * velocity[f];
                                });
}

} // namespace

template <int D>
void fillWalls(ParticleSet<D>& set, std::vector<Vec<D>>& viscousVelocity, const std::vector<std::size_t>& walls,
               const CellList<D>& cells, const WendlandC2<D>& kernel, const FluidProperties<D>& fluid,
               const Vec<D>& gEff, const WallVelocityRule<D>& wallVelocity)
{
    const auto n = static_cast<std::ptrdiff_t>(walls.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        const std::size_t w = walls[static_cast<std::size_t>(k)];
        const FluidSums<D> s = fluidSums(set, cells, kernel, w);
        if (s.W > 0.0) {
            // No tension at walls: a free-surface liquid cannot pull on a wall, and a negative
            // wall pressure would hold particles against (or inside) it.
            const double p = std::max(0.0, (s.pW + gEff.dot(s.rhoRW)) / s.W);
            set.pressure[w] = p;
            set.density[w] = fluid.density(p);
            viscousVelocity[w] = wallVelocity.ghost(set.position[w], s.uW / s.W);
        } else {
            set.pressure[w] = 0.0;
            set.density[w] = fluid.rho0;
            viscousVelocity[w].setZero();
        }
    }
}

template <int D>
std::vector<Vec<D>> wallGhostVelocities(const ParticleSet<D>& set, const CellList<D>& cells, const WendlandC2<D>& kernel,
                                        const WallVelocityRule<D>& wallVelocity)
{
    std::vector<Vec<D>> u = set.velocity;
    for (std::size_t w = 0; w < set.size(); ++w) {
        if (set.kind[w] != Kind::wall) continue;
        const FluidSums<D> s = fluidSums(set, cells, kernel, w);
        u[w] = s.W > 0.0 ? wallVelocity.ghost(set.position[w], s.uW / s.W) : Vec<D>::Zero();
    }
    return u;
}

template std::vector<std::size_t> wallsNearFluid<2>(ParticleSet<2>&, std::vector<Vec<2>>&, const CellList<2>&,
                                                    const FluidProperties<2>&);
template std::vector<std::size_t> wallsNearFluid<3>(ParticleSet<3>&, std::vector<Vec<3>>&, const CellList<3>&,
                                                    const FluidProperties<3>&);
template void fillWalls<2>(ParticleSet<2>&, std::vector<Vec<2>>&, const std::vector<std::size_t>&, const CellList<2>&,
                           const WendlandC2<2>&, const FluidProperties<2>&, const Vec<2>&,
                           const WallVelocityRule<2>&);
template void fillWalls<3>(ParticleSet<3>&, std::vector<Vec<3>>&, const std::vector<std::size_t>&, const CellList<3>&,
                           const WendlandC2<3>&, const FluidProperties<3>&, const Vec<3>&,
                           const WallVelocityRule<3>&);
template std::vector<Vec<2>> wallGhostVelocities<2>(const ParticleSet<2>&, const CellList<2>&, const WendlandC2<2>&,
                                                    const WallVelocityRule<2>&);
template std::vector<Vec<3>> wallGhostVelocities<3>(const ParticleSet<3>&, const CellList<3>&, const WendlandC2<3>&,
                                                    const WallVelocityRule<3>&);

} // namespace sph
