// Vorticity from the renormalised velocity gradient (operators/vorticity.hpp): exact for linear
// velocity fields on jittered 2D/3D lattice blocks (rigid rotation: 2 Omega; uniform flow and pure
// strain: 0; a general linear field: its antisymmetric part), enstrophy 0.5 |omega|^2, walls 0.
#include "kernel/wendlandC2.hpp"
#include "latticeScene.hpp"
#include "neighbour/cellList.hpp"
#include "neighbour/reorder.hpp"
#include "operators/vorticity.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <vector>

using sph::Kind;
using sph::Mat;
using sph::Vec;

namespace {

template <int D> struct RotationScene {
    static constexpr int n = D == 2 ? 16 : 11;
    double dx = 0.01, hdx = 2.0;
    sph::ParticleSet<D> set;
    std::vector<double> volume, mask;
    sph::WendlandC2<D> kernel{hdx * dx};
    sph::CellList<D> cells{Vec<D>::Constant(-dx), Vec<D>::Constant((n + 1) * dx), kernel.support()};
    sph::VorticityFields<D> out;

    // Velocity u(x) on a jittered block; `walls`: the particles of the first layer (x < dx) become walls.
    RotationScene(const std::function<Vec<D>(const Vec<D>&)>& u, bool walls = false)
    {
        sphTest::addLatticeBlock(set, n, dx, 0.2, 7u);
        for (std::size_t i = 0; i < set.size(); ++i) {
            set.velocity[i] = u(set.position[i]);
            if (walls && set.position[i][0] < dx) set.kind[i] = Kind::wall;
        }
        sph::sortByCell(cells, set);
        sphTest::fillVolumeAndMask(set, volume, mask);
        std::vector<Mat<D>> L;
        sph::computeVorticity<D>(sphTest::stageFields(set, volume, mask), set.position, cells, kernel, L, out);
    }

    // Particles whose full support lies inside the block.
    [[nodiscard]] bool interior(std::size_t i) const
    {
        for (int a = 0; a < D; ++a) {
            const double x = set.position[i][a];
            if (x < kernel.support() || x > n * dx - kernel.support()) return false;
        }
        return true;
    }

    // Largest |omega_i - expected| over interior fluid particles; also counts them.
    [[nodiscard]] double interiorError(const std::vector<double>& expected, int& count) const
    {
        constexpr int c = sph::vorticityComponents<D>;
        double worst = 0.0;
        count = 0;
        for (std::size_t i = 0; i < set.size(); ++i) {
            if (!interior(i) || set.kind[i] != Kind::fluid) continue;
            ++count;
            double omega2 = 0.0;
            for (int k = 0; k < c; ++k) {
                const double w = out.vorticity[i * c + static_cast<std::size_t>(k)];
                worst = std::max(worst, std::abs(w - expected[static_cast<std::size_t>(k)]));
                omega2 += w * w;
            }
            worst = std::max(worst, std::abs(out.enstrophy[i] - 0.5 * omega2));
        }
        return worst;
    }
};

} // namespace

TEST_CASE("vorticity: rigid rotation in 2D gives 2 Omega on a jittered lattice", "[vorticity]")
{
    const double omega = 2.0;
    RotationScene<2> s([&](const Vec<2>& x) { return Vec<2>(-omega * x[1] + 0.3, omega * x[0] - 0.1); });
    REQUIRE(s.out.vorticity.size() == s.set.size());
    int count = 0;
    CHECK(s.interiorError({2.0 * omega}, count) < 1e-9);
    CHECK(count > 40);
}

TEST_CASE("vorticity: rigid rotation in 3D gives 2 Omega (all three components)", "[vorticity]")
{
    const Vec<3> omega(0.5, -1.5, 2.0);
    RotationScene<3> s([&](const Vec<3>& x) { return Vec<3>(omega.cross(x) + Vec<3>(0.2, 0.0, -0.4)); });
    REQUIRE(s.out.vorticity.size() == 3 * s.set.size());
    int count = 0;
    CHECK(s.interiorError({2.0 * omega[0], 2.0 * omega[1], 2.0 * omega[2]}, count) < 1e-9);
    CHECK(count > 8);
}

TEST_CASE("vorticity: uniform flow and pure strain give 0", "[vorticity]")
{
    int count = 0;
    RotationScene<2> uniform2([](const Vec<2>&) { return Vec<2>(1.5, -2.0); });
    CHECK(uniform2.interiorError({0.0}, count) < 1e-9);
    RotationScene<2> strain2([](const Vec<2>& x) { return Vec<2>(3.0 * x[0] + 1.0 * x[1], 1.0 * x[0] - 3.0 * x[1]); });
    CHECK(strain2.interiorError({0.0}, count) < 1e-9);
    RotationScene<3> strain3([](const Vec<3>& x) {
        Mat<3> S;
        S << 1.0, 0.5, -0.2, 0.5, -2.0, 0.7, -0.2, 0.7, 1.0;
        return Vec<3>(S * x);
    });
    CHECK(strain3.interiorError({0.0, 0.0, 0.0}, count) < 1e-9);
    // The strain is not a no-op for the operator: its gradient is large, only its curl vanishes.
    CHECK(count > 8);
}

TEST_CASE("vorticity: a general linear field gives the curl of its gradient", "[vorticity]")
{
    Mat<3> G;
    G << 0.3, -1.2, 2.5, 0.8, -0.4, 1.1, -0.6, 1.9, 0.1;
    RotationScene<3> s([&](const Vec<3>& x) { return Vec<3>(G * x); });
    int count = 0;
    CHECK(s.interiorError({G(2, 1) - G(1, 2), G(0, 2) - G(2, 0), G(1, 0) - G(0, 1)}, count) < 1e-9);
}

TEST_CASE("vorticity: wall particles get 0, enstrophy 0", "[vorticity]")
{
    RotationScene<2> s([](const Vec<2>& x) { return Vec<2>(-2.0 * x[1], 2.0 * x[0]); }, true);
    std::size_t walls = 0;
    for (std::size_t i = 0; i < s.set.size(); ++i) {
        if (s.set.kind[i] != Kind::wall) continue;
        ++walls;
        CHECK(s.out.vorticity[i] == 0.0);
        CHECK(s.out.enstrophy[i] == 0.0);
    }
    CHECK(walls > 0);
    int count = 0;
    CHECK(s.interiorError({4.0}, count) < 1e-9);   // walls carry the field too: interior still exact
}
