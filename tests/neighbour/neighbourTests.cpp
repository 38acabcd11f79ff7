// Tests of the cell-linked list: pairs equal brute force on random sets (2D/3D, periodic axes,
// particles on cell boundaries and box faces), wrap, point queries, errors, concurrent queries.
#include "core/error.hpp"
#include "neighbour/cellList.hpp"
#include "neighbour/reorder.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <random>
#include <thread>
#include <tuple>
#include <vector>

using namespace sph;

namespace {

template <int D> struct Pair {
    std::int64_t i;
    std::int64_t j;
    Vec<D> rij;
    bool operator<(const Pair& o) const { return std::tie(i, j) < std::tie(o.i, o.j); }
};

// All pairs with |r_i - r_j| < support under the minimum image on the periodic axes.
template <int D>
std::vector<Pair<D>> bruteForce(const ParticleSet<D>& set, const Vec<D>& lo, const Vec<D>& hi, double support,
                                const std::array<bool, D>& periodic)
{
    std::vector<Pair<D>> pairs;
    for (std::size_t i = 0; i < set.size(); ++i) {
        for (std::size_t j = 0; j < set.size(); ++j) {
            Vec<D> d = set.position[i] - set.position[j];
            for (int a = 0; a < D; ++a) {
                if (periodic[a]) d[a] -= (hi[a] - lo[a]) * std::round(d[a] / (hi[a] - lo[a]));
            }
            if (d.squaredNorm() < support * support) pairs.push_back({set.id[i], set.id[j], d});
        }
    }
    std::sort(pairs.begin(), pairs.end());
    return pairs;
}

template <int D> std::vector<Pair<D>> cellPairs(const CellList<D>& cells, const ParticleSet<D>& set)
{
    std::vector<Pair<D>> pairs;
    bool consistent = true;
    for (std::size_t i = 0; i < set.size(); ++i) {
        cells.forEachNeighbour(i, set.position, [&](std::size_t j, const Vec<D>& rij, double r2) {
            consistent = consistent && r2 == rij.squaredNorm() && r2 < cells.support() * cells.support();
            pairs.push_back({set.id[i], set.id[j], rij});
        });
    }
    CHECK(consistent);
    std::sort(pairs.begin(), pairs.end());
    return pairs;
}

// Random particles in the box, plus particles on cell boundaries, on the faces and the corners,
// and (on non-periodic axes) a few outside the box.
template <int D>
ParticleSet<D> makeSet(const CellList<D>& cells, std::size_t n, std::mt19937& rng, bool outside)
{
    const Vec<D> lo = cells.lo(), hi = cells.hi();
    std::uniform_real_distribution<double> u(0.0, 1.0);
    ParticleSet<D> set;
    auto randomPoint = [&] {
        Vec<D> x;
        for (int a = 0; a < D; ++a)
            x[a] = lo[a] + u(rng) * (hi[a] - lo[a]);
        return x;
    };
    for (std::size_t k = 0; k < n; ++k)
        set.add(randomPoint(), Vec<D>::Zero(), 1.0, 0.0, 1.0, Kind::fluid);
    for (int a = 0; a < D; ++a) {
        for (int c = 0; c <= cells.cellsAlong(a); ++c) {
            Vec<D> x = randomPoint();
            x[a] = c == cells.cellsAlong(a) ? hi[a] : lo[a] + c * cells.cellSize(a);
            set.add(x, Vec<D>::Zero(), 1.0, 0.0, 1.0, Kind::fluid);
        }
    }
    for (int corner = 0; corner < (1 << D); ++corner) {
        Vec<D> x;
        for (int a = 0; a < D; ++a)
            x[a] = (corner >> a) & 1 ? hi[a] : lo[a];
        set.add(x, Vec<D>::Zero(), 1.0, 0.0, 1.0, Kind::fluid);
    }
    if (outside) {
        for (int a = 0; a < D; ++a) {
            if (cells.periodic(a)) continue;
            for (double f : {-0.3, -2.0, 0.2, 1.7}) {
                Vec<D> x = randomPoint();
                x[a] = f < 0 ? lo[a] + f * cells.support() : hi[a] + f * cells.support();
                set.add(x, Vec<D>::Zero(), 1.0, 0.0, 1.0, Kind::fluid);
            }
        }
    }
    return set;
}

template <int D>
void compareWithBruteForce(const Vec<D>& lo, const Vec<D>& hi, double support,
                           const std::array<bool, D>& periodic, std::size_t n, unsigned seed)
{
    std::mt19937 rng(seed);
    CellList<D> cells(lo, hi, support, periodic);
    ParticleSet<D> set = makeSet(cells, n, rng, true);
    const auto expected = bruteForce<D>(set, lo, hi, support, periodic);
    sortByCell(cells, set);
    const auto found = cellPairs(cells, set);
    INFO("D = " << D << ", support " << support << ", cells " << cells.cellsAlong(0) << " x "
                << cells.cellsAlong(1) << (D == 3 ? " x " + std::to_string(cells.cellsAlong(D - 1)) : "")
                << ", periodic x " << periodic[0] << ", particles " << set.size());
    REQUIRE(found.size() == expected.size());
    bool same = true;
    double maxDiff = 0.0;
    for (std::size_t k = 0; k < found.size(); ++k) {
        same = same && found[k].i == expected[k].i && found[k].j == expected[k].j;
        maxDiff = std::max(maxDiff, (found[k].rij - expected[k].rij).norm());
    }
    CHECK(same);
    CHECK(maxDiff < 1e-12 * (hi - lo).norm());
    // Each particle sees itself once with rij = 0.
    std::size_t self = 0;
    for (const auto& p : found)
        self += (p.i == p.j && p.rij.norm() == 0.0);
    CHECK(self == set.size());
}

} // namespace

