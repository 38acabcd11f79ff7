// CellList<D>: cell-linked list over a box [lo, hi] with optional periodic axes. build() counting-
// sorts the particles by cell; forEachNeighbour() then walks the 3^D cells as contiguous index ranges,
// or the candidate list of those cells that recordCandidates() keeps (the same pairs, in the same order).
#pragma once
#include "core/error.hpp"
#include "core/vec.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace sph {

// Usage: build(set.position); reorder(set, permutation()) (neighbour/reorder.hpp, or sortByCell);
// then forEachNeighbour(i, set.position, f) for the sorted set. Indices are local to the set; the
// box may be a sub-domain (an MPI rank with its halo): nothing here assumes global numbering.
//
// Periodic axes: the period is hi - lo exactly and must exceed 2 * support (the minimum image is
// then unique). Positions on a periodic axis must lie in [lo, hi] (see wrap()); build() throws
// otherwise. Fewer than 3 cells along a periodic axis are handled: each image is then visited
// with its own shift and the distance test keeps the one within the support.
// Non-periodic axes: particles outside [lo, hi] are clamped into the boundary cell (still exact).
template <int D> class CellList {
    static_assert(D == 2 || D == 3, "CellList is defined for D = 2 and D = 3");

  public:
    static constexpr std::size_t maxCells = std::size_t(1) << 27;

    CellList(const Vec<D>& lo, const Vec<D>& hi, double support, const std::array<bool, D>& periodic = {})
        : lo_(lo), hi_(hi), support_(support), support2_(support * support), periodic_(periodic)
    {
        if (!(support > 0.0) || !std::isfinite(support)) {
            throw Error("CellList: support radius must be positive and finite, got " + str(support));
        }
        std::size_t cells = 1;
        for (int a = 0; a < D; ++a) {
            const double length = hi[a] - lo[a];
            if (!std::isfinite(lo[a]) || !std::isfinite(hi[a]) || !(length >= 0.0)) {
                throw Error("CellList: box must have finite lo <= hi, got axis " + axisName(a) + " [" +
                            str(lo[a]) + ", " + str(hi[a]) + "]");
            }
            if (periodic[a] && !(length > 2.0 * support)) {
                throw Error("CellList: periodic axis " + axisName(a) + " has period " + str(length) +
                            ", which must exceed twice the support radius (2 x " + str(support) + ")");
            }
            // The margin keeps a pair at r < support within adjacent cells despite round-off.
            const double ratio = length / (support * (1.0 + 1e-9));
            n_[a] = ratio < 1.0 ? 1 : int(std::min(ratio, double(maxCells) + 1.0));
            cells *= std::size_t(n_[a]);
            if (cells > maxCells) {
                throw Error("CellList: the box holds more than " + std::to_string(maxCells) +
                            " cells of the support size; use a tighter box");
            }
        }
        for (int a = 0; a < 3; ++a) {
            const double length = a < D ? hi[a] - lo[a] : 0.0;
            setAxis(a, length, a < D && periodic[a]);
        }
        cellCount_ = cells;
        cellStart_.assign(cellCount_ + 1, 0);
        fillShiftVectors();
    }

    // Counting sort by cell: permutation()[new] = old, stable within a cell; cellStart() has
    // ncells + 1 offsets into the sorted order.
    void build(const std::vector<Vec<D>>& positions)
    {
        const std::size_t n = positions.size();
        listed_ = false;
        oldCell_.resize(n);
        cellStart_.assign(cellCount_ + 1, 0);
        for (std::size_t k = 0; k < n; ++k) {
            const std::uint32_t c = checkedCell(positions[k], k);
            oldCell_[k] = c;
            ++cellStart_[c + 1];
        }
        for (std::size_t c = 0; c < cellCount_; ++c)
            cellStart_[c + 1] += cellStart_[c];
        cursor_.assign(cellStart_.begin(), cellStart_.end() - 1);
        permutation_.resize(n);
        sortedCell_.resize(n);
        for (std::size_t k = 0; k < n; ++k) {
            const std::uint32_t c = oldCell_[k];
            const std::size_t dst = cursor_[c]++;
            permutation_[dst] = k;
            sortedCell_[dst] = c;
        }
    }

    // Calls f(j, rij, r2) for every j with |r_i - r_j| < support (minimum image), j == i included
    // (rij = 0). rij = r_i - r_j + periodic shift. `positions` is the sorted set's position array.
    template <class F> void forEachNeighbour(std::size_t i, const std::vector<Vec<D>>& positions, F&& f) const
    {
        // One loop calls f (so that the compiler inlines it once): over the recorded candidates,
        // or over the cell scan's hits gathered first.
        const Candidates c = candidatesOf(i, positions);
        walk(i, positions, c.index, c.shift, c.begin, c.end, f);
    }

    // forEachNeighbour as a fold: f(acc, j, rij, r2) for the same pairs in the same order, from
    // `acc`; returns the result. In 2D the sums live in the walk's own frame, where the compiler
    // keeps them in registers (a sum reached through the caller's frame is loaded and stored at
    // every pair, and so is everything the compiler cannot prove it does not alias). In 3D the
    // walk adds into sums of this frame by reference, as forEachNeighbour: held in the walk, the
    // Vec<3> sums (two SSE2 lanes and one) ran the 3D dam break 6-8 % slower.
    template <class Acc, class F>
    [[nodiscard]] Acc foldNeighbours(std::size_t i, const std::vector<Vec<D>>& positions, const Acc& acc, F&& f) const
    {
        const Candidates c = candidatesOf(i, positions);
        if constexpr (D == 3) {
            Acc sums = acc;
            auto add = [&](std::size_t j, const Vec<D>& d, double r2) { f(sums, j, d, r2); };
            walk(i, positions, c.index, c.shift, c.begin, c.end, add);
            return sums;
        } else {
            Acc result;
            walkFold(i, positions, c.index, c.shift, c.begin, c.end, acc, result, f);
            return result;
        }
    }

    // The candidate list (a Verlet list over these cells): for every particle, the candidates the
    // cell scan visits within support * (1 + skin) of the positions given, in the scan's order.
    // forEachNeighbour then walks that list with the same support test, so it calls f for the same
    // pairs in the same order with the same rij and r2 as the cell scan, as long as no particle
    // has moved by skin * support / 2 or more since: keepCandidates() checks that and records the
    // list again from the current positions (with the same cells) when it fails. build() drops it.
    void recordCandidates(const std::vector<Vec<D>>& positions, double skin)
    {
        if (!(skin > 0.0) || !std::isfinite(skin)) throw Error("CellList: the candidate skin must be positive, got " + str(skin));
        if (positions.size() != sortedCell_.size() || positions.size() >= std::size_t(UINT32_MAX)) {
            throw Error("CellList: recordCandidates needs the positions of the last build (below 2^32 particles)");
        }
        skin_ = skin;
        listed_ = false;
        reference_ = positions;
        bool periodicAxis = false;
        for (int a = 0; a < D; ++a) periodicAxis = periodicAxis || periodic_[a];
        const std::size_t n = positions.size();
        const double outer = support_ * (1.0 + skin);
        const double outer2 = outer * outer;
        const auto m = static_cast<std::ptrdiff_t>(n);
        listStart_.assign(n + 1, 0);
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t k = 0; k < m; ++k) {
            const auto i = static_cast<std::size_t>(k);
            std::size_t count = 0;
            collect(i, positions, outer2, [&](std::size_t, unsigned) { ++count; });
            listStart_[i + 1] = count;
        }
        for (std::size_t i = 0; i < n; ++i) listStart_[i + 1] += listStart_[i];
        listIndex_.resize(listStart_[n]);
        listShift_.resize(periodicAxis ? listStart_[n] : 0);
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t k = 0; k < m; ++k) {
            const auto i = static_cast<std::size_t>(k);
            std::size_t at = listStart_[i];
            collect(i, positions, outer2, [&](std::size_t j, unsigned code) {
                listIndex_[at] = std::uint32_t(j);
                if (periodicAxis) listShift_[at] = std::uint8_t(code);
                ++at;
            });
        }
        listed_ = true;
        ++records_;
    }

    // Keeps the candidate list valid for `positions` (the same particles, in the order of the last
    // build): records it again when a particle has moved skin * support / 2 or more (or by a
    // non-finite amount) since it was recorded. Returns whether it recorded.
    bool keepCandidates(const std::vector<Vec<D>>& positions)
    {
        if (!listed_) return false;
        if (positions.size() == reference_.size()) {
            const auto m = static_cast<std::ptrdiff_t>(positions.size());
            double largest2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : largest2)
            for (std::ptrdiff_t k = 0; k < m; ++k) {
                const double d2 = (positions[std::size_t(k)] - reference_[std::size_t(k)]).squaredNorm();
                largest2 = std::isfinite(d2) ? std::max(largest2, d2) : HUGE_VAL;
            }
            // 2 |d| < skin support (with a margin for round-off): no pair beyond the recorded
            // radius can have come within the support.
            const double allowed = 0.5 * skin_ * support_ * (1.0 - 1e-6);
            if (largest2 < allowed * allowed) return false;
        }
        recordCandidates(positions, skin_);
        return true;
    }
    void dropCandidates() { listed_ = false; }
    [[nodiscard]] bool candidatesRecorded() const { return listed_; }
    [[nodiscard]] std::size_t candidateCount() const { return listed_ ? listIndex_.size() : 0; }
    [[nodiscard]] std::size_t candidateRecords() const { return records_; }   // since construction

    // The same for an arbitrary point x (probes, wall filling): x is wrapped first on periodic axes,
    // and rij = x - r_j + shift.
    template <class F>
    void forEachNeighbourOf(const Vec<D>& x, const std::vector<Vec<D>>& positions, F&& f) const
    {
        assert(positions.size() == sortedCell_.size());
        Vec<D> y = x;
        wrap(y);
        visit(cellIndex(y), y, [&](std::size_t b, std::size_t e, const Vec<D>& xs, unsigned) {
            scan(b, e, xs, positions.data(), f);
        });
    }

    // Maps the periodic coordinates into [lo, hi]; other coordinates are left alone.
    void wrap(Vec<D>& x) const
    {
        for (int a = 0; a < D; ++a) {
            if (!periodic_[a] || (x[a] >= lo_[a] && x[a] <= hi_[a])) continue;
            const double length = period_[a];
            x[a] -= length * std::floor((x[a] - lo_[a]) / length);
            if (x[a] < lo_[a]) x[a] = lo_[a];
            if (x[a] > hi_[a]) x[a] = hi_[a];
        }
    }
    void wrap(std::vector<Vec<D>>& positions) const
    {
        std::for_each(positions.begin(), positions.end(), [this](Vec<D>& x) { wrap(x); });
    }

    // Linear cell of a point (x fastest), clamped into the box on every axis.
    [[nodiscard]] std::size_t cellIndex(const Vec<D>& x) const
    {
        std::size_t c = 0;
        std::size_t stride = 1;
        for (int a = 0; a < D; ++a) {
            const double t = (x[a] - lo_[a]) * invWidth_[a];
            const int last = n_[a] - 1;
            const int ca = !(t > 0.0) ? 0 : (t >= double(last) ? last : int(t)); // NaN -> 0
            c += std::size_t(ca) * stride;
            stride *= std::size_t(n_[a]);
        }
        return c;
    }

    [[nodiscard]] const std::vector<std::size_t>& permutation() const { return permutation_; }
    [[nodiscard]] const std::vector<std::size_t>& cellStart() const { return cellStart_; }
    [[nodiscard]] std::size_t cellOf(std::size_t i) const { return sortedCell_[i]; } // sorted index
    [[nodiscard]] std::size_t size() const { return sortedCell_.size(); }            // at last build
    [[nodiscard]] std::size_t cellCount() const { return cellCount_; }
    [[nodiscard]] int cellsAlong(int axis) const { return n_[axis]; }
    [[nodiscard]] double cellSize(int axis) const { return period_[axis] / n_[axis]; } // box length / cells
    [[nodiscard]] double support() const { return support_; }
    [[nodiscard]] const Vec<D>& lo() const { return lo_; }
    [[nodiscard]] const Vec<D>& hi() const { return hi_; }
    [[nodiscard]] bool periodic(int axis) const { return periodic_[axis]; }

  private:
    // A run of consecutive cells along one axis, seen with one periodic shift (added to r_i).
    struct Segment {
        int first = 0;
        int last = 0;
        double shift = 0.0;
    };
    // The up to 3 segments covering offsets -1, 0, +1 from one cell coordinate.
    struct AxisSteps {
        std::array<Segment, 3> segment{};
        int count = 0;
    };

    // Per-axis tables: cell width and, for every cell coordinate, the segments of offsets -1, 0, 1.
    void setAxis(int a, double length, bool periodic)
    {
        const int n = n_[a];
        invWidth_[a] = n == 1 ? 0.0 : double(n) / length;
        period_[a] = length;
        steps_[a].assign(std::size_t(n), AxisSteps{});
        for (int c = 0; c < n; ++c) {
            AxisSteps& s = steps_[a][std::size_t(c)];
            for (int o = -1; o <= 1; ++o) {
                int m = c + o;
                double shift = 0.0;
                if (m < 0 || m >= n) {
                    if (!periodic) continue;
                    shift = m < 0 ? length : -length; // the image of r_j is r_j -/+ L
                    m = m < 0 ? m + n : m - n;
                }
                Segment* back = s.count > 0 ? &s.segment[std::size_t(s.count - 1)] : nullptr;
                if (back && back->shift == shift && back->last + 1 == m) {
                    back->last = m;
                } else {
                    s.segment[std::size_t(s.count++)] = Segment{m, m, shift};
                }
            }
        }
    }

    // Calls range(begin, end, xs, code) for every run of candidates [begin, end) in the 3^D cells
    // around `cell`, in the scan's order: xs = xi + the run's periodic shift, code its shift per
    // axis (2 bits each: 0 none, 1 +period, 2 -period; see shiftOf).
    template <class R> void visit(std::size_t cell, const Vec<D>& xi, R&& range) const
    {
        const std::size_t nx = std::size_t(n_[0]);
        const std::size_t ny = std::size_t(n_[1]);
        const std::size_t rest = cell / nx;
        const AxisSteps& sx = steps_[0][cell % nx];
        const AxisSteps& sy = steps_[1][rest % ny];
        const AxisSteps& sz = steps_[2][rest / ny];
        const std::size_t* start = cellStart_.data();
        for (int a = 0; a < sz.count; ++a) {
            const Segment& gz = sz.segment[a];
            for (int z = gz.first; z <= gz.last; ++z) {
                for (int b = 0; b < sy.count; ++b) {
                    const Segment& gy = sy.segment[b];
                    for (int y = gy.first; y <= gy.last; ++y) {
                        const std::size_t row = (std::size_t(z) * ny + std::size_t(y)) * nx;
                        for (int c = 0; c < sx.count; ++c) {
                            const Segment& gx = sx.segment[c];
                            Vec<D> xs = xi;
                            xs[0] += gx.shift;
                            xs[1] += gy.shift;
                            if constexpr (D == 3) xs[2] += gz.shift;
                            const unsigned code = shiftCode(0, gx.shift) | shiftCode(1, gy.shift) << 2 |
                                                  shiftCode(2, gz.shift) << 4;
                            range(start[row + std::size_t(gx.first)], start[row + std::size_t(gx.last) + 1], xs,
                                  code);
                        }
                    }
                }
            }
        }
    }

    // One contiguous range of candidates, in chunks: a branch-free pass keeps the hits, then f runs
    // over them. This avoids a mispredicted branch per candidate (about 2x faster for light f).
    template <class F>
    void scan(std::size_t begin, std::size_t end, const Vec<D>& xs, const Vec<D>* p, F& f) const
    {
        constexpr std::size_t chunk = 64;
        std::array<std::size_t, chunk> hit;
        std::array<double, chunk> hitR2;
        const double s2 = support2_;
        for (std::size_t j0 = begin; j0 < end; j0 += chunk) {
            const std::size_t j1 = std::min(end, j0 + chunk);
            std::size_t m = 0;
            for (std::size_t j = j0; j < j1; ++j) {
                const double r2 = (xs - p[j]).squaredNorm();
                hit[m] = j;
                hitR2[m] = r2;
                m += r2 < s2;
            }
            for (std::size_t k = 0; k < m; ++k) {
                const std::size_t j = hit[k];
                const Vec<D> d = xs - p[j];
                f(j, d, hitR2[k]);
            }
        }
    }

    [[nodiscard]] unsigned shiftCode(int a, double shift) const
    {
        return shift == 0.0 ? 0u : (shift == period_[std::size_t(a)] ? 1u : 2u);
    }
    [[nodiscard]] double shiftOf(int a, unsigned code) const
    {
        const unsigned c = (code >> (2 * a)) & 3u;
        return c == 0 ? 0.0 : (c == 1 ? period_[std::size_t(a)] : -period_[std::size_t(a)]);
    }
    void fillShiftVectors()
    {
        for (unsigned code = 0; code < shiftVector_.size(); ++code)
            for (int a = 0; a < D; ++a) shiftVector_[code][a] = shiftOf(a, code);
    }

    // The cell scan's candidates j of particle i within sqrt(radius2), in the scan's order: add(j, code).
    template <class A>
    void collect(std::size_t i, const std::vector<Vec<D>>& positions, double radius2, A&& add) const
    {
        const Vec<D>* p = positions.data();
        visit(sortedCell_[i], positions[i], [&](std::size_t b, std::size_t e, const Vec<D>& xs, unsigned code) {
            for (std::size_t j = b; j < e; ++j)
                if ((xs - p[j]).squaredNorm() < radius2) add(j, code);
        });
    }


    // f over the candidates index[begin, end) of particle i with the support test: rij, r2 and the
    // order exactly as the cell scan's (scan()). Out of line, like scan(): f's terms are inlined
    // here with a budget of their own.
    template <class F>
    [[gnu::noinline, gnu::flatten]] void walk(std::size_t i, const std::vector<Vec<D>>& positions, const std::uint32_t* index,
                                const std::uint8_t* shift, std::size_t begin, std::size_t end, F& f) const
    {
        const Vec<D>* p = positions.data();
        const double s2 = support2_;
        const Vec<D>& xi = positions[i];
        // xi + the candidate's periodic shift, added as visit() adds it (the zero shift too: -0
        // becomes +0), from the table of shift vectors by code.
        for (std::size_t k = begin; k < end; ++k) {
            const std::size_t j = index[k];
            const Vec<D> d = Vec<D>(xi + shiftVector_[shift ? shift[k] : 0u]) - p[j];
            const double r2 = d.squaredNorm();
            if (r2 < s2) f(j, d, r2);
        }
    }

    // The candidates [begin, end) of `index` (and their periodic codes, or none) that a walk of
    // particle i visits: the recorded list's, or the cell scan's hits gathered first.
    struct Candidates {
        const std::uint32_t* index;
        const std::uint8_t* shift;
        std::size_t begin, end;
    };
    [[nodiscard]] Candidates candidatesOf(std::size_t i, const std::vector<Vec<D>>& positions) const
    {
        assert(positions.size() == sortedCell_.size() && i < positions.size());
        Candidates c{listIndex_.data(), listShift_.empty() ? nullptr : listShift_.data(), 0, 0};
        if (listed_) {
            c.begin = listStart_[i];
            c.end = listStart_[i + 1];
        } else {
            c.end = gatherHits(i, positions, c.index, c.shift);
        }
        return c;
    }

    // walk() as a fold (foldNeighbours): the sums in a local, copied out once.
    template <class Acc, class F>
    [[gnu::noinline, gnu::flatten]] void walkFold(std::size_t i, const std::vector<Vec<D>>& positions,
                                                const std::uint32_t* index, const std::uint8_t* shift,
                                                std::size_t begin, std::size_t end, const Acc& init, Acc& result,
                                                F& f) const
    {
        const Vec<D>* p = positions.data();
        const double s2 = support2_;
        const Vec<D> xi = positions[i];
        Acc acc = init;
        F local = f;   // what f captures, in this frame too
        for (std::size_t k = begin; k < end; ++k) {
            const std::size_t j = index[k];
            const Vec<D> d = Vec<D>(xi + shiftVector_[shift ? shift[k] : 0u]) - p[j];
            const double r2 = d.squaredNorm();
            if (r2 < s2) local(acc, j, d, r2);
        }
        result = acc;
    }

    // Without a candidate list: the cell scan's hits of particle i (r < support), in the scan's
    // order, in a per-thread buffer; returns their count. Kept out of line so that
    // forEachNeighbour stays small enough for the compiler to inline f into it.
    [[gnu::noinline]] std::size_t gatherHits(std::size_t i, const std::vector<Vec<D>>& positions,
                                             const std::uint32_t*& index, const std::uint8_t*& shift) const
    {
        thread_local std::vector<std::uint32_t> hits;
        thread_local std::vector<std::uint8_t> codes;
        hits.clear();
        codes.clear();
        collect(i, positions, support2_, [&](std::size_t j, unsigned code) {
            hits.push_back(std::uint32_t(j));
            codes.push_back(std::uint8_t(code));
        });
        index = hits.data();
        shift = codes.data();
        return hits.size();
    }

    [[nodiscard]] std::uint32_t checkedCell(const Vec<D>& x, std::size_t k) const
    {
        for (int a = 0; a < D; ++a) {
            const bool ok = periodic_[a] ? (x[a] >= lo_[a] && x[a] <= hi_[a]) : std::isfinite(x[a]);
            if (!ok) {
                std::ostringstream os;
                os << "CellList: particle " << k << " at (" << x.transpose() << ") ";
                if (periodic_[a]) {
                    os << "lies outside the periodic range [" << lo_[a] << ", " << hi_[a] << "] of axis "
                       << axisName(a) << "; wrap positions into the box first";
                } else {
                    os << "has a non-finite coordinate";
                }
                throw Error(os.str());
            }
        }
        return std::uint32_t(cellIndex(x));
    }

    static std::string axisName(int a) { return std::string(1, char('x' + a)); }
    static std::string str(double v)
    {
        std::ostringstream os;
        os << v;
        return os.str();
    }

    Vec<D> lo_;
    Vec<D> hi_;
    double support_;
    double support2_;
    std::array<bool, D> periodic_;
    std::array<int, 3> n_{1, 1, 1};
    std::array<double, 3> invWidth_{0.0, 0.0, 0.0};
    std::array<double, 3> period_{0.0, 0.0, 0.0}; // hi - lo per axis
    std::array<std::vector<AxisSteps>, 3> steps_;
    std::size_t cellCount_ = 1;

    std::vector<std::size_t> cellStart_;
    std::vector<std::size_t> permutation_;
    std::vector<std::uint32_t> sortedCell_;
    std::vector<std::uint32_t> oldCell_; // scratch for build()
    std::vector<std::size_t> cursor_;    // scratch for build()

    // The candidate list (recordCandidates): CSR offsets per particle, indices, shift codes (only
    // with a periodic axis), the positions it was recorded at.
    bool listed_ = false;
    double skin_ = 0.0;
    std::size_t records_ = 0;
    std::vector<std::size_t> listStart_;
    std::vector<std::uint32_t> listIndex_;
    std::vector<std::uint8_t> listShift_;
    std::vector<Vec<D>> reference_;
    std::array<Vec<D>, 64> shiftVector_;   // shiftVector_[code][a] = shiftOf(a, code)
};

// Compiled in cellList.cpp (the member templates, such as forEachNeighbour, where they are used).
extern template class CellList<2>;
extern template class CellList<3>;

} // namespace sph
