// The pair loop of a model: one fold over a tuple of terms, gathered per fluid particle and
// parallelised over particles with OpenMP (no write races). With PerTerm the I-th term finishes
// into out[I] (the energy budget's per-part rates, stage/energyRole.hpp); otherwise every term
// finishes into out[0] (the model's rates).
#pragma once
#include "kernel/wendlandC2.hpp"
#include "neighbour/cellList.hpp"
#include "stage/needs.hpp"
#include "stage/stageFields.hpp"

#include <cmath>
#include <cstddef>
#include <tuple>
#include <utility>

namespace sph {

template <int D, bool PerTerm, class... Terms, std::size_t... I>
void foldPairs(const std::tuple<Terms...>& terms, const StageFields<D>& f, const std::vector<Vec<D>>& positions,
               const CellList<D>& cells, const WendlandC2<D>& kernel, Rates<D>* out, std::index_sequence<I...>)
{
    constexpr Needs needs = (Needs::none | ... | Terms::needs);
    constexpr bool wantsKernelValue = has(needs, Needs::kernelValue);
    constexpr bool wantsInverseDistance = has(needs, Needs::inverseDistance);
    const auto n = static_cast<std::ptrdiff_t>(f.size);
    const double support2 = kernel.supportSquared();
    const double eta2 = pairEta2OverH2 * kernel.h() * kernel.h();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        const auto i = static_cast<std::size_t>(k);
        if (f.kind[i] != Kind::fluid) continue;
        std::tuple<typename Terms::Sum...> sums{};
        cells.forEachNeighbour(i, positions, [&](std::size_t j, const Vec<D>& rij, double r2) {
            if (r2 >= support2 || j == i) return;
            const double r = std::sqrt(r2);
            PairGeometry<D> g{j, rij, r2, kernel.gradientFactor(r) * rij, 0.0, 0.0};
            if constexpr (wantsKernelValue) g.w = kernel.value(r);
            if constexpr (wantsInverseDistance) g.invR2 = 1.0 / (r2 + eta2);
            (std::get<I>(terms).pair(f, i, g, std::get<I>(sums)), ...);
        });
        if constexpr (PerTerm) {
            ((out[I].dudt[i].setZero(), out[I].drhodt[i] = 0.0), ...);
            (std::get<I>(terms).finish(f, i, std::get<I>(sums), out[I]), ...);
        } else {
            out->dudt[i].setZero();
            out->drhodt[i] = 0.0;
            (std::get<I>(terms).finish(f, i, std::get<I>(sums), *out), ...);
        }
    }
}

} // namespace sph
