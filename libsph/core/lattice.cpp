// Lattice coordinates along one axis.
#include "core/lattice.hpp"

#include "core/error.hpp"

#include <cmath>
#include <sstream>

namespace sph {

AxisLattice axisLattice(double lo, double hi, double dx, int layers)
{
    AxisLattice axis;
    // Range-checked before the conversion to an integer (undefined for a value out of range).
    const double count = std::floor((hi - lo) / dx * (1.0 + 1e-12) + 1e-9);
    if (!(count >= 0.0 && count <= maxLatticeNodesPerAxis) || layers < 0 || layers > maxLatticeNodesPerAxis) {
        std::ostringstream what;
        what << "a lattice of spacing dx = " << dx << " from " << lo << " to " << hi << " with " << layers
             << " wall layers has " << count << " interior nodes along an axis; at most "
             << maxLatticeNodesPerAxis << " fit in memory";
        throw Error(what.str());
    }
    const auto n = static_cast<std::size_t>(count);
    axis.coordinates.reserve(n + 2 * static_cast<std::size_t>(layers));
    for (int k = layers - 1; k >= 0; --k) axis.coordinates.push_back(lo - (k + 0.5) * dx);
    axis.firstInterior = axis.coordinates.size();
    for (std::size_t i = 0; i < n; ++i) axis.coordinates.push_back(lo + (static_cast<double>(i) + 0.5) * dx);
    axis.lastInterior = axis.coordinates.size();
    for (int k = 0; k < layers; ++k) axis.coordinates.push_back(hi + (k + 0.5) * dx);
    return axis;
}

} // namespace sph
