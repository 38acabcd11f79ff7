// The renormalisation pre-pass (docs/theory.md "The equations as composed terms"): L_i = M_i^{-1} and the renormalised gradient
// on perturbed 2D/3D lattice blocks, interior and truncated support, the determinant floor, walls.
#include "kernel/wendlandC2.hpp"
#include "latticeScene.hpp"
#include "neighbour/cellList.hpp"
#include "neighbour/reorder.hpp"
#include "operators/renormalisation.hpp"
#include "stage/stageFields.hpp"

#include <Eigen/LU>
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using sph::Kind;
using sph::Mat;
using sph::Vec;

namespace {

// A block of n^D particles on a lattice of spacing dx filling [0, n dx]^D, each displaced by a
// random vector of length <= jitter dx (fixed seed), sorted by cell, with the stage arrays the
// solver would hand to the pre-pass (fluidSolver.cpp, evaluate()).
template <int D> struct Block {
    double dx, h;
    int n;
    sph::ParticleSet<D> set;
    std::vector<double> volume, mask;
    sph::WendlandC2<D> kernel;
    sph::CellList<D> cells;

    Block(int perAxis, double spacing, double hdx, double jitter, unsigned seed, const std::vector<Vec<D>>& extra = {})
        : dx(spacing), h(hdx * spacing), n(perAxis), kernel(hdx * spacing),
          cells(Vec<D>::Constant(-10.0 * spacing), Vec<D>::Constant((perAxis + 10.0) * spacing), 2.0 * hdx * spacing)
    {
        sphTest::addLatticeBlock(set, n, dx, jitter, seed);
        const double rho = 1000.0;
        const double mass = rho * std::pow(dx, D);
        for (const Vec<D>& r : extra) set.add(r, Vec<D>::Zero(), rho, 0.0, mass, Kind::fluid);
        sph::sortByCell(cells, set);
        refresh();
    }

    void refresh() { sphTest::fillVolumeAndMask(set, volume, mask); }

    [[nodiscard]] sph::StageFields<D> fields() const { return sphTest::stageFields(set, volume, mask); }

    // M_i[a][b] = sum_j d_a W_ij (x_j - x_i)_b V_j by brute force over all pairs (independent of
    // the cell list): the matrix whose inverse makes the gradient of a linear field exact.
    [[nodiscard]] Mat<D> bruteForceM(std::size_t i) const
    {
        Mat<D> M = Mat<D>::Zero();
        for (std::size_t j = 0; j < set.size(); ++j) {
            if (j == i) continue;
            const Vec<D> rij = set.position[i] - set.position[j];
            const double r = rij.norm();
            if (r >= kernel.support()) continue;
            const Vec<D> gradW = kernel.gradient(rij, r);
            M += volume[j] * gradW * (-rij).transpose();
        }
        return M;
    }

    // sum_j (f_j - f_i) grad_i W_ij V_j without renormalisation.
    [[nodiscard]] Vec<D> rawGradient(std::size_t i, const std::vector<double>& field) const
    {
        Vec<D> g = Vec<D>::Zero();
        for (std::size_t j = 0; j < set.size(); ++j) {
            if (j == i) continue;
            const Vec<D> rij = set.position[i] - set.position[j];
            const double r = rij.norm();
            if (r >= kernel.support()) continue;
            g += (field[j] - field[i]) * volume[j] * kernel.gradient(rij, r);
        }
        return g;
    }

    // Distance from particle i to the nearest face of the block [0, n dx]^D.
    [[nodiscard]] double depth(std::size_t i) const
    {
        double d = 1e300;
        for (int a = 0; a < D; ++a)
            d = std::min({d, set.position[i][a], n * dx - set.position[i][a]});
        return d;
    }
};

template <int D> Vec<D> slope()
{
    Vec<D> b;
    for (int a = 0; a < D; ++a) b[a] = 2.0 - 3.5 * a;   // (2, -1.5[, -5])
    return b;
}

struct Counts {
    int interior = 0, truncatedExact = 0, floored = 0;
    double worstRawTruncated = 0.0;   // largest |raw - b|/|b| over truncated-support particles
};

// f = a + b.x on a perturbed block: checks every particle, returns how many fell in each class.
template <int D> Counts checkLinearGradient(int perAxis, double hdx)
{
    const double dx = 0.05;
    Block<D> blk(perAxis, dx, hdx, 0.2, 12345u + unsigned(D) + unsigned(hdx * 100));
    const double a = 1.0;
    const Vec<D> b = slope<D>();
    std::vector<double> field(blk.set.size());
    for (std::size_t i = 0; i < field.size(); ++i) field[i] = a + b.dot(blk.set.position[i]);

    std::vector<Mat<D>> L;
    std::vector<Vec<D>> gradient;
    sph::computeRenormalisedGradient<D>(blk.fields(), field.data(), blk.set.position, blk.cells, blk.kernel, L,
                                        gradient);
    REQUIRE(L.size() == blk.set.size());
    REQUIRE(gradient.size() == blk.set.size());

    // computeRenormalisation (no field) must give the same L.
    std::vector<Mat<D>> L2;
    sph::computeRenormalisation<D>(blk.fields(), blk.set.position, blk.cells, blk.kernel, L2);
    REQUIRE(L2.size() == L.size());

    Counts c;
    // Full support: the particle lies at least 2h (+ the 0.2 dx jitter of its neighbours) inside.
    const double fullSupportDepth = 2.0 * blk.h + 0.2 * dx;
    for (std::size_t i = 0; i < blk.set.size(); ++i) {
        INFO("D = " << D << ", h/dx = " << hdx << ", particle id " << blk.set.id[i] << " at "
                    << blk.set.position[i].transpose() << ", depth/dx = " << blk.depth(i) / dx);
        CHECK(L2[i] == L[i]);
        const Mat<D> M = blk.bruteForceM(i);
        const double det = M.determinant();
        const bool interior = blk.depth(i) >= fullSupportDepth;
        if (std::abs(det) > sph::renormalisationDeterminantFloor) {
            // Round-off only: M is well conditioned here (|det| > 1e-2 with entries <= ~1), so
            // cond(M) eps stays far below 1e-10.
            CHECK((L[i] * M - Mat<D>::Identity()).norm() < 1e-10);
            CHECK((gradient[i] - b).norm() < 1e-10 * b.norm());
            if (interior) {
                ++c.interior;
            } else {
                ++c.truncatedExact;
                const Vec<D> raw = blk.rawGradient(i, field);
                c.worstRawTruncated = std::max(c.worstRawTruncated, (raw - b).norm() / b.norm());
            }
        } else {
            // Interior particles of a 0.2 dx perturbed lattice are far from singular.
            CHECK_FALSE(interior);
            CHECK(L[i] == Mat<D>::Identity());
            CHECK((gradient[i] - blk.rawGradient(i, field)).norm() < 1e-10 * (1.0 + blk.rawGradient(i, field).norm()));
            ++c.floored;
        }
    }
    return c;
}

} // namespace