TEST_CASE("Cell list pairs equal brute force in 2D", "[neighbour]")
{
    const Vec<2> lo(-0.3, 0.2), hi(1.7, 0.9);
    for (double support : {0.05, 0.11, 0.2, 0.25, 0.3, 0.5, 2.5}) {
        compareWithBruteForce<2>(lo, hi, support, {false, false}, 600, 1);
    }
    for (double support : {0.05, 0.11, 0.2, 0.3}) { // periodic y needs 0.7 > 2 support
        compareWithBruteForce<2>(lo, hi, support, {true, true}, 600, 2);
    }
    for (double support : {0.05, 0.11, 0.2, 0.25, 0.3, 0.5, 0.9}) {
        compareWithBruteForce<2>(lo, hi, support, {true, false}, 600, 3);
        if (support < 0.35) compareWithBruteForce<2>(lo, hi, support, {false, true}, 600, 4);
    }
    // Box lengths that are exact multiples of the support: cells of exactly that size.
    compareWithBruteForce<2>(Vec<2>(0, 0), Vec<2>(1, 1), 0.25, {true, true}, 500, 5);
    compareWithBruteForce<2>(Vec<2>(0, 0), Vec<2>(1, 1), 0.125, {true, false}, 500, 6);
}

TEST_CASE("Cell list pairs equal brute force in 3D", "[neighbour]")
{
    const Vec<3> lo(0.1, -0.5, 0.0), hi(1.1, 0.5, 0.75);
    for (double support : {0.07, 0.15, 0.3, 0.34, 0.6}) {
        compareWithBruteForce<3>(lo, hi, support, {false, false, false}, 800, 7);
    }
    for (double support : {0.07, 0.15, 0.3, 0.34}) {
        compareWithBruteForce<3>(lo, hi, support, {true, true, true}, 800, 8);
        compareWithBruteForce<3>(lo, hi, support, {true, false, false}, 800, 9);
    }
    compareWithBruteForce<3>(Vec<3>(0, 0, 0), Vec<3>(1, 1, 1), 0.2, {true, true, false}, 800, 10);
}

