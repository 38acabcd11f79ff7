// Test helpers for the free-surface detection: a particle scene (fluid and wall particles) sorted by cell,
// with the renormalisation pre-pass and detectFreeSurface run as the solver would; 2D lattice shapes.
#pragma once
#include "kernel/wendlandC2.hpp"
#include "latticeScene.hpp"
#include "neighbour/cellList.hpp"
#include "neighbour/reorder.hpp"
#include "operators/freeSurface.hpp"
#include "operators/renormalisation.hpp"
#include "stage/stageFields.hpp"

#include <array>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace sphTest {

using sph::Kind;
using sph::Vec;

template <int D> struct Scene {
    double dx, h;
    sph::WendlandC2<D> kernel;
    sph::ParticleSet<D> set;
    std::vector<double> volume, mask;
    sph::StageFields<D> stage;
    std::vector<sph::Mat<D>> L;
    sph::FreeSurfaceFields<D> fs;

    Scene(double spacing, double hdx) : dx(spacing), h(hdx * spacing), kernel(hdx * spacing) {}

    void add(const Vec<D>& r, Kind k = Kind::fluid)
    {
        const double rho = 1000.0;
        set.add(r, Vec<D>::Zero(), rho, 0.0, rho * std::pow(dx, D), k);
    }

    // Lattice nodes (i + 1/2) dx, i in [lo, hi) per axis (the caseSetup lattice), as `kind`.
    void addBlock(const std::array<int, D>& lo, const std::array<int, D>& hi, Kind k = Kind::fluid)
    {
        std::array<int, D> i = lo;
        while (true) {
            Vec<D> r;
            for (int a = 0; a < D; ++a)
                r[a] = (i[a] + 0.5) * dx;
            add(r, k);
            int a = 0;
            for (; a < D; ++a) {
                if (++i[a] < hi[a]) break;
                i[a] = lo[a];
            }
            if (a == D) return;
        }
    }

    // Random displacement of every fluid particle by at most `jitter` dx (fixed seed).
    void perturb(double jitter, unsigned seed)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> uniform(-1.0, 1.0);
        for (std::size_t i = 0; i < set.size(); ++i) {
            if (set.kind[i] != Kind::fluid) continue;
            Vec<D> d;
            do {
                for (int a = 0; a < D; ++a)
                    d[a] = uniform(rng);
            } while (d.norm() > 1.0);
            set.position[i] += jitter * dx * d;
        }
    }

    // Sorts by cell, fills the stage arrays, L (computeRenormalisation) and the detection.
    void run()
    {
        Vec<D> lo = set.position.front();
        Vec<D> hi = lo;
        for (const Vec<D>& r : set.position) {
            lo = lo.cwiseMin(r);
            hi = hi.cwiseMax(r);
        }
        sph::CellList<D> cells(lo, hi, kernel.support());
        sph::sortByCell(cells, set);
        fillVolumeAndMask(set, volume, mask);
        stage = stageFields(set, volume, mask);
        sph::StageFields<D>& f = stage;
        sph::computeRenormalisation(f, set.position, cells, kernel, L);
        f.renormalisation = L.data();
        sph::detectFreeSurface(f, set.position, cells, kernel, L, fs);
    }

    // Lattice index of particle i along axis a (nearest node (k + 1/2) dx).
    [[nodiscard]] int index(std::size_t i, int a) const
    {
        return int(std::lround(set.position[i][a] / dx - 0.5));
    }

    [[nodiscard]] std::size_t flagged() const
    {
        std::size_t n = 0;
        for (auto s : fs.surface)
            n += s;
        return n;
    }

    // Brute force over all particles: Gamma_i and "a surface particle within 2h".
    [[nodiscard]] double bruteGamma(std::size_t i) const
    {
        double g = 0.0;
        for (std::size_t j = 0; j < set.size(); ++j) {
            const double r2 = (set.position[i] - set.position[j]).squaredNorm();
            if (r2 < kernel.supportSquared()) g += kernel.value(std::sqrt(r2)) * volume[j];
        }
        return g;
    }
    [[nodiscard]] bool bruteNearSurface(std::size_t i) const
    {
        for (std::size_t j = 0; j < set.size(); ++j) {
            if (fs.surface[j] && (set.position[i] - set.position[j]).squaredNorm() < kernel.supportSquared())
                return true;
        }
        return false;
    }

    // Every fluid particle's band/inner flags and Gamma agree with their definitions (section 6
    // step 4); walls carry no flag. Returns the number of mismatches.
    [[nodiscard]] int checkBandAndInner() const
    {
        int bad = 0;
        for (std::size_t i = 0; i < set.size(); ++i) {
            if (set.kind[i] != Kind::fluid) {
                bad += fs.surface[i] || fs.band[i] || fs.inner[i] || fs.lambda[i] != 1.0;
                continue;
            }
            const double g = bruteGamma(i);
            bad += std::abs(fs.gamma[i] - g) > 1e-12 * g;
            const bool band = !fs.surface[i] && bruteNearSurface(i);
            const bool inner = !fs.surface[i] && !band && g >= sph::freeSurfaceInnerGamma;
            bad += (fs.band[i] != 0) != band || (fs.inner[i] != 0) != inner;
        }
        return bad;
    }
};

// Lattice nodes (i + 1/2) dx inside a shape, as caseSetup fills it. The outermost shell: nodes
// missing at least one of their 2D nearest lattice neighbours.
struct LatticeShape {
    Scene<2> scene{0.01, 2.0};
    std::set<std::pair<int, int>> nodes;
    int shell = 0, shellFound = 0, flagged = 0, flaggedOffShell = 0;

    template <class Inside> explicit LatticeShape(Inside&& inside)
    {
        for (int i = -45; i < 45; ++i) {
            for (int j = -45; j < 45; ++j) {
                const Vec<2> r((i + 0.5) * scene.dx, (j + 0.5) * scene.dx);
                if (!inside(r)) continue;
                scene.add(r);
                nodes.insert({i, j});
            }
        }
        scene.run();
        for (std::size_t k = 0; k < scene.set.size(); ++k) {
            const bool fs = scene.fs.surface[k] != 0;
            const bool outer = onShell(k);
            shell += outer;
            shellFound += outer && fs;
            flagged += fs;
            flaggedOffShell += fs && !outer;
        }
    }

    [[nodiscard]] bool onShell(std::size_t k) const
    {
        const int i = scene.index(k, 0), j = scene.index(k, 1);
        return !nodes.count({i + 1, j}) || !nodes.count({i - 1, j}) || !nodes.count({i, j + 1}) ||
               !nodes.count({i, j - 1});
    }
};

} // namespace sphTest
