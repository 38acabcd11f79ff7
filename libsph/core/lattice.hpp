// The Cartesian lattice of caseSetup: particle centres at min + (i + 1/2) dx inside the
// domain, and wall layers beyond each non-periodic face, anchored on that face.
#pragma once
#include "core/vec.hpp"

#include <array>
#include <vector>

namespace sph {

struct AxisLattice {
    std::vector<double> coordinates;  // wall layers below, interior, wall layers above
    std::size_t firstInterior = 0;    // coordinates[firstInterior, lastInterior) lie inside
    std::size_t lastInterior = 0;
};

// More nodes along one axis than any machine holds particles for.
inline constexpr double maxLatticeNodesPerAxis = 1e9;

// Interior nodes: floor(extent/dx) of them from `lo` (extent not a multiple of dx leaves a
// gap below `hi`). With `layers` > 0, that many wall nodes outside each face. Throws sph::Error
// when the count is not a number in [0, maxLatticeNodesPerAxis] (dx = 1e-100) or `layers` exceeds it.
[[nodiscard]] AxisLattice axisLattice(double lo, double hi, double dx, int layers);

// Calls f(point, interior) for every node of the tensor-product lattice, where interior
// means every coordinate is an interior one.
template <int D, class F> void forEachLatticeNode(const std::array<AxisLattice, D>& axes, F&& f)
{
    std::array<std::size_t, D> index{};
    while (true) {
        Vec<D> r;
        bool interior = true;
        for (int a = 0; a < D; ++a) {
            r[a] = axes[a].coordinates[index[a]];
            interior = interior && index[a] >= axes[a].firstInterior && index[a] < axes[a].lastInterior;
        }
        f(r, interior);
        int a = 0;
        while (a < D && ++index[a] == axes[a].coordinates.size()) index[a++] = 0;
        if (a == D) return;
    }
}

} // namespace sph