TEST_CASE("Cell list: fewer than 3 cells along a periodic axis", "[neighbour]")
{
    // Period 1 and support 0.45: 2 cells of 0.5; period 0.7 and support 0.34: 2 cells of 0.35.
    compareWithBruteForce<2>(Vec<2>(0, 0), Vec<2>(1, 1), 0.45, {true, true}, 300, 11);
    compareWithBruteForce<3>(Vec<3>(0, 0, 0), Vec<3>(1, 0.7, 1), 0.34, {true, true, false}, 300, 12);
    CellList<2> two(Vec<2>(0, 0), Vec<2>(1, 1), 0.45, {true, true});
    CHECK(two.cellsAlong(0) == 2);
}

TEST_CASE("Cell list: invalid set-ups are reported", "[neighbour]")
{
    CHECK_THROWS_AS(CellList<2>(Vec<2>(0, 0), Vec<2>(1, 1), 0.5, {true, false}), Error); // period = 2 R
    CHECK_THROWS_WITH(CellList<2>(Vec<2>(0, 0), Vec<2>(1, 1), 0.6, {false, true}),
                      Catch::Contains("periodic axis y") && Catch::Contains("twice the support"));
    CHECK_NOTHROW(CellList<2>(Vec<2>(0, 0), Vec<2>(1, 1), 0.6, {false, false}));
    CHECK_THROWS_AS(CellList<2>(Vec<2>(0, 0), Vec<2>(1, 1), 0.0), Error);
    CHECK_THROWS_AS(CellList<2>(Vec<2>(0, 0), Vec<2>(-1, 1), 0.1), Error);
    CHECK_THROWS_WITH(CellList<3>(Vec<3>(0, 0, 0), Vec<3>(1e3, 1e3, 1e3), 1e-3), Catch::Contains("cells"));

    CellList<2> cells(Vec<2>(0, 0), Vec<2>(1, 1), 0.1, {true, false});
    std::vector<Vec<2>> x{Vec<2>(0.5, 0.5), Vec<2>(1.2, 0.5)};
    CHECK_THROWS_WITH(cells.build(x), Catch::Contains("particle 1") && Catch::Contains("wrap"));
    x[1] = Vec<2>(0.5, 5.0); // outside on a non-periodic axis: clamped, fine
    CHECK_NOTHROW(cells.build(x));
    x[1] = Vec<2>(0.5, std::nan(""));
    CHECK_THROWS_WITH(cells.build(x), Catch::Contains("non-finite"));
}

TEST_CASE("Cell list: wrap, point queries and the counting sort", "[neighbour]")
{
    std::mt19937 rng(13);
    const Vec<2> lo(0, 0), hi(2, 1);
    CellList<2> cells(lo, hi, 0.15, {true, false});
    ParticleSet<2> set = makeSet(cells, 400, rng, false);
    set.position[0] = Vec<2>(-3.9, 0.5); // wraps to 0.1
    set.position[1] = Vec<2>(4.0, 0.25); // wraps to 0.0
    cells.wrap(set.position);
    CHECK(set.position[0][0] == Approx(0.1));
    CHECK(set.position[1][0] == 0.0);
    for (const auto& x : set.position)
        CHECK((x[0] >= lo[0] && x[0] <= hi[0]));
    sortByCell(cells, set);

    // Stable counting sort: cells in order, old indices increasing inside a cell.
    const auto& start = cells.cellStart();
    const auto& perm = cells.permutation();
    REQUIRE(start.size() == cells.cellCount() + 1);
    CHECK(start.back() == set.size());
    for (std::size_t c = 0; c < cells.cellCount(); ++c) {
        for (std::size_t k = start[c]; k < start[c + 1]; ++k) {
            CHECK(cells.cellOf(k) == c);
            if (k > start[c]) CHECK(perm[k] > perm[k - 1]);
        }
    }

    // A point query equals brute force; the point may lie outside the periodic range.
    const Vec<2> probe(2.05, 0.4); // the image of (0.05, 0.4)
    std::vector<std::int64_t> found, expected;
    auto minimumImage = [](Vec<2> d) {
        d[0] -= 2.0 * std::round(d[0] / 2.0);
        return d;
    };
    double maxDiff = 0.0;
    cells.forEachNeighbourOf(probe, set.position, [&](std::size_t j, const Vec<2>& rij, double) {
        maxDiff = std::max(maxDiff, (rij - minimumImage(Vec<2>(0.05, 0.4) - set.position[j])).norm());
        found.push_back(set.id[j]);
    });
    for (std::size_t j = 0; j < set.size(); ++j) {
        if (minimumImage(Vec<2>(0.05, 0.4) - set.position[j]).squaredNorm() < 0.15 * 0.15) {
            expected.push_back(set.id[j]);
        }
    }
    CHECK(maxDiff < 1e-12);
    std::sort(found.begin(), found.end());
    std::sort(expected.begin(), expected.end());
    CHECK(found == expected);
    CHECK(!found.empty());
}

