// The pair terms of the equations (libsph/terms) on lattice blocks: conservative pressure gradient,
// centred continuity, laminar viscous force, delta density diffusion (docs/theory.md "The equations as composed terms").
#include "kernel/wendlandC2.hpp"
#include "latticeScene.hpp"
#include "models/model.hpp"
#include "neighbour/cellList.hpp"
#include "neighbour/reorder.hpp"
#include "operators/renormalisation.hpp"
#include "terms/continuity.hpp"
#include "terms/densityDiffusion.hpp"
#include "terms/pressureGradient.hpp"
#include "terms/viscousForce.hpp"

#include <Eigen/LU>
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

using sph::Kind;
using sph::Mat;
using sph::Vec;

namespace {

// n^D particles on the lattice (k + 1/2) dx of [0, n dx]^D, optionally displaced by up to
// jitter dx. dx = 1/16 is a power of two: on the perfect lattice every r_ij is exact, so the
// symmetric lattice sums cancel to round-off.
template <int D> struct Lattice {
    double dx, h;
    int n;
    sph::ParticleSet<D> set;
    std::vector<double> volume, mask;
    std::vector<Vec<D>> densityGradient;
    std::vector<Mat<D>> L;
    sph::WendlandC2<D> kernel;
    sph::CellList<D> cells;
    sph::Rates<D> rates;

    Lattice(int perAxis, double hdx, double jitter = 0.0, unsigned seed = 1u)
        : dx(1.0 / 16.0), h(hdx / 16.0), n(perAxis), kernel(hdx / 16.0),
          cells(Vec<D>::Constant(0.0), Vec<D>::Constant(perAxis / 16.0), 2.0 * hdx / 16.0)
    {
        sphTest::addLatticeBlock(set, n, dx, jitter, seed);
        sph::sortByCell(cells, set);
        refresh();
    }

    void refresh() { sphTest::fillVolumeAndMask(set, volume, mask); }

    [[nodiscard]] sph::StageFields<D> fields() const
    {
        sph::StageFields<D> f = sphTest::stageFields(set, volume, mask);
        if (!L.empty()) f.renormalisation = L.data();
        if (!densityGradient.empty()) f.densityGradient = densityGradient.data();
        return f;
    }

    template <class... Terms> void evaluate(Terms... terms)
    {
        const sph::Model<D, Terms...> model("test", terms...);
        rates.resize(set.size());
        model.rates(fields(), set.position, cells, kernel, rates);
    }

    void computeDensityGradient()
    {
        L.clear();
        densityGradient.clear();
        sph::computeRenormalisedGradient<D>(fields(), set.density.data(), set.position, cells, kernel, L,
                                            densityGradient);
    }

    // sum over neighbours j != i within 2h (brute force) of g(j, r_ij, grad_i W_ij).
    template <class G> void forNeighbours(std::size_t i, G&& g) const
    {
        for (std::size_t j = 0; j < set.size(); ++j) {
            if (j == i) continue;
            const Vec<D> rij = set.position[i] - set.position[j];
            const double r = rij.norm();
            if (r >= kernel.support()) continue;
            g(j, rij, kernel.gradient(rij, r));
        }
    }

    // The lattice matrix M_i[a][b] = sum_j d_a W_ij (x_j - x_i)_b V_j (docs/theory.md "The equations as composed terms").
    [[nodiscard]] Mat<D> M(std::size_t i) const
    {
        Mat<D> m = Mat<D>::Zero();
        forNeighbours(i, [&](std::size_t j, const Vec<D>& rij, const Vec<D>& gradW) {
            m += volume[j] * gradW * (-rij).transpose();
        });
        return m;
    }
    [[nodiscard]] double gradWSum(std::size_t i) const   // sum_j |grad_i W_ij| V_j, the scale of a sum
    {
        double s = 0.0;
        forNeighbours(i, [&](std::size_t j, const Vec<D>&, const Vec<D>& gradW) { s += gradW.norm() * volume[j]; });
        return s;
    }
    [[nodiscard]] double depth(std::size_t i) const
    {
        double d = 1e300;
        for (int a = 0; a < D; ++a) d = std::min({d, set.position[i][a], n * dx - set.position[i][a]});
        return d;
    }
    [[nodiscard]] bool fullSupport(std::size_t i, double jitter = 0.0) const { return depth(i) >= 2.0 * h + jitter * dx; }
};

// |B - I| of the lattice sums observed in tests/kernel (B diag - 1 = -8.0e-4 2D, -5.9e-4 3D at
// h = 2 dx; -7.8e-3, -6.6e-3 at h = 1.4142 dx), with a margin: the gap between the discrete
// operator and the continuum one on a perfect lattice.
double latticeTolerance(double hdx) { return hdx == 2.0 ? 2e-3 : 1.5e-2; }

template <int D> int latticeSize(double hdx) { return D == 2 ? 16 : (hdx == 2.0 ? 12 : 10); }

template <int D> void constantPressure(double hdx)
{
    Lattice<D> lat(latticeSize<D>(hdx), hdx);
    const double p = 5.0e4;
    for (double& x : lat.set.pressure) x = p;
    lat.evaluate(sph::ConservativePressureGradient<D>{});
    int interior = 0;
    for (std::size_t i = 0; i < lat.set.size(); ++i) {
        if (!lat.fullSupport(i)) continue;
        ++interior;
        // Round-off of a sum of ~50-270 terms of size 2p |grad W| V / rho that cancel pairwise.
        const double scale = 2.0 * p / lat.set.density[i] * lat.gradWSum(i);
        INFO("D = " << D << ", h/dx = " << hdx << ", particle id " << lat.set.id[i]);
        CHECK(lat.rates.dudt[i].norm() < 1e-13 * scale);
    }
    CHECK(interior >= 16);

    // The same pressure on a perturbed lattice does push (so the zero above is the lattice symmetry,
    // not a term that does nothing): the force is O(jitter) of the scale.
    Lattice<D> pert(latticeSize<D>(hdx), hdx, 0.2, 3u);
    for (double& x : pert.set.pressure) x = p;
    pert.evaluate(sph::ConservativePressureGradient<D>{});
    double largest = 0.0;
    for (std::size_t i = 0; i < pert.set.size(); ++i)
        if (pert.fullSupport(i, 0.2))
            largest = std::max(largest, pert.rates.dudt[i].norm() / (2.0 * p / pert.set.density[i] * pert.gradWSum(i)));
    CHECK(largest > 1e-3);
}

template <int D> void linearPressure(double hdx)
{
    Lattice<D> lat(latticeSize<D>(hdx), hdx);
    Vec<D> G;
    for (int a = 0; a < D; ++a) G[a] = 3000.0 - 2500.0 * a;   // Pa/m
    const double p0 = 2000.0;
    for (std::size_t i = 0; i < lat.set.size(); ++i) lat.set.pressure[i] = p0 + G.dot(lat.set.position[i]);
    lat.evaluate(sph::ConservativePressureGradient<D>{});
    int interior = 0;
    for (std::size_t i = 0; i < lat.set.size(); ++i) {
        if (!lat.fullSupport(i)) continue;
        ++interior;
        const double rho = lat.set.density[i];
        // sum_j (p_i + p_j) grad W V_j = sum_j (p_j - p_i) grad W V_j + 2 p_i sum_j grad W V_j = M G + 0
        // on the lattice, so du/dt = -M G / rho to round-off ...
        const Vec<D> exact = -(lat.M(i) * G) / rho;
        double scale = 0.0;
        lat.forNeighbours(i, [&](std::size_t j, const Vec<D>&, const Vec<D>& gradW) {
            scale += std::abs(lat.set.pressure[i] + lat.set.pressure[j]) * gradW.norm() * lat.volume[j] / rho;
        });
        INFO("D = " << D << ", h/dx = " << hdx << ", particle id " << lat.set.id[i] << ", du/dt "
                    << lat.rates.dudt[i].transpose() << ", -grad p/rho " << (-G / rho).transpose());
        CHECK((lat.rates.dudt[i] - exact).norm() < 1e-12 * scale);
        // ... and -grad p / rho up to the lattice factor M - I.
        CHECK((lat.rates.dudt[i] + G / rho).norm() < latticeTolerance(hdx) * G.norm() / rho);
    }
    CHECK(interior >= 16);
}

template <int D> void linearVelocityContinuity(double hdx)
{
    Lattice<D> lat(latticeSize<D>(hdx), hdx);
    Mat<D> A;
    for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) A(a, b) = a == b ? 0.7 - 1.1 * a : 0.3 * (a + 1) - 0.5 * b;   // 1/s
    for (std::size_t i = 0; i < lat.set.size(); ++i) lat.set.velocity[i] = A * lat.set.position[i];
    lat.evaluate(sph::CentredContinuity<D>{});
    int interior = 0;
    for (std::size_t i = 0; i < lat.set.size(); ++i) {
        if (!lat.fullSupport(i)) continue;
        ++interior;
        const double rho = lat.set.density[i];
        // -rho sum_j (u_j - u_i).grad W V_j = -rho sum_ab A_ab M_ab: on the lattice M = m I, so
        // -rho tr(A) m; the off-diagonal part of A drops out by symmetry.
        const Mat<D> M = lat.M(i);
        const double exact = -rho * (A.array() * M.array()).sum();
        double scale = 0.0;
        lat.forNeighbours(i, [&](std::size_t j, const Vec<D>&, const Vec<D>& gradW) {
            scale += rho * (lat.set.velocity[j] - lat.set.velocity[i]).norm() * gradW.norm() * lat.volume[j];
        });
        INFO("D = " << D << ", h/dx = " << hdx << ", particle id " << lat.set.id[i] << ", drho/dt "
                    << lat.rates.drhodt[i] << ", -rho div u " << -rho * A.trace() << ", M(0,0) " << M(0, 0));
        CHECK(std::abs(lat.rates.drhodt[i] - exact) < 1e-12 * scale);
        CHECK(std::abs(lat.rates.drhodt[i] - (-rho * A.trace() * M(0, 0))) < 1e-12 * scale);
        CHECK(std::abs(lat.rates.drhodt[i] + rho * A.trace()) < latticeTolerance(hdx) * rho * A.norm());
        CHECK(lat.rates.dudt[i] == Vec<D>::Zero());   // continuity alone leaves du/dt alone
    }
    CHECK(interior >= 16);
}

} // namespace

