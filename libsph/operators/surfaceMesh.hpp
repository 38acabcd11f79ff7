// SurfaceMesh<D>: a contour of a grid field as plain arrays, segments in 2D (D = 2 vertices per
// cell) and triangles in 3D (D = 3): its measure (length / area) and removal of cells, so the
// numerics can trim a contour without VTK (io/surfaceOutput.hpp makes and writes it).
#pragma once
#include "core/vec.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace sph {

template <int D> struct SurfaceMesh {
    std::vector<Vec<D>> points;
    std::vector<std::array<std::int64_t, D>> cells;   // indices into points
};

// Total length (2D) or area (3D) of the cells.
template <int D> [[nodiscard]] double measure(const SurfaceMesh<D>& mesh);

// Keeps the cells whose vertices all satisfy keep(point); unused points are dropped.
template <int D>
[[nodiscard]] SurfaceMesh<D> keepCells(const SurfaceMesh<D>& mesh, const std::function<bool(const Vec<D>&)>& keep);

} // namespace sph
