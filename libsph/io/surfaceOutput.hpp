// Free-surface output: the level-set contour of a grid field (VTK flying edges: line segments in
// 2D, triangles in 3D) as a SurfaceMesh, and a SurfaceMesh written as XML PolyData (2D: joined
// into polylines, 3D: triangles), atomically, with field data TimeValue.
#pragma once
#include "operators/colourFunction.hpp"
#include "operators/surfaceMesh.hpp"

#include <filesystem>

namespace sph::io {

template <int D> [[nodiscard]] SurfaceMesh<D> contourGrid(const ScalarGrid<D>& grid, double level);

template <int D> void writeSurfaceVtp(const std::filesystem::path& file, const SurfaceMesh<D>& mesh, double time);

} // namespace sph::io