TEST_CASE("conservative pressure gradient: a constant pressure exerts no force on a lattice interior", "[operators][terms]")
{
    for (double hdx : {2.0, 1.4142}) {
        constantPressure<2>(hdx);
        constantPressure<3>(hdx);
    }
}

TEST_CASE("conservative pressure gradient of a linear pressure on a lattice is -M grad p / rho", "[operators][terms]")
{
    for (double hdx : {2.0, 1.4142}) {
        linearPressure<2>(hdx);
        linearPressure<3>(hdx);
    }
}

TEST_CASE("centred continuity of u = A x on a lattice is -rho tr(A) times the lattice factor", "[operators][terms]")
{
    for (double hdx : {2.0, 1.4142}) {
        linearVelocityContinuity<2>(hdx);
        linearVelocityContinuity<3>(hdx);
    }
}

TEST_CASE("laminar viscous force: zero for a linear velocity, nu lap(u) for a shear flow u = (c y^2, 0)", "[operators][terms]")
{
    const double nu = 1e-3, rho0 = 1000.0, c = 4.0;
    for (double hdx : {2.0, 1.4142}) {
        Lattice<2> lat(16, hdx);
        const sph::LaminarViscousForce<2> viscous(nu, rho0);
        Mat<2> A;
        A << 0.4, -1.2, 0.9, 0.3;
        for (std::size_t i = 0; i < lat.set.size(); ++i) lat.set.velocity[i] = A * lat.set.position[i];
        lat.evaluate(viscous);
        for (std::size_t i = 0; i < lat.set.size(); ++i) {
            if (!lat.fullSupport(i)) continue;
            // pi_ij is even in r_ij for a linear field, grad W odd: cancels on the lattice (round-off
            // relative to K nu |A| sum |grad W| V).
            CHECK(lat.rates.dudt[i].norm() < 1e-12 * 8.0 * nu * A.norm() * lat.gradWSum(i));
        }
        for (std::size_t i = 0; i < lat.set.size(); ++i) {
            const double y = lat.set.position[i][1];
            lat.set.velocity[i] = Vec<2>(c * y * y, 0.0);
        }
        lat.evaluate(viscous);
        // K = 2 (d + 2) makes sum_j pi_ij grad W V_j -> nu (lap u + 2 grad div u) (docs/theory.md
        // section 4); div u = 0 here, so du/dt -> nu (2c, 0). For this quadratic field the
        // discrete term is exactly K nu c sum_j V_j (-F_ij) a^2 b^2 / (r^2 + eta^2), (a, b) = r_ij,
        // F = (dW/dr)/r: the continuum value times the lattice fourth moment
        // lambda4 = (d + 2) sum_j V_j (-F) a^2 b^2 / (r^2 + eta^2), which is not 1 on a square
        // lattice: 0.959 (h = 2 dx) and 0.860 (h = 1.4142 dx) for eta = 0, 0.948 and 0.852 with
        // eta^2 = 0.01 h^2 (computed here, and by hand). So: exact against lambda4 to round-off,
        // and within the lattice anisotropy of the continuum (7 %, 20 %).
        const double eta2 = sph::pairEta2OverH2 * lat.h * lat.h;
        const Vec<2> continuum(2.0 * c * nu, 0.0);
        int interior = 0;
        for (std::size_t i = 0; i < lat.set.size(); ++i) {
            if (!lat.fullSupport(i)) continue;
            ++interior;
            double moment = 0.0, scale = 0.0;
            lat.forNeighbours(i, [&](std::size_t j, const Vec<2>& rij, const Vec<2>& gradW) {
                const double minusF = gradW.norm() / rij.norm();   // -F = |dW/dr| / r
                const double a2b2 = rij[0] * rij[0] * rij[1] * rij[1];
                moment += lat.volume[j] * minusF * a2b2 / (rij.squaredNorm() + eta2);
                // |a pair's term| / (K nu c): V (-F) a^2 |b| (2 |y_i| + |b|) / r^2
                scale += lat.volume[j] * minusF * rij[0] * rij[0] * std::abs(rij[1]) *
                         (2.0 * std::abs(lat.set.position[i][1]) + std::abs(rij[1])) / rij.squaredNorm();
            });
            const double lambda4 = 4.0 * moment;
            INFO("h/dx = " << hdx << ", du/dt = " << lat.rates.dudt[i].transpose() << ", nu lap u = "
                           << continuum.transpose() << ", lambda4 = " << lambda4);
            CHECK((lat.rates.dudt[i] - lambda4 * continuum).norm() < 1e-13 * 8.0 * nu * c * scale);
            CHECK(std::abs(lambda4 - 1.0) < (hdx == 2.0 ? 0.07 : 0.2));
            CHECK((lat.rates.dudt[i] - continuum).norm() < (hdx == 2.0 ? 0.07 : 0.2) * continuum.norm());
        }
        CHECK(interior >= 16);
    }
}