TEST_CASE("renormalised gradient of a linear field is exact on a perturbed 2D block", "[operators][renormalisation]")
{
    for (double hdx : {2.0, 1.4142}) {
        const Counts c = checkLinearGradient<2>(20, hdx);
        INFO("h/dx = " << hdx << ": interior " << c.interior << ", truncated exact " << c.truncatedExact
                       << ", floored " << c.floored << ", worst raw error " << c.worstRawTruncated);
        // Both classes must be exercised, or the checks above prove nothing about them.
        CHECK(c.interior >= 100);   // 144 (h = 2 dx), 196 (h = 1.4142 dx) seen
        CHECK(c.truncatedExact >= 150);
        // Without L the truncated-support gradient is off by O(1): renormalisation is what makes
        // it exact there (a half-space support gives about half the gradient).
        CHECK(c.worstRawTruncated > 0.3);
    }
}

TEST_CASE("renormalised gradient of a linear field is exact on a perturbed 3D block", "[operators][renormalisation]")
{
    for (double hdx : {2.0, 1.4142}) {
        const Counts c = checkLinearGradient<3>(hdx == 2.0 ? 13 : 11, hdx);
        INFO("h/dx = " << hdx << ": interior " << c.interior << ", truncated exact " << c.truncatedExact
                       << ", floored " << c.floored << ", worst raw error " << c.worstRawTruncated);
        CHECK(c.interior >= 64);   // 125 seen for both
        CHECK(c.truncatedExact >= 1000);
        CHECK(c.worstRawTruncated > 0.3);
    }
}

