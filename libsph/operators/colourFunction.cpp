// Colour function on a grid (freeSurfaceExtract's contour).
#include "operators/colourFunction.hpp"

#include "core/error.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>

namespace sph {

template <int D> ScalarGrid<D> gridAroundFluid(const StageFields<D>& f, double spacing, double margin)
{
    if (!(spacing > 0.0) || !std::isfinite(spacing))
        throw Error("colour grid: spacing must be positive and finite, got " + std::to_string(spacing));
    Vec<D> lo = Vec<D>::Constant(std::numeric_limits<double>::infinity());
    Vec<D> hi = -lo;
    std::size_t fluid = 0;
    for (std::size_t i = 0; i < f.size; ++i) {
        if (f.kind[i] != Kind::fluid) continue;
        lo = lo.cwiseMin(f.position[i]);
        hi = hi.cwiseMax(f.position[i]);
        ++fluid;
    }
    if (fluid == 0) throw Error("colour grid: there are no fluid particles");
    ScalarGrid<D> grid;
    grid.spacing = spacing;
    grid.origin = lo - Vec<D>::Constant(margin);
    // Counted in doubles first: a particle far from the rest (a run that blew up) or a tiny
    // spacing would overflow an int, and such a grid would not fit in memory anyway.
    if (!(spacing > 0.0)) throw Error("colour grid: the spacing must be positive, got " + std::to_string(spacing));
    constexpr double maxNodes = 1e9;
    double nodes = 1.0;
    for (int a = 0; a < D; ++a) {
        const double count = std::ceil((hi[a] - lo[a] + 2.0 * margin) / spacing - 1e-9) + 1.0;
        nodes *= count;
        if (!std::isfinite(count) || !(nodes <= maxNodes)) {
            std::ostringstream what;
            what << std::setprecision(6) << "colour grid: the fluid spans " << hi[a] - lo[a] << " m along "
                 << "xyz"[a] << " (from " << lo[a] << " to " << hi[a] << "), more than 1e9 grid nodes at spacing "
                 << spacing << " m; a particle far from the rest of the fluid?";
            throw Error(what.str());
        }
        grid.count[a] = static_cast<int>(count);
    }
    return grid;
}

template <int D>
double colourAt(const StageFields<D>& f, const std::vector<Vec<D>>& positions, const CellList<D>& cells,
                const WendlandC2<D>& kernel, const Vec<D>& x, Kind kind)
{
    const double support2 = kernel.supportSquared();
    double c = 0.0;
    cells.forEachNeighbourOf(x, positions, [&](std::size_t j, const Vec<D>&, double r2) {
        if (r2 < support2 && f.kind[j] == kind) c += kernel.value(std::sqrt(r2)) * f.volume[j];
    });
    return c;
}

template <int D>
void sampleColour(const StageFields<D>& f, const std::vector<Vec<D>>& positions, const CellList<D>& cells,
                  const WendlandC2<D>& kernel, ScalarGrid<D>& grid, bool withWalls)
{
    const std::size_t n = grid.size();
    grid.values.assign(n, 0.0);
    const double support2 = kernel.supportSquared();
    const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < count; ++k) {
        const auto index = static_cast<std::size_t>(k);
        double c = 0.0;
        cells.forEachNeighbourOf(grid.node(index), positions, [&](std::size_t j, const Vec<D>&, double r2) {
            if (r2 < support2 && (withWalls || f.kind[j] == Kind::fluid)) c += kernel.value(std::sqrt(r2)) * f.volume[j];
        });
        grid.values[index] = c;
    }
}

template ScalarGrid<2> gridAroundFluid<2>(const StageFields<2>&, double, double);
template ScalarGrid<3> gridAroundFluid<3>(const StageFields<3>&, double, double);
template double colourAt<2>(const StageFields<2>&, const std::vector<Vec<2>>&, const CellList<2>&,
                            const WendlandC2<2>&, const Vec<2>&, Kind);
template double colourAt<3>(const StageFields<3>&, const std::vector<Vec<3>>&, const CellList<3>&,
                            const WendlandC2<3>&, const Vec<3>&, Kind);
template void sampleColour<2>(const StageFields<2>&, const std::vector<Vec<2>>&, const CellList<2>&,
                              const WendlandC2<2>&, ScalarGrid<2>&, bool);
template void sampleColour<3>(const StageFields<3>&, const std::vector<Vec<3>>&, const CellList<3>&,
                              const WendlandC2<3>&, ScalarGrid<3>&, bool);

} // namespace sph