TEST_CASE("delta density diffusion: a linear density gives only the eta residual, with exact gradients", "[operators][terms]")
{
    for (double hdx : {2.0, 1.4142}) {
        Lattice<2> lat(16, hdx, 0.2, 11u);
        const Vec<2> G(5.0, -30.0);   // kg/m^4: a hydrostatic-like density gradient
        for (std::size_t i = 0; i < lat.set.size(); ++i) lat.set.density[i] = 1000.0 + G.dot(lat.set.position[i]);
        lat.refresh();
        lat.computeDensityGradient();
        const double coefficient = 0.1 * lat.h * 30.0;   // delta h c0
        const double eta2 = sph::pairEta2OverH2 * lat.h * lat.h;
        lat.evaluate(sph::DeltaDensityDiffusion<2>(coefficient));
        std::vector<bool> exact(lat.set.size());
        for (std::size_t i = 0; i < lat.set.size(); ++i)
            exact[i] = std::abs(lat.M(i).determinant()) > sph::renormalisationDeterminantFloor;
        const std::vector<double> corrected = lat.rates.drhodt;
        // Without the correction (zero gradients) the term does not vanish where the support is
        // truncated: that is what the correction is for (hydrostatic density near a free surface).
        std::fill(lat.densityGradient.begin(), lat.densityGradient.end(), Vec<2>::Zero());
        lat.evaluate(sph::DeltaDensityDiffusion<2>(coefficient));
        int checked = 0;
        double largestRaw = 0.0, largestCorrected = 0.0;
        for (std::size_t i = 0; i < lat.set.size(); ++i) {
            // With <grad rho>^L_i = <grad rho>^L_j = G (exact, section 2) and rho_j - rho_i = -G.r_ij,
            // grad W = F r_ij, a pair gives psi_ij . grad W V_j = -2 F (G.r_ij) eta^2/(r^2 + eta^2) V_j:
            // the correction cancels the pair term up to the regularisation eta^2 = 0.01 h^2, for
            // any particle layout. So D_i = delta h c0 sum_j -2 F (G.r_ij) eta^2/(r^2 + eta^2) V_j.
            bool allExact = exact[i];
            double expected = 0.0, scale = 0.0;
            lat.forNeighbours(i, [&](std::size_t j, const Vec<2>& rij, const Vec<2>& gradW) {
                allExact = allExact && exact[j];
                const double F = -gradW.norm() / rij.norm();
                expected += -2.0 * F * G.dot(rij) * eta2 / (rij.squaredNorm() + eta2) * lat.volume[j];
                scale += 2.0 * std::abs(F * G.dot(rij)) * lat.volume[j];   // |uncorrected pair terms|
            });
            if (!allExact) continue;
            ++checked;
            expected *= coefficient;
            scale *= coefficient;
            INFO("h/dx = " << hdx << ", particle id " << lat.set.id[i] << ", D = " << corrected[i] << ", expected "
                           << expected << ", scale " << scale);
            CHECK(std::abs(corrected[i] - expected) < 1e-10 * scale);
            largestCorrected = std::max(largestCorrected, std::abs(corrected[i]) / scale);
            largestRaw = std::max(largestRaw, std::abs(lat.rates.drhodt[i]) / scale);
        }
        INFO("h/dx = " << hdx << ": largest |D| / scale with the correction " << largestCorrected << ", without "
                       << largestRaw);
        CHECK(checked >= 100);
        // eta^2/(r^2 + eta^2) <= 0.1 for r >= 0.6 dx (0.2 dx jitter): the residual is that small ...
        CHECK(largestCorrected < 0.1);
        // ... while without the correction the term is O(1) of the pair sum near the edges.
        CHECK(largestRaw > 0.3);
    }
}

