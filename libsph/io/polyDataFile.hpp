// Internal to the io part (includes VTK): writing a vtkPolyData as XML PolyData (binary appended,
// zlib), atomically, with VTK's errors turned into one sph::Error naming the file.
#pragma once
#include <filesystem>

class vtkPolyData;

namespace sph::io {

void writePolyData(const std::filesystem::path& file, vtkPolyData* poly);

// Field data "TimeValue": ParaView reads the time of a lone .vtp from it.
void addTimeValue(vtkPolyData* poly, double time);

} // namespace sph::io
