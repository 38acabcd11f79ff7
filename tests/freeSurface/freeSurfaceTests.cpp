// Free-surface detection (docs/theory.md "Free-surface flags and the order in time") on lattice blocks in 2D/3D, blocks on wall floors, lattice
// circle and triangle, perturbed blocks, an isolated particle and a pair: flags, normals, band, inner set.
#include "core/error.hpp"
#include "freeSurfaceScene.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using sph::Kind;
using sph::Vec;
using sphTest::LatticeShape;
using sphTest::Scene;

namespace {

// Layer of particle i in a block of n[a] nodes per axis from the origin: 0 on the outer layer.
template <int D> int depthIndex(const Scene<D>& s, std::size_t i, const std::array<int, D>& n)
{
    int d = 1 << 20;
    for (int a = 0; a < D; ++a) {
        const int k = s.index(i, a);
        d = std::min({d, k, n[a] - 1 - k});
    }
    return d;
}

// Fluid particles whose surface flag differs from expect(i); `expected` counts expect(i) true.
template <int D, class Expect> int mismatches(const Scene<D>& s, Expect&& expect, std::size_t& expected)
{
    int bad = 0;
    expected = 0;
    for (std::size_t i = 0; i < s.set.size(); ++i) {
        if (s.set.kind[i] != Kind::fluid) continue;
        const bool surface = expect(i);
        expected += surface;
        bad += (s.fs.surface[i] != 0) != surface;
    }
    return bad;
}

// The same with "outer layer of the block" expected.
template <int D>
int outerLayerMismatches(const Scene<D>& s, const std::array<int, D>& n, std::size_t& expected)
{
    return mismatches<D>(
        s, [&](std::size_t i) { return depthIndex<D>(s, i, n) == 0; }, expected);
}

// The same with "top layer or a lateral side" expected (a block on a floor, last axis vertical).
template <int D>
int topOrSidesMismatches(const Scene<D>& s, const std::array<int, D>& n, std::size_t& expected)
{
    const auto topOrSides = [&](std::size_t i) {
        bool side = s.index(i, D - 1) == n[D - 1] - 1;
        for (int a = 0; a + 1 < D; ++a)
            side = side || s.index(i, a) == 0 || s.index(i, a) == n[a] - 1;
        return side;
    };
    return mismatches<D>(s, topOrSides, expected);
}

} // namespace

TEST_CASE("2D lattice block: exactly the outer layer is surface, with exact side and corner normals",
          "[freeSurface]")
{
    const double hdx = GENERATE(2.0, 1.4142);
    const std::array<int, 2> n{20, 12};
    Scene<2> s(0.01, hdx);
    s.addBlock({0, 0}, n);
    s.run();

    std::size_t expected = 0;
    CHECK(outerLayerMismatches<2>(s, n, expected) == 0);
    CHECK(s.flagged() == expected);
    CHECK(expected == 2 * (20 + 12) - 4);

    // Band: layers closer than 2h to the outer layer; inner: all deeper layers (full support, Gamma ~ 1).
    const int bandLayers = int(std::ceil(2.0 * hdx)) - 1;
    int wrongBand = 0, wrongInner = 0, checkedNormals = 0;
    double worstNormal = 0.0;
    for (std::size_t i = 0; i < s.set.size(); ++i) {
        const int d = depthIndex<2>(s, i, n);
        wrongBand += (s.fs.band[i] != 0) != (d >= 1 && d <= bandLayers);
        wrongInner += (s.fs.inner[i] != 0) != (d > bandLayers);
        if (d != 0) continue;
        // Outer-layer particles whose support is mirror-symmetric (far from the corners) or
        // symmetric about the corner diagonal: the normal is the axis / diagonal normal exactly.
        const int ix = s.index(i, 0), iy = s.index(i, 1);
        Vec<2> axis(ix == 0 ? -1.0 : ix == n[0] - 1 ? 1.0 : 0.0, iy == 0 ? -1.0 : iy == n[1] - 1 ? 1.0 : 0.0);
        const int along = axis[0] == 0.0 ? std::min(ix, n[0] - 1 - ix) : std::min(iy, n[1] - 1 - iy);
        const bool corner = axis[0] != 0.0 && axis[1] != 0.0;
        if (!corner && along < 2.0 * hdx) continue;
        worstNormal = std::max(worstNormal, (s.fs.normal[i] - axis.normalized()).norm());
        ++checkedNormals;
    }
    CHECK(wrongBand == 0);
    CHECK(wrongInner == 0);
    CHECK(checkedNormals >= 4 + 2 * (20 - 8) + 2 * (12 - 8));
    CHECK(worstNormal < 1e-10);
    CHECK(s.checkBandAndInner() == 0);
}