TEST_CASE("renormalisation falls back to L = I with too few neighbours", "[operators][renormalisation]")
{
    const double dx = 0.05, hdx = 2.0;
    // An isolated particle (no neighbour within 2h), a pair, and a collinear triple: M is 0 or of
    // rank 1, det M = 0 below the floor.
    const double far = 10.0 * dx * hdx;
    const std::vector<Vec<2>> extra{Vec<2>(-far / 2, -far / 2), Vec<2>(-far / 2, 2 * far), Vec<2>(-far / 2 + dx, 2 * far),
                                    Vec<2>(3 * far, -far / 2), Vec<2>(3 * far + dx, -far / 2),
                                    Vec<2>(3 * far + 2 * dx, -far / 2)};
    // (The extra particles lie outside the cell box: clamped into its boundary cells, still exact.)
    Block<2> blk(8, dx, hdx, 0.2, 7u, extra);
    std::vector<double> field(blk.set.size());
    for (std::size_t i = 0; i < field.size(); ++i) field[i] = 3.0 + 2.0 * blk.set.position[i][0];
    std::vector<Mat<2>> L;
    std::vector<Vec<2>> gradient;
    sph::computeRenormalisedGradient<2>(blk.fields(), field.data(), blk.set.position, blk.cells, blk.kernel, L,
                                        gradient);
    int checked = 0;
    for (std::size_t i = 0; i < blk.set.size(); ++i) {
        if (blk.set.id[i] < 64) continue;
        INFO("extra particle id " << blk.set.id[i]);
        CHECK(L[i] == Mat<2>::Identity());
        CHECK(gradient[i].allFinite());
        CHECK((gradient[i] - blk.rawGradient(i, field)).norm() < 1e-12 * (1.0 + gradient[i].norm()));
        if (blk.set.id[i] == 64) CHECK(gradient[i] == Vec<2>::Zero());   // no neighbour at all
        ++checked;
    }
    CHECK(checked == 6);
}

TEST_CASE("walls: identity L and zero gradient on walls, and walls count as neighbours of fluid", "[operators][renormalisation]")
{
    const double dx = 0.05, hdx = 2.0;
    Block<2> blk(20, dx, hdx, 0.2, 99u);
    // The outer four layers become walls (as caseSetup lays them for h = 2 dx).
    for (std::size_t i = 0; i < blk.set.size(); ++i)
        if (blk.depth(i) < 4.0 * dx) blk.set.kind[i] = Kind::wall;
    blk.refresh();
    const Vec<2> b(-1.0, 4.0);
    std::vector<double> field(blk.set.size());
    for (std::size_t i = 0; i < field.size(); ++i) field[i] = 0.5 + b.dot(blk.set.position[i]);
    std::vector<Mat<2>> L;
    std::vector<Vec<2>> gradient;
    sph::computeRenormalisedGradient<2>(blk.fields(), field.data(), blk.set.position, blk.cells, blk.kernel, L,
                                        gradient);
    int fluid = 0;
    for (std::size_t i = 0; i < blk.set.size(); ++i) {
        if (blk.set.kind[i] == Kind::wall) {
            CHECK(L[i] == Mat<2>::Identity());
            CHECK(gradient[i] == Vec<2>::Zero());
            continue;
        }
        // Every fluid particle has a full support of fluid + wall particles (depth >= 4 dx = 2h):
        // exact, because the walls enter M and the gradient sum alike.
        ++fluid;
        INFO("fluid particle id " << blk.set.id[i]);
        CHECK((L[i] * blk.bruteForceM(i) - Mat<2>::Identity()).norm() < 1e-10);
        CHECK((gradient[i] - b).norm() < 1e-10 * b.norm());
    }
    CHECK(fluid == 12 * 12);
}
