// Shared test scaffolding for particle scenes: jittered lattice blocks, volumes, fluid mask, StageFields.
#pragma once
#include "core/particleSet.hpp"
#include "core/vec.hpp"
#include "stage/stageFields.hpp"

#include <cmath>
#include <random>
#include <vector>

namespace sphTest {

// Adds n^D fluid particles (rho 1000, p 0, u 0, m = rho dx^D) on the lattice (k + 1/2) dx of
// [0, n dx]^D, axis 0 fastest. With jitter > 0 each is displaced by a random vector of length
// <= jitter dx drawn in the unit ball by rejection from std::mt19937(seed).
template <int D>
void addLatticeBlock(sph::ParticleSet<D>& set, int n, double dx, double jitter, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    const double rho = 1000.0, mass = rho * std::pow(dx, D);
    int total = 1;
    for (int a = 0; a < D; ++a)
        total *= n;
    for (int k = 0; k < total; ++k) {
        sph::Vec<D> r;
        int rest = k;
        for (int a = 0; a < D; ++a) {
            r[a] = (rest % n + 0.5) * dx;
            rest /= n;
        }
        if (jitter > 0.0) {
            sph::Vec<D> d;
            do {
                for (int a = 0; a < D; ++a)
                    d[a] = uniform(rng);
            } while (d.norm() > 1.0);
            r += jitter * dx * d;
        }
        set.add(r, sph::Vec<D>::Zero(), rho, 0.0, mass, sph::Kind::fluid);
    }
}

// V_i = m_i / rho_i and the fluid mask (1 fluid, 0 wall) from the current densities and kinds.
template <int D>
void fillVolumeAndMask(const sph::ParticleSet<D>& set, std::vector<double>& volume, std::vector<double>& mask)
{
    volume.resize(set.size());
    mask.resize(set.size());
    for (std::size_t i = 0; i < set.size(); ++i) {
        volume[i] = set.mass[i] / set.density[i];
        mask[i] = set.kind[i] == sph::Kind::fluid ? 1.0 : 0.0;
    }
}

// The stage arrays the solver hands to the pre-passes and terms (fluidSolver.cpp, evaluate()):
// viscousVelocity = velocity, no optional fields set.
template <int D>
[[nodiscard]] sph::StageFields<D> stageFields(const sph::ParticleSet<D>& set,
                                              const std::vector<double>& volume,
                                              const std::vector<double>& mask)
{
    return sph::particleStageFields<D>(set, volume, mask);
}

} // namespace sphTest
