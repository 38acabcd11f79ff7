// Measure and trimming of contour meshes.
#include "operators/surfaceMesh.hpp"

#include <Eigen/Geometry>

namespace sph {

template <int D> double measure(const SurfaceMesh<D>& mesh)
{
    double total = 0.0;
    for (const auto& c : mesh.cells) {
        const Vec<D>& a = mesh.points[static_cast<std::size_t>(c[0])];
        const Vec<D>& b = mesh.points[static_cast<std::size_t>(c[1])];
        if constexpr (D == 2) {
            total += (b - a).norm();
        } else {
            const Vec<D>& p = mesh.points[static_cast<std::size_t>(c[2])];
            const Vec<3> u = b - a, v = p - a;
            total += 0.5 * u.cross(v).norm();
        }
    }
    return total;
}

template <int D>
SurfaceMesh<D> keepCells(const SurfaceMesh<D>& mesh, const std::function<bool(const Vec<D>&)>& keep)
{
    std::vector<char> kept(mesh.points.size());
    for (std::size_t i = 0; i < mesh.points.size(); ++i) kept[i] = keep(mesh.points[i]) ? 1 : 0;
    std::vector<std::int64_t> newIndex(mesh.points.size(), -1);
    SurfaceMesh<D> out;
    for (const auto& c : mesh.cells) {
        bool all = true;
        for (std::int64_t v : c) all = all && kept[static_cast<std::size_t>(v)];
        if (!all) continue;
        std::array<std::int64_t, D> mapped;
        for (int k = 0; k < D; ++k) {
            const auto v = static_cast<std::size_t>(c[static_cast<std::size_t>(k)]);
            if (newIndex[v] < 0) {
                newIndex[v] = static_cast<std::int64_t>(out.points.size());
                out.points.push_back(mesh.points[v]);
            }
            mapped[static_cast<std::size_t>(k)] = newIndex[v];
        }
        out.cells.push_back(mapped);
    }
    return out;
}

template double measure<2>(const SurfaceMesh<2>&);
template double measure<3>(const SurfaceMesh<3>&);
template SurfaceMesh<2> keepCells<2>(const SurfaceMesh<2>&, const std::function<bool(const Vec<2>&)>&);
template SurfaceMesh<3> keepCells<3>(const SurfaceMesh<3>&, const std::function<bool(const Vec<3>&)>&);

} // namespace sph