TEST_CASE("3D lattice block: exactly the outer layer (faces, edges, corners) is surface", "[freeSurface]")
{
    const double hdx = GENERATE(2.0, 1.4142);
    const std::array<int, 3> n{10, 8, 6};
    Scene<3> s(0.01, hdx);
    s.addBlock({0, 0, 0}, n);
    s.run();

    std::size_t expected = 0;
    CHECK(outerLayerMismatches<3>(s, n, expected) == 0);
    CHECK(expected == 10 * 8 * 6 - 8 * 6 * 4);
    CHECK(s.flagged() == expected);
    // Normals of outer-layer particles point outward: positive along every face they lie on.
    int inward = 0;
    for (std::size_t i = 0; i < s.set.size(); ++i) {
        for (int a = 0; a < 3; ++a) {
            const int k = s.index(i, a);
            if (k == 0) inward += !(s.fs.normal[i][a] < -0.3);
            if (k == n[a] - 1) inward += !(s.fs.normal[i][a] > 0.3);
        }
    }
    CHECK(inward == 0);
    CHECK(s.checkBandAndInner() == 0);
}

TEST_CASE("Block on a wall floor: the bottom layer is not surface, top and sides are", "[freeSurface]")
{
    SECTION("2D")
    {
        const std::array<int, 2> n{20, 12};
        Scene<2> s(0.01, 2.0);
        s.addBlock({0, 0}, n);
        s.addBlock({-4, -4}, {24, 0}, Kind::wall); // 4 wall layers, wider than the block
        s.run();
        std::size_t expected = 0;
        CHECK(topOrSidesMismatches<2>(s, n, expected) == 0);
        CHECK(expected == 12 + 12 + 18);
        CHECK(s.flagged() == expected);
        // Far from the sides, the bottom layer is inner: walls count in Gamma and M.
        int innerBottom = 0;
        for (std::size_t i = 0; i < s.set.size(); ++i) {
            const int ix = s.index(i, 0);
            if (s.set.kind[i] == Kind::fluid && s.index(i, 1) == 0 && ix >= 4 && ix <= n[0] - 5)
                innerBottom += s.fs.inner[i];
        }
        CHECK(innerBottom == n[0] - 8);
        CHECK(s.checkBandAndInner() == 0);
    }
    SECTION("2D tank corner: a side wall rising above the surface hides no contact-line particle")
    {
        // Only fluid can cover the scan region: the wall above the surface is not fluid beyond it.
        const std::array<int, 2> n{20, 12};
        Scene<2> s(0.01, 2.0);
        s.addBlock({0, 0}, n);
        s.addBlock({-4, -4}, {24, 0}, Kind::wall);
        s.addBlock({-4, 0}, {0, 20}, Kind::wall);
        s.run();
        std::size_t expected = 0;
        const auto topOrRight = [&](std::size_t i) {
            return s.index(i, 1) == n[1] - 1 || s.index(i, 0) == n[0] - 1;
        };
        CHECK(mismatches<2>(s, topOrRight, expected) == 0);
        CHECK(s.flagged() == expected);
        CHECK(s.checkBandAndInner() == 0);
    }
    SECTION("2D roof two layers above the surface: the top layer stays surface")
    {
        // The roof is not fluid: it must not cover the scan region above the top layer.
        const std::array<int, 2> n{20, 12};
        Scene<2> s(0.01, 2.0);
        s.addBlock({0, 0}, n);
        s.addBlock({-4, -4}, {24, 0}, Kind::wall);
        s.addBlock({-4, n[1] + 2}, {24, n[1] + 6}, Kind::wall);
        s.run();
        std::size_t expected = 0;
        CHECK(topOrSidesMismatches<2>(s, n, expected) == 0);
        CHECK(s.flagged() == expected);
        CHECK(s.checkBandAndInner() == 0);
    }
    SECTION("3D")
    {
        const std::array<int, 3> n{8, 8, 6};
        Scene<3> s(0.01, 2.0);
        s.addBlock({0, 0, 0}, n);
        s.addBlock({-4, -4, -4}, {12, 12, 0}, Kind::wall);
        s.run();
        std::size_t expected = 0;
        CHECK(topOrSidesMismatches<3>(s, n, expected) == 0);
        CHECK(expected == 8 * 8 * 6 - 6 * 6 * 5);
        CHECK(s.flagged() == expected);
        CHECK(s.checkBandAndInner() == 0);
    }
}

