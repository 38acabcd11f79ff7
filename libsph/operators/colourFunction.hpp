// The SPH colour function C(x) = sum_j W(x - x_j) V_j over the fluid particles (Shepard-type
// colour: ~1 inside the fluid, ~0.5 on a flat free surface, 0 beyond 2h) sampled on a regular grid.
#pragma once
#include "kernel/wendlandC2.hpp"
#include "neighbour/cellList.hpp"
#include "stage/stageFields.hpp"

#include <array>
#include <vector>

namespace sph {

// Point values on the nodes origin + (i, j, k) spacing, i fastest.
template <int D> struct ScalarGrid {
    Vec<D> origin = Vec<D>::Zero();
    double spacing = 0.0;
    std::array<int, D> count{};
    std::vector<double> values;

    [[nodiscard]] std::size_t size() const
    {
        std::size_t n = 1;
        for (int c : count) n *= static_cast<std::size_t>(c);
        return n;
    }
    [[nodiscard]] Vec<D> node(std::size_t index) const
    {
        Vec<D> x = origin;
        for (int a = 0; a < D; ++a) {
            x[a] += spacing * static_cast<double>(index % static_cast<std::size_t>(count[a]));
            index /= static_cast<std::size_t>(count[a]);
        }
        return x;
    }
};

// The grid of spacing `spacing` covering the bounding box of the fluid particles plus `margin`
// on every side (nodes on both margins included), values unset. Throws when there is no fluid.
template <int D>
[[nodiscard]] ScalarGrid<D> gridAroundFluid(const StageFields<D>& f, double spacing, double margin);

// C(x) = sum_j W(x - x_j) V_j over the particles of kind `kind` of the cell-sorted set `f`.
template <int D>
[[nodiscard]] double colourAt(const StageFields<D>& f, const std::vector<Vec<D>>& positions, const CellList<D>& cells,
                              const WendlandC2<D>& kernel, const Vec<D>& x, Kind kind);

// Fills grid.values with C(x) of the fluid particles, plus that of the wall particles when
// `withWalls` (the walls then fill in the colour the fluid lacks along them).
template <int D>
void sampleColour(const StageFields<D>& f, const std::vector<Vec<D>>& positions, const CellList<D>& cells,
                  const WendlandC2<D>& kernel, ScalarGrid<D>& grid, bool withWalls = false);

} // namespace sph