TEST_CASE("delta density diffusion: the pair flux is antisymmetric, sum_i V_i D_i = 0", "[operators][terms]")
{
    // psi_ij = psi_ji and grad_i W_ij = -grad_j W_ji: what i gains, j loses (docs/theory.md "The equations as composed terms").
    for (double hdx : {2.0, 1.4142}) {
        Lattice<2> lat(16, hdx, 0.2, 5u);
        std::mt19937 rng(42u);
        std::uniform_real_distribution<double> uniform(-1.0, 1.0);
        for (double& rho : lat.set.density) rho = 1000.0 * (1.0 + 0.01 * uniform(rng));
        // All fluid: fluid-wall pairs exchange density with the walls (a wall takes the fluid
        // particle's gradient, docs/theory.md), so the exact balance holds among fluid pairs.
        lat.refresh();
        lat.computeDensityGradient();
        lat.evaluate(sph::DeltaDensityDiffusion<2>(0.1 * lat.h * 30.0));
        double total = 0.0, scale = 0.0;
        for (std::size_t i = 0; i < lat.set.size(); ++i) {
            if (lat.set.kind[i] == Kind::wall) {
                CHECK(lat.rates.drhodt[i] == 0.0);
                continue;
            }
            total += lat.volume[i] * lat.rates.drhodt[i];
            scale += lat.volume[i] * std::abs(lat.rates.drhodt[i]);
        }
        INFO("h/dx = " << hdx << ": sum V D = " << total << ", sum V |D| = " << scale);
        CHECK(scale > 0.0);
        CHECK(std::abs(total) < 1e-12 * scale);
    }
}

TEST_CASE("delta density diffusion: wall particles get no rate of their own", "[operators][terms]")
{
    Lattice<2> lat(16, 2.0, 0.2, 5u);
    std::mt19937 rng(42u);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    for (double& rho : lat.set.density) rho = 1000.0 * (1.0 + 0.01 * uniform(rng));
    for (std::size_t i = 0; i < lat.set.size(); ++i)
        if (lat.set.position[i][0] < lat.dx) lat.set.kind[i] = Kind::wall;
    lat.refresh();
    lat.computeDensityGradient();
    lat.evaluate(sph::DeltaDensityDiffusion<2>(0.1 * lat.h * 30.0));
    std::size_t walls = 0;
    for (std::size_t i = 0; i < lat.set.size(); ++i) {
        if (lat.set.kind[i] != Kind::wall) continue;
        ++walls;
        CHECK(lat.rates.drhodt[i] == 0.0);
    }
    CHECK(walls > 0);
}