TEST_CASE("Cell list: concurrent queries from several threads", "[neighbour]")
{
    std::mt19937 rng(14);
    CellList<3> cells(Vec<3>(0, 0, 0), Vec<3>(1, 1, 1), 0.12, {true, false, true});
    ParticleSet<3> set = makeSet(cells, 3000, rng, true);
    sortByCell(cells, set);
    auto sweep = [&](std::size_t begin, std::size_t end, std::vector<double>& out) {
        for (std::size_t i = begin; i < end; ++i) {
            cells.forEachNeighbour(i, set.position, [&](std::size_t j, const Vec<3>& rij, double r2) {
                out[i] += r2 + 1e-3 * double(j) + rij[0];
            });
        }
    };
    const std::size_t n = set.size();
    std::vector<double> serial(n, 0.0), parallel(n, 0.0);
    sweep(0, n, serial);
    std::thread a(sweep, 0, n / 2, std::ref(parallel));
    std::thread b(sweep, n / 2, n, std::ref(parallel));
    a.join();
    b.join();
    CHECK(serial == parallel);
}

namespace {

// Every call of forEachNeighbour over all particles, bit for bit: (i, j, rij, r2) in call order.
template <int D> std::vector<std::tuple<std::size_t, std::size_t, Vec<D>, double>> calls(const CellList<D>& cells,
                                                                                          const std::vector<Vec<D>>& x)
{
    std::vector<std::tuple<std::size_t, std::size_t, Vec<D>, double>> out;
    for (std::size_t i = 0; i < x.size(); ++i)
        cells.forEachNeighbour(i, x, [&](std::size_t j, const Vec<D>& rij, double r2) { out.emplace_back(i, j, rij, r2); });
    return out;
}

// The same through foldNeighbours, the calls gathered in its accumulator.
template <int D> std::vector<std::tuple<std::size_t, std::size_t, Vec<D>, double>> folds(const CellList<D>& cells,
                                                                                          const std::vector<Vec<D>>& x)
{
    using Calls = std::vector<std::tuple<std::size_t, std::size_t, Vec<D>, double>>;
    Calls out;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const Calls mine = cells.foldNeighbours(i, x, Calls{}, [i](Calls& s, std::size_t j, const Vec<D>& rij, double r2) {
            s.emplace_back(i, j, rij, r2);
        });
        out.insert(out.end(), mine.begin(), mine.end());
    }
    return out;
}

// How many calls of a and b differ in a bit (or in number).
template <int D>
std::size_t differing(const std::vector<std::tuple<std::size_t, std::size_t, Vec<D>, double>>& a,
                      const std::vector<std::tuple<std::size_t, std::size_t, Vec<D>, double>>& b)
{
    if (a.size() != b.size()) return std::max(a.size(), b.size());
    std::size_t differ = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        const auto& [i1, j1, r1, q1] = a[k];
        const auto& [i2, j2, r2, q2] = b[k];
        bool same = i1 == i2 && j1 == j2 && std::memcmp(&q1, &q2, sizeof(double)) == 0;
        for (int c = 0; c < D; ++c) same = same && std::memcmp(&r1[c], &r2[c], sizeof(double)) == 0;
        differ += !same;
    }
    return differ;
}

