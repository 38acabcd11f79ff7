// The pair loop of a model: one fold over a tuple of terms, gathered per fluid particle and
// parallelised over particles with OpenMP (no write races); foldPairsWithParts also gives the
// energy budget's per-part rates (stage/energyRole.hpp) from the same walk.
#pragma once
#include "kernel/wendlandC2.hpp"
#include "neighbour/cellList.hpp"
#include "stage/needs.hpp"
#include "stage/stageFields.hpp"

#include <cmath>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

namespace sph {

// The geometry of a pair (i, j) with what `needs` asks for beyond r_ij and grad W: one place for
// both folds below. pair() is false for j = i and beyond the support.
template <int D, Needs needs> class PairGeometryOf {
public:
    explicit PairGeometryOf(const WendlandC2<D>& kernel)
        : kernel_(kernel), support2_(kernel.supportSquared()), eta2_(pairEta2OverH2 * kernel.h() * kernel.h())
    {
    }
    [[nodiscard]] bool pair(std::size_t i, std::size_t j, const Vec<D>& rij, double r2, PairGeometry<D>& g) const
    {
        if (r2 >= support2_ || j == i) return false;
        const double r = std::sqrt(r2);
        g = PairGeometry<D>{j, rij, r2, r, kernel_.gradientFactor(r) * rij, 0.0, 0.0};
        if constexpr (has(needs, Needs::kernelValue)) g.w = kernel_.value(r);
        if constexpr (has(needs, Needs::inverseDistance)) g.invR2 = 1.0 / (r2 + eta2_);
        return true;
    }

private:
    WendlandC2<D> kernel_;   // a copy: its constants stay in the walk's registers
    double support2_, eta2_;
};

template <int D, class... Terms, std::size_t... I>
void foldPairs(const std::tuple<Terms...>& terms, const StageFields<D>& f, const std::vector<Vec<D>>& positions,
               const CellList<D>& cells, const WendlandC2<D>& kernel, Rates<D>& out, std::index_sequence<I...>)
{
    constexpr Needs needs = (Needs::none | ... | Terms::needs);
    const PairGeometryOf<D, needs> geometry(kernel);
    const auto n = static_cast<std::ptrdiff_t>(f.size);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        const auto i = static_cast<std::size_t>(k);
        if (f.kind[i] != Kind::fluid) continue;
        using Sums = std::tuple<typename Terms::Sum...>;
        const Sums sums = cells.foldNeighbours(
            i, positions, Sums{}, [i, f, geometry, terms](Sums& s, std::size_t j, const Vec<D>& rij, double r2) {
                PairGeometry<D> g;
                if (!geometry.pair(i, j, rij, r2, g)) return;
                (std::get<I>(terms).pair(f, i, g, std::get<I>(s)), ...);
            });
        out.dudt[i].setZero();
        out.drhodt[i] = 0.0;
        (std::get<I>(terms).finish(f, i, std::get<I>(sums), out), ...);
    }
}

// The energy parts of Term (a tuple of terms) and whether they are other terms than Term itself.
template <class Term> using PartsOf = decltype(energyPartsOf(std::declval<const Term&>()));
template <class Term> inline constexpr bool splitsIntoParts = requires(const Term& t) { t.energyParts(); };
// A split term whose parts take its own sums (Term::partsShareSums): the parts are finished from
// the term's sums, with nothing summed beside it. Each part's pair() must be the term's.
template <class Term> constexpr bool partsShareSumsOf()
{
    if constexpr (requires { Term::partsShareSums; }) return Term::partsShareSums;
    return false;
}
template <class Term> inline constexpr bool sharesSums = partsShareSumsOf<Term>();
// A split term whose last part is what the others leave of it (Term::lastPartIsRemainder): that
// part is not summed; its rates are the term's minus the other parts'.
template <class Term> constexpr bool remainderOf()
{
    if constexpr (requires { Term::lastPartIsRemainder; }) return Term::lastPartIsRemainder;
    return false;
}
template <class Term> inline constexpr std::size_t summedPartsOf = std::tuple_size_v<PartsOf<Term>> - (remainderOf<Term>() ? 1 : 0);
template <class... P> constexpr Needs needsOfTuple(const std::tuple<P...>*) { return (Needs::none | ... | P::needs); }
template <class Tuple> struct SumsOfTuple;
template <class... P> struct SumsOfTuple<std::tuple<P...>> {
    using type = std::tuple<typename P::Sum...>;
};

// Index of the first energy part of the I-th term among the parts of all terms.
template <class... Terms> constexpr std::size_t firstPartOf(std::size_t term)
{
    constexpr std::array<std::size_t, sizeof...(Terms)> counts{std::tuple_size_v<PartsOf<Terms>>...};
    std::size_t first = 0;
    for (std::size_t k = 0; k < term; ++k) first += counts[k];
    return first;
}

template <int D, std::size_t First, class Parts, class Sums, std::size_t... K>
void pairOfParts(const Parts& parts, const StageFields<D>& f, std::size_t i, const PairGeometry<D>& g, Sums& sums,
                 std::index_sequence<K...>)
{
    (std::get<First + K>(parts).pair(f, i, g, std::get<First + K>(sums)), ...);
}

