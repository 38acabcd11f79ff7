// Contouring with vtkFlyingEdges2D / vtkFlyingEdges3D, and .vtp output of contour meshes.
#include "io/surfaceOutput.hpp"

#include "io/polyDataFile.hpp"

#include "core/error.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFlyingEdges2D.h>
#include <vtkFlyingEdges3D.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStripper.h>

namespace sph::io {

namespace {

template <int D> vtkNew<vtkImageData> imageOf(const ScalarGrid<D>& grid)
{
    if (grid.values.size() != grid.size())
        throw Error("contour: grid of " + std::to_string(grid.size()) + " nodes has " +
                    std::to_string(grid.values.size()) + " values");
    vtkNew<vtkImageData> image;
    image->SetDimensions(grid.count[0], grid.count[1], D == 3 ? grid.count[D - 1] : 1);
    image->SetOrigin(grid.origin[0], grid.origin[1], D == 3 ? grid.origin[D - 1] : 0.0);
    image->SetSpacing(grid.spacing, grid.spacing, grid.spacing);
    vtkNew<vtkDoubleArray> values;
    values->SetName("colour");
    values->SetNumberOfTuples(static_cast<vtkIdType>(grid.values.size()));
    for (std::size_t i = 0; i < grid.values.size(); ++i) values->SetValue(static_cast<vtkIdType>(i), grid.values[i]);
    image->GetPointData()->SetScalars(values);
    return image;
}

// Cells of the contour as D-vertex cells: segments of polylines, fans of polygons.
template <int D> SurfaceMesh<D> meshOf(vtkPolyData* poly)
{
    SurfaceMesh<D> mesh;
    const vtkIdType n = poly->GetNumberOfPoints();
    mesh.points.resize(static_cast<std::size_t>(n));
    for (vtkIdType i = 0; i < n; ++i) {
        double x[3];
        poly->GetPoint(i, x);
        for (int a = 0; a < D; ++a) mesh.points[static_cast<std::size_t>(i)][a] = x[a];
    }
    vtkCellArray* cells = D == 2 ? poly->GetLines() : poly->GetPolys();
    vtkNew<vtkIdList> ids;
    cells->InitTraversal();
    while (cells->GetNextCell(ids)) {
        const vtkIdType m = ids->GetNumberOfIds();
        if constexpr (D == 2) {
            for (vtkIdType k = 0; k + 1 < m; ++k) mesh.cells.push_back({ids->GetId(k), ids->GetId(k + 1)});
        } else {
            for (vtkIdType k = 1; k + 1 < m; ++k)
                mesh.cells.push_back({ids->GetId(0), ids->GetId(k), ids->GetId(k + 1)});
        }
    }
    return mesh;
}

} // namespace

template <int D> SurfaceMesh<D> contourGrid(const ScalarGrid<D>& grid, double level)
{
    const vtkNew<vtkImageData> image = imageOf(grid);
    if constexpr (D == 2) {
        vtkNew<vtkFlyingEdges2D> contour;
        contour->SetInputData(image);
        contour->SetValue(0, level);
        contour->ComputeScalarsOff();
        contour->Update();
        return meshOf<D>(contour->GetOutput());
    } else {
        vtkNew<vtkFlyingEdges3D> contour;
        contour->SetInputData(image);
        contour->SetValue(0, level);
        contour->ComputeScalarsOff();
        contour->ComputeNormalsOff();
        contour->ComputeGradientsOff();
        contour->Update();
        return meshOf<D>(contour->GetOutput());
    }
}

template <int D> void writeSurfaceVtp(const std::filesystem::path& file, const SurfaceMesh<D>& mesh, double time)
{
    vtkNew<vtkPolyData> poly;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
    for (std::size_t i = 0; i < mesh.points.size(); ++i) {
        const Vec<D>& p = mesh.points[i];
        points->SetPoint(static_cast<vtkIdType>(i), p[0], p[1], D == 3 ? p[D - 1] : 0.0);
    }
    poly->SetPoints(points);
    vtkNew<vtkCellArray> cells;
    for (const auto& c : mesh.cells) {
        vtkIdType ids[D];
        for (int k = 0; k < D; ++k) ids[k] = static_cast<vtkIdType>(c[static_cast<std::size_t>(k)]);
        cells->InsertNextCell(D, ids);
    }
    if constexpr (D == 2) {
        poly->SetLines(cells);
        vtkNew<vtkStripper> stripper;   // segments joined into polylines
        stripper->SetInputData(poly);
        stripper->JoinContiguousSegmentsOn();
        stripper->Update();
        vtkNew<vtkPolyData> lines;
        lines->ShallowCopy(stripper->GetOutput());
        addTimeValue(lines, time);
        writePolyData(file, lines);
    } else {
        poly->SetPolys(cells);
        addTimeValue(poly, time);
        writePolyData(file, poly);
    }
}

template SurfaceMesh<2> contourGrid<2>(const ScalarGrid<2>&, double);
template SurfaceMesh<3> contourGrid<3>(const ScalarGrid<3>&, double);
template void writeSurfaceVtp<2>(const std::filesystem::path&, const SurfaceMesh<2>&, double);
template void writeSurfaceVtp<3>(const std::filesystem::path&, const SurfaceMesh<3>&, double);

} // namespace sph::io