// The candidate list calls f exactly as the cell scan does (same pairs, order, rij and r2 bits)
// after every particle has moved by up to `move` (in units of the support) from the build.
template <int D>
void compareCandidates(const Vec<D>& lo, const Vec<D>& hi, double support, const std::array<bool, D>& periodic,
                       double move, bool expectRecord, unsigned seed)
{
    std::mt19937 rng(seed);
    CellList<D> cells(lo, hi, support, periodic);
    ParticleSet<D> set = makeSet(cells, 500, rng, false);
    sortByCell(cells, set);
    const double skin = 0.1;
    cells.recordCandidates(set.position, skin);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Vec<D>> x = set.position;
    for (Vec<D>& p : x) {
        Vec<D> d;
        for (int a = 0; a < D; ++a) d[a] = u(rng);
        if (d.norm() > 1.0) d /= d.norm();
        p += move * support * d;   // not wrapped: a jump by the period would record again
    }
    INFO("D = " << D << ", support " << support << ", move " << move << ", periodic x " << periodic[0]);
    CHECK(cells.keepCandidates(x) == expectRecord);
    CHECK(cells.candidatesRecorded());
    const auto listed = calls(cells, x);
    const auto listedFolds = folds(cells, x);
    cells.dropCandidates();
    const auto scanned = calls(cells, x);
    REQUIRE(!listed.empty());
    CHECK(differing<D>(listed, scanned) == 0);
    // foldNeighbours: the same calls, over the list and over the cell scan
    CHECK(differing<D>(listedFolds, listed) == 0);
    CHECK(differing<D>(folds(cells, x), scanned) == 0);
}

} // namespace

TEST_CASE("Cell list: the candidate list and foldNeighbours visit the cell scan's pairs bit for bit", "[neighbour]")
{
    for (const double move : {0.0, 0.02, 0.049}) {   // within skin / 2: the list recorded at the build holds
        compareCandidates<2>(Vec<2>(-0.3, 0.2), Vec<2>(1.7, 0.9), 0.11, {false, false}, move, false, 21);
        compareCandidates<2>(Vec<2>(-0.3, 0.2), Vec<2>(1.7, 0.9), 0.11, {true, true}, move, false, 22);
        compareCandidates<3>(Vec<3>(0.1, -0.5, 0.0), Vec<3>(1.1, 0.5, 0.75), 0.15, {true, false, true}, move, false, 23);
    }
    // Beyond skin / 2 keepCandidates records the list again from the moved positions.
    compareCandidates<2>(Vec<2>(-0.3, 0.2), Vec<2>(1.7, 0.9), 0.11, {true, false}, 0.3, true, 24);
    compareCandidates<3>(Vec<3>(0.1, -0.5, 0.0), Vec<3>(1.1, 0.5, 0.75), 0.15, {false, true, false}, 0.3, true, 25);
    // Fewer than 3 cells along a periodic axis: the same particle seen with two shifts.
    compareCandidates<2>(Vec<2>(0, 0), Vec<2>(1, 1), 0.45, {true, true}, 0.04, false, 26);
    CellList<2> cells(Vec<2>(0, 0), Vec<2>(1, 1), 0.2);
    CHECK_THROWS_WITH(cells.recordCandidates(std::vector<Vec<2>>(3, Vec<2>::Zero()), 0.1),
                      Catch::Contains("positions of the last build"));
    cells.build(std::vector<Vec<2>>(3, Vec<2>::Zero()));
    CHECK_THROWS_WITH(cells.recordCandidates(std::vector<Vec<2>>(3, Vec<2>::Zero()), 0.0), Catch::Contains("skin"));
}