template <int D, std::size_t First, class Parts, class Sums, std::size_t... K>
void finishParts(const Parts& parts, const StageFields<D>& f, std::size_t i, const Sums& sums, Rates<D>* out,
                 std::index_sequence<K...>)
{
    ((out[First + K].dudt[i].setZero(), out[First + K].drhodt[i] = 0.0), ...);
    (std::get<First + K>(parts).finish(f, i, std::get<First + K>(sums), out[First + K]), ...);
}

template <int D, std::size_t First, class Parts, class Sum, std::size_t... K>
void finishSharedParts(const Parts& parts, const StageFields<D>& f, std::size_t i, const Sum& sum, Rates<D>* out,
                       std::index_sequence<K...>)
{
    static_assert((std::is_same_v<typename std::tuple_element_t<First + K, Parts>::Sum, Sum> && ...),
                  "a term whose parts share its sums needs parts with its Sum");
    ((out[First + K].dudt[i].setZero(), out[First + K].drhodt[i] = 0.0), ...);
    (std::get<First + K>(parts).finish(f, i, sum, out[First + K]), ...);
}

// The remainder part (after `Summed` parts from First): the term's rates at i minus theirs.
template <int D, std::size_t First, std::size_t Summed, class Term, class Sum>
void finishRemainder(const Term& term, const StageFields<D>& f, std::size_t i, const Sum& sum, Rates<D>* out)
{
    Rates<D>& rest = out[First + Summed];
    rest.dudt[i].setZero();
    rest.drhodt[i] = 0.0;
    term.finish(f, i, sum, rest);
    for (std::size_t k = First; k < First + Summed; ++k) {
        rest.dudt[i] -= out[k].dudt[i];
        rest.drhodt[i] -= out[k].drhodt[i];
    }
}

// One neighbour walk giving the model's rates (`out`, bit for bit those of foldPairs) and each
// energy part's rates (`partOut[k]` for the k-th element of `parts`, the terms' energyPartsOf
// concatenated). A term that is its own part is summed once and finished into both; a split
// term's parts are summed beside it, or finished from the term's own sums when they share them
// (sharesSums), and a remainder part is the term's rates less the others' (remainderOf).
template <int D, class... Terms, class Parts, std::size_t... I>
void foldPairsWithParts(const std::tuple<Terms...>& terms, const Parts& parts, const StageFields<D>& f,
                        const std::vector<Vec<D>>& positions, const CellList<D>& cells, const WendlandC2<D>& kernel,
                        Rates<D>& out, Rates<D>* partOut, std::index_sequence<I...>)
{
    constexpr Needs needs = (Needs::none | ... | Terms::needs) | needsOfTuple(static_cast<const Parts*>(nullptr));
    const PairGeometryOf<D, needs> geometry(kernel);
    const auto n = static_cast<std::ptrdiff_t>(f.size);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        const auto i = static_cast<std::size_t>(k);
        if (f.kind[i] != Kind::fluid) continue;
        // The terms' sums and the split terms' parts' sums (the other parts' are not used).
        using Both = std::pair<std::tuple<typename Terms::Sum...>, typename SumsOfTuple<Parts>::type>;
        const Both both = cells.foldNeighbours(
            i, positions, Both{}, [i, f, geometry, terms, parts](Both& s, std::size_t j, const Vec<D>& rij, double r2) {
                PairGeometry<D> g;
                if (!geometry.pair(i, j, rij, r2, g)) return;
                (std::get<I>(terms).pair(f, i, g, std::get<I>(s.first)), ...);
                (
                    [&] {
                        if constexpr (splitsIntoParts<Terms> && !sharesSums<Terms>)
                            pairOfParts<D, firstPartOf<Terms...>(I)>(parts, f, i, g, s.second,
                                                                     std::make_index_sequence<summedPartsOf<Terms>>{});
                    }(),
                    ...);
            });
        const auto& sums = both.first;
        const auto& partSums = both.second;
        out.dudt[i].setZero();
        out.drhodt[i] = 0.0;
        (std::get<I>(terms).finish(f, i, std::get<I>(sums), out), ...);
        (
            [&] {
                constexpr std::size_t first = firstPartOf<Terms...>(I);
                if constexpr (sharesSums<Terms>) {
                    finishSharedParts<D, first>(parts, f, i, std::get<I>(sums), partOut,
                                                std::make_index_sequence<std::tuple_size_v<PartsOf<Terms>>>{});
                } else if constexpr (splitsIntoParts<Terms>) {
                    finishParts<D, first>(parts, f, i, partSums, partOut,
                                          std::make_index_sequence<summedPartsOf<Terms>>{});
                    if constexpr (remainderOf<Terms>())
                        finishRemainder<D, first, summedPartsOf<Terms>>(std::get<I>(terms), f, i, std::get<I>(sums),
                                                                        partOut);
                } else {
                    partOut[first].dudt[i].setZero();
                    partOut[first].drhodt[i] = 0.0;
                    std::get<I>(terms).finish(f, i, std::get<I>(sums), partOut[first]);
                }
            }(),
            ...);
    }
}

} // namespace sph