TEST_CASE("Lattice circle: the outermost lattice shell is found, nothing deeper than 2 dx", "[freeSurface]")
{
    const double cx = GENERATE(0.0, 0.31);
    const double cy = cx == 0.0 ? 0.0 : 0.17;
    const double dx = 0.01, radius = 20.0 * dx;
    const Vec<2> centre(cx * dx, cy * dx);
    const LatticeShape circle([&](const Vec<2>& r) { return (r - centre).norm() < radius; });
    const Scene<2>& s = circle.scene;
    int flaggedDeep = 0;
    double minFlaggedRadius = 1e300;
    for (std::size_t k = 0; k < s.set.size(); ++k) {
        const double r = (s.set.position[k] - centre).norm();
        if (!s.fs.surface[k]) continue;
        flaggedDeep += r < radius - 2.0 * dx;
        minFlaggedRadius = std::min(minFlaggedRadius, r);
    }
    INFO("particles " << s.set.size() << ", shell " << circle.shell << ", found " << circle.shellFound
                      << ", flagged " << circle.flagged << ", off the shell " << circle.flaggedOffShell
                      << ", min flagged radius / dx " << minFlaggedRadius / dx);
    CHECK(circle.shell > 100);
    CHECK(circle.shellFound == circle.shell);
    CHECK(flaggedDeep == 0);
    // Observed: exactly the shell (112 of 1264 centred, 111 of 1257 off-centre); the inner corners
    // of the staircase (all four lattice neighbours present) are covered thanks to the tie tolerance.
    CHECK(circle.flaggedOffShell == 0);
    CHECK(s.checkBandAndInner() == 0);
}

TEST_CASE("Lattice triangle with a 45-degree side: exactly the outermost shell is flagged", "[freeSurface]")
{
    // The second layer under the 45-degree staircase sees the first layer exactly on the edges of
    // the scan region (B): without the tie tolerance round-off flagged about half of it.
    const LatticeShape triangle(
        [](const Vec<2>& r) { return r[0] > 0.0 && r[1] > 0.0 && r[0] + r[1] < 0.395; });
    INFO("particles " << triangle.scene.set.size() << ", shell " << triangle.shell << ", found "
                      << triangle.shellFound << ", off the shell " << triangle.flaggedOffShell);
    CHECK(triangle.shellFound == triangle.shell);
    CHECK(triangle.flaggedOffShell == 0);
    CHECK(triangle.scene.checkBandAndInner() == 0);
}

TEST_CASE("Perturbed blocks: no interior particle is flagged, the outer layer still is", "[freeSurface]")
{
    SECTION("2D")
    {
        const std::array<int, 2> n{40, 40};
        Scene<2> s(0.01, 2.0);
        s.addBlock({0, 0}, n);
        s.perturb(0.1, 7u);
        s.run();
        std::size_t expected = 0;
        CHECK(outerLayerMismatches<2>(s, n, expected) == 0);
        CHECK(s.checkBandAndInner() == 0);
    }
    SECTION("3D")
    {
        const std::array<int, 3> n{12, 12, 12};
        Scene<3> s(0.01, 2.0);
        s.addBlock({0, 0, 0}, n);
        s.perturb(0.1, 11u);
        s.run();
        std::size_t expected = 0;
        CHECK(outerLayerMismatches<3>(s, n, expected) == 0);
    }
}

TEST_CASE("An isolated particle and a pair are surface, with outward normals", "[freeSurface]")
{
    Scene<2> one(0.01, 2.0);
    one.add(Vec<2>(0.0, 0.0));
    one.run();
    CHECK(one.fs.surface[0] == 1);
    CHECK(one.fs.lambda[0] == Approx(0.0).margin(1e-12));
    CHECK(one.fs.normal[0].norm() == 0.0);
    CHECK(one.fs.gamma[0] == Approx(one.kernel.alpha() * one.volume[0]));
    CHECK(one.fs.band[0] + one.fs.inner[0] == 0);

    Scene<3> pair(0.01, 2.0);
    pair.add(Vec<3>(0.0, 0.0, 0.0));
    pair.add(Vec<3>(0.01, 0.0, 0.0));
    pair.run();
    for (std::size_t i = 0; i < 2; ++i) {
        CHECK(pair.fs.surface[i] == 1);
        const double side = pair.set.position[i][0] < 0.005 ? -1.0 : 1.0;
        CHECK((pair.fs.normal[i] - Vec<3>(side, 0.0, 0.0)).norm() < 1e-12);
    }
}

TEST_CASE("detectFreeSurface rejects a renormalisation array of the wrong size", "[freeSurface]")
{
    Scene<2> s(0.01, 2.0);
    s.addBlock({0, 0}, {3, 3});
    s.run();
    s.L.pop_back();
    sph::CellList<2> cells(Vec<2>::Zero(), Vec<2>::Constant(0.03), s.kernel.support());
    cells.build(s.set.position);
    CHECK_THROWS_AS(sph::detectFreeSurface(s.stage, s.set.position, cells, s.kernel, s.L, s.fs), sph::Error);
}
