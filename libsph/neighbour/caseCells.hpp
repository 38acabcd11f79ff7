// The cell list of a case and the particle order in it, shared by the solver and the
// post-processing utilities, so that both see the same neighbours in the same order (and so
// the same sums): the box is the tank plus its wall layers and one spacing of margin (the
// domain itself on periodic axes), and within a cell the particles go by id.
#pragma once
#include "core/caseDescription.hpp"
#include "core/particleSet.hpp"
#include "neighbour/cellList.hpp"
#include "neighbour/reorder.hpp"

#include <algorithm>
#include <vector>

namespace sph {

template <int D> struct CaseBox {
    Vec<D> lo = Vec<D>::Zero(), hi = Vec<D>::Zero();
    std::array<bool, D> periodic{};
};

// The box fluid particles must stay in: the tank interior plus its wall layers (one spacing of
// margin), exactly the domain on periodic axes.
template <int D> [[nodiscard]] CaseBox<D> caseBox(const CaseDescription& c)
{
    CaseBox<D> box;
    box.periodic = c.periodicAxes<D>();
    for (int a = 0; a < D; ++a) {
        const auto k = static_cast<std::size_t>(a);
        const double margin = c.periodic[k] ? 0.0 : (c.wallLayers + 1) * c.dx;
        box.lo[a] = c.domainMin[k] - margin;
        box.hi[a] = c.domainMax[k] + margin;
    }
    return box;
}

template <int D> [[nodiscard]] CellList<D> caseCellList(const CaseBox<D>& box, double support)
{
    return CellList<D>(box.lo, box.hi, support, box.periodic);
}

// Wraps the positions on periodic axes, sorts the set by cell and by id within a cell, and
// returns the permutation applied (new index k holds old index order[k]).
template <int D> std::vector<std::size_t> sortByCellAndId(ParticleSet<D>& set, CellList<D>& cells)
{
    cells.wrap(set.position);
    cells.build(set.position);
    // Within a cell, particles go by id: the order (and so every sum) then depends only on
    // positions and ids, not on the order before, and a restart repeats the run exactly.
    std::vector<std::size_t> order = cells.permutation();
    const std::vector<std::size_t>& start = cells.cellStart();
    for (std::size_t c = 0; c + 1 < start.size(); ++c)
        std::sort(order.begin() + static_cast<std::ptrdiff_t>(start[c]),
                  order.begin() + static_cast<std::ptrdiff_t>(start[c + 1]),
                  [&set](std::size_t a, std::size_t b) { return set.id[a] < set.id[b]; });
    reorder(set, order);
    return order;
}

} // namespace sph
