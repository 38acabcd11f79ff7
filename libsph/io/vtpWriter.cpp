// writeParticlesVtp: particles as VTK XML PolyData for ParaView (one VTK_VERTEX per particle,
// every field a point array, field data TimeValue), binary appended, zlib, atomic.
#include "io/particleChecks.hpp"
#include "io/polyDataFile.hpp"
#include "io/vtkOutput.hpp"

#include "core/error.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

namespace sph::io {

namespace {

// Vectors always get 3 components (z = 0 in 2D): ParaView's glyphs and calculators expect it.
template <int D>
vtkNew<vtkDoubleArray> vectorArray(const std::string& name, const std::vector<Vec<D>>& values)
{
    vtkNew<vtkDoubleArray> array;
    array->SetName(name.c_str());
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    double* out = array->GetPointer(0);
    for (std::size_t i = 0; i < values.size(); ++i)
        for (int c = 0; c < 3; ++c)
            out[3 * i + c] = c < D ? values[i][c] : 0.0;
    return array;
}

template <class Array, class T>
void addScalarArray(vtkPointData* data, const std::string& name, const std::vector<T>& values)
{
    vtkNew<Array> array;
    array->SetName(name.c_str());
    array->SetNumberOfComponents(1);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i)
        array->SetValue(static_cast<vtkIdType>(i), static_cast<typename Array::ValueType>(values[i]));
    data->AddArray(array);
}

// One VTK_VERTEX cell per particle: offsets 0..N, connectivity 0..N-1.
vtkNew<vtkCellArray> vertexCells(std::size_t n)
{
    vtkNew<vtkIdTypeArray> offsets;
    vtkNew<vtkIdTypeArray> connectivity;
    offsets->SetNumberOfValues(static_cast<vtkIdType>(n + 1));
    connectivity->SetNumberOfValues(static_cast<vtkIdType>(n));
    for (vtkIdType i = 0; i <= static_cast<vtkIdType>(n); ++i)
        offsets->SetValue(i, i);
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(n); ++i)
        connectivity->SetValue(i, i);
    vtkNew<vtkCellArray> cells;
    cells->SetData(offsets, connectivity);
    return cells;
}

template <int D> vtkNew<vtkPolyData> polyData(const ParticleSet<D>& particles, double time)
{
    vtkNew<vtkPolyData> poly;
    vtkNew<vtkPoints> points;
    points->SetData(vectorArray<D>("position", particles.position));
    poly->SetPoints(points);
    poly->SetVerts(vertexCells(particles.size()));

    vtkPointData* data = poly->GetPointData();
    data->AddArray(vectorArray<D>("velocity", particles.velocity));
    addScalarArray<vtkDoubleArray>(data, "density", particles.density);
    addScalarArray<vtkDoubleArray>(data, "pressure", particles.pressure);
    addScalarArray<vtkDoubleArray>(data, "mass", particles.mass);
    addScalarArray<vtkUnsignedCharArray>(data, "kind", particles.kind);
    addScalarArray<vtkTypeInt64Array>(data, "id", particles.id);
    for (const auto& [name, values] : particles.scalarFields)
        addScalarArray<vtkDoubleArray>(data, name, values);
    for (const auto& [name, values] : particles.vectorFields)
        data->AddArray(vectorArray<D>(name, values));

    addTimeValue(poly, time);
    return poly;
}

} // namespace

template <int D>
void writeParticlesVtp(const std::filesystem::path& file, const ParticleSet<D>& particles, double time)
{
    static_assert(D == 2 || D == 3);
    const std::string name = file.string();
    checkParticleSet(particles, name);
    const vtkNew<vtkPolyData> poly = polyData(particles, time);
    writePolyData(file, poly);
}

template void writeParticlesVtp<2>(const std::filesystem::path&, const ParticleSet<2>&, double);
template void writeParticlesVtp<3>(const std::filesystem::path&, const ParticleSet<3>&, double);

} // namespace sph::io
